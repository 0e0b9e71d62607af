// A DICOM series' slice headers made into one volume (DicomPlan.h): the main stack kept, the
// checks that the slices belong together (tables of what each slice shares with the first and
// what the first must be), the order along the slice normal, spacing and gaps, and the types.
#include "io/DicomPlan.h"
#include "io/DicomPixels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace halo::io {

namespace {

using Slice = DicomSlice;

glm::dvec3 rowDir(const Slice& s) { return {s.ori[0], s.ori[1], s.ori[2]}; }
glm::dvec3 colDir(const Slice& s) { return {s.ori[3], s.ori[4], s.ori[5]}; }

std::string fileName(const std::string& p) { return std::filesystem::path(p).filename().string(); }

// What every slice shares with the first (a), and what the message says when one does not.
struct SliceAgreement {
    bool (*agrees)(const Slice& a, const Slice& s);
    std::string (*problem)(const Slice& a, const Slice& s);
};
const SliceAgreement kSameAsFirst[] = {
    {[](const Slice& a, const Slice& s) { return s.rows == a.rows && s.cols == a.cols; },
     [](const Slice& a, const Slice& s) {
         return "series mixes slice sizes " + std::to_string(a.cols) + "x" + std::to_string(a.rows) + " (" +
                fileName(a.path) + ") and " + std::to_string(s.cols) + "x" + std::to_string(s.rows) + " (" +
                fileName(s.path) + ")";
     }},
    {[](const Slice& a, const Slice& s) { return s.bitsAllocated == a.bitsAllocated && s.pixelRep == a.pixelRep && s.spp == a.spp; },
     [](const Slice& a, const Slice& s) { return "series mixes pixel formats (" + fileName(a.path) + ", " + fileName(s.path) + ")"; }},
    {[](const Slice& a, const Slice& s) {
         return s.hasOri == a.hasOri &&
                (!s.hasOri || (glm::length(rowDir(s) - rowDir(a)) <= 1e-3 && glm::length(colDir(s) - colDir(a)) <= 1e-3));
     },
     [](const Slice& a, const Slice& s) { return "series mixes slice orientations (" + fileName(a.path) + ", " + fileName(s.path) + ")"; }},
};

// What the series (its first slice a, for what the slices share) must be to load, in order.
struct SeriesCheck {
    bool (*refused)(const std::vector<Slice>& slices);
    std::string (*problem)(const Slice& a);
};
const SeriesCheck kLoadable[] = {
    {[](const std::vector<Slice>& sl) { return sl.front().modality == "SEG"; },
     [](const Slice&) {
         return std::string("a DICOM Segmentation, not a scan: open it as the label map of the scan it segments "
                            "(halo-render --labels, the studio's File > Open label map...)");
     }},
    {[](const std::vector<Slice>& sl) {
         const Slice& a = sl.front();
         return a.spp != 1 && !(a.spp == 3 && isSupportedColorPhotometric(a.photometric) && a.bitsAllocated != 32);
     },
     [](const Slice& a) {
         return "colour DICOM images of SamplesPerPixel " + std::to_string(a.spp) + ", " + a.photometric + ", " +
                std::to_string(a.bitsAllocated) + " bits are not supported (RGB or YBR_FULL of 8 or 16 bits are)";
     }},
    {[](const std::vector<Slice>& sl) { const int b = sl.front().bitsAllocated; return b != 8 && b != 16 && b != 32; },
     [](const Slice& a) { return "BitsAllocated " + std::to_string(a.bitsAllocated) + " is not supported"; }},
    {[](const std::vector<Slice>& sl) {
         const Slice& a = sl.front();
         return a.bitsStored < 1 || a.bitsStored > a.bitsAllocated || a.highBit < a.bitsStored - 1 || a.highBit >= a.bitsAllocated;
     },
     [](const Slice& a) {
         return "BitsStored " + std::to_string(a.bitsStored) + " / HighBit " + std::to_string(a.highBit) +
                " do not fit BitsAllocated " + std::to_string(a.bitsAllocated);
     }},
    {[](const std::vector<Slice>& sl) {
         return sl.size() > 1 && std::any_of(sl.begin(), sl.end(), [](const Slice& s) { return s.frames != 1; });
     },
     [](const Slice&) { return std::string("series of multi-frame files is not supported"); }},
    {[](const std::vector<Slice>& sl) { return sl.front().frames < 1 || sl.front().frames > 100000; },
     [](const Slice& a) { return "NumberOfFrames " + std::to_string(a.frames) + " is invalid"; }},
};

/// Sorts slices that all have a position along the normal and returns the median gap, noting
/// missing slices and uneven spacing; fails where two slices share a position.
double spacingFromPositions(std::vector<Slice>& slices, glm::dvec3 normal, const std::string& label, VolumeInfo& info) {
    for (Slice& s : slices) s.key = glm::dot(s.pos, normal);
    std::stable_sort(slices.begin(), slices.end(), [](const Slice& x, const Slice& y) { return x.key < y.key; });
    std::vector<double> gaps;
    for (std::size_t i = 1; i < slices.size(); ++i) gaps.push_back(slices[i].key - slices[i - 1].key);
    std::vector<double> sorted = gaps;
    std::sort(sorted.begin(), sorted.end());
    const double med = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < gaps.size(); ++i)
        if (gaps[i] < 1e-4 * std::max(1.0, med))
            fail(label, "two slices lie at the same position (" + fileName(slices[i].path) + ", " +
                            fileName(slices[i + 1].path) + ")");
    const double tol = std::max(0.01 * med, 1e-3);
    int missing = 0;
    std::string where;
    bool uneven = false;
    for (std::size_t i = 0; i < gaps.size(); ++i) {
        if (std::abs(gaps[i] - med) <= tol) continue;
        const double ratio = gaps[i] / med;
        if (ratio > 1.5 && std::abs(ratio - std::round(ratio)) < 0.1) {
            missing += static_cast<int>(std::round(ratio)) - 1;
            if (where.empty()) where = " (first gap after " + fileName(slices[i].path) + ")";
        } else {
            uneven = true;
        }
    }
    if (missing > 0)
        info.notes.push_back("series has missing slices: about " + std::to_string(missing) + " missing" + where +
                             "; loaded with even spacing");
    if (uneven)
        info.notes.push_back("series has uneven slice spacing (" + std::to_string(sorted.front()) + " to " +
                             std::to_string(sorted.back()) + " mm); " + std::to_string(med) + " mm used");
    return med;
}

/// Direction from ImageOrientationPatient, the slices' order and spacing, origin and dimensions.
void setGeometry(std::vector<Slice>& slices, const std::string& label, VolumeInfo& info) {
    const Slice a = slices.front();  // a copy: the slices are sorted below
    glm::dmat3 dir(1.0);
    if (a.hasOri) {
        glm::dmat3 m(rowDir(a), colDir(a), glm::cross(rowDir(a), colDir(a)));
        dir = normalizedAxes(label, m, nullptr);
        dir[2] = glm::normalize(glm::cross(dir[0], dir[1]));
    }
    glm::dvec3 spacing(a.pixelSpacing[1], a.pixelSpacing[0], 1.0);
    if (!a.hasSpacing) info.notes.push_back("no PixelSpacing; 1 mm assumed");
    const double fallbackZ = a.between > 0 ? a.between : a.thickness > 0 ? a.thickness : 1.0;
    const bool positions = std::all_of(slices.begin(), slices.end(), [](const Slice& s) { return s.hasPos && s.hasOri; });
    if (slices.size() == 1) {
        spacing.z = fallbackZ;
        if (a.frames > 1) info.notes.push_back("multi-frame file: frames taken in file order, " +
                                               std::to_string(fallbackZ) + " mm apart");
    } else if (positions) {
        spacing.z = spacingFromPositions(slices, dir[2], label, info);
        info.origin = slices.front().pos;
    } else {
        std::stable_sort(slices.begin(), slices.end(), [](const Slice& x, const Slice& y) { return x.instance < y.instance; });
        spacing.z = fallbackZ;
        info.notes.push_back("slices lack ImagePositionPatient/ImageOrientationPatient: sorted by InstanceNumber, " +
                             std::to_string(fallbackZ) + " mm apart");
    }
    if (a.hasPos && slices.size() == 1) info.origin = a.pos;
    checkSpacing(label, spacing, "DICOM spacing");
    const std::int64_t nz = slices.size() == 1 ? a.frames : static_cast<std::int64_t>(slices.size());
    checkedVoxelCount(label, a.cols, a.rows, nz, a.bitsAllocated / 8 * a.spp);
    info.dims = glm::ivec3(a.cols, a.rows, static_cast<int>(nz));
    info.spacing = spacing;
    info.direction = dir;  // known from IOP, unless the slice order (so k's sign) was a guess:
    info.orientationKnown = a.hasOri && (positions || slices.size() == 1);
}

/// Stored sample type, and the loaded type from the stored range and each slice's rescale.
void setTypes(const std::vector<Slice>& slices, const std::string& label, DicomPlan& p) {
    const Slice& a = slices.front();
    const bool sign = a.pixelRep == 1;
    p.stored = a.bitsAllocated == 8 ? (sign ? SampleType::Int8 : SampleType::UInt8)
             : a.bitsAllocated == 16 ? (sign ? SampleType::Int16 : SampleType::UInt16)
                                     : (sign ? SampleType::Int32 : SampleType::UInt32);
    const double smin = sign ? -std::ldexp(1.0, a.bitsStored - 1) : 0.0;
    const double smax = sign ? std::ldexp(1.0, a.bitsStored - 1) - 1 : std::ldexp(1.0, a.bitsStored) - 1;
    double lo = INFINITY, hi = -INFINITY;
    bool integral = true, sameScale = true;
    for (const Slice& s : slices) {
        if (!std::isfinite(s.slope) || !std::isfinite(s.inter)) fail(label, "rescale slope/intercept of " + fileName(s.path) + " is not finite");
        integral = integral && s.slope == std::floor(s.slope) && s.inter == std::floor(s.inter);
        sameScale = sameScale && s.slope == a.slope && s.inter == a.inter;
        const double x = smin * s.slope + s.inter, y = smax * s.slope + s.inter;
        lo = std::min({lo, x, y});
        hi = std::max({hi, x, y});
    }
    VolumeInfo& info = p.info;
    if (!integral) info.type = VoxelType::Float32;
    else if (lo >= 0 && hi <= 255 && a.bitsAllocated == 8) info.type = VoxelType::UInt8;
    else if (lo >= 0 && hi <= 65535) info.type = VoxelType::UInt16;
    else if (lo >= -32768 && hi <= 32767) info.type = VoxelType::Int16;
    else info.type = VoxelType::Float32;
    info.sourceType = std::string(sampleTypeName(p.stored)) + " (" + std::to_string(a.bitsStored) + " bits stored)";
    if (info.color) info.type = VoxelType::UInt8, info.sourceType += ", " + a.photometric;
    info.rescaleSlope = a.slope;
    info.rescaleIntercept = a.inter;
    if (!sameScale) info.notes.push_back("slices have different rescale slopes/intercepts; each is applied");
}

} // namespace

// A series whose slices fall into stacks of different orientation or size (an MR series with its
// localizers) keeps its main stack, when one stack holds more slices than any other and at least
// two; the others are left out with a note. Otherwise the slices stay as they are, and the checks
// that follow refuse the mix.
void keepMainStack(std::vector<DicomSlice>& slices, VolumeInfo& info) {
    auto key = [](const Slice& s) {
        char b[160];
        const glm::dvec3 r = s.hasOri ? rowDir(s) : glm::dvec3(0), c = s.hasOri ? colDir(s) : glm::dvec3(0);
        std::snprintf(b, sizeof b, "%dx%d %.2f %.2f %.2f %.2f %.2f %.2f", s.cols, s.rows, r.x, r.y, r.z, c.x, c.y, c.z);
        return std::string(b);
    };
    std::map<std::string, std::size_t> count;
    for (const Slice& s : slices) ++count[key(s)];
    if (count.size() < 2) return;
    std::string main;
    std::size_t best = 0, second = 0;
    for (const auto& [k, n] : count) {
        if (n > best) {
            second = best;
            best = n;
            main = k;
        } else {
            second = std::max(second, n);
        }
    }
    if (best < 2 || best == second) return;
    std::vector<Slice> kept;
    std::string left;
    std::size_t dropped = 0;
    for (Slice& s : slices) {
        if (key(s) == main) {
            kept.push_back(std::move(s));
        } else {
            if (dropped++ < 3) left += (left.empty() ? "" : ", ") + fileName(s.path);
        }
    }
    if (dropped > 3) left += ", ...";
    info.notes.push_back("left out " + std::to_string(dropped) + " slice(s) of another orientation or size (localizers?): " + left);
    slices = std::move(kept);
}

void planSeries(std::vector<DicomSlice> slices, const std::string& label, const std::string& uid, DicomPlan& p) {
    keepMainStack(slices, p.info);
    const Slice& a = slices.front();
    for (const Slice& s : slices)
        for (const auto& check : kSameAsFirst)
            if (!check.agrees(a, s)) fail(label, check.problem(a, s));
    for (const auto& check : kLoadable)
        if (check.refused(slices)) fail(label, check.problem(a));
    p.info.color = a.spp == 3;
    setGeometry(slices, label, p.info);
    const Slice& first = slices.front();  // the same attributes as a, which sorting moved
    p.info.modality = first.modality;
    p.info.seriesUid = uid;
    if (first.photometric == "MONOCHROME1") p.info.notes.push_back("MONOCHROME1: low values are displayed bright in the scanner's viewer");
    setTypes(slices, label, p);
    p.slices = std::move(slices);
}

} // namespace halo::io
