// DICOM Segmentation objects as label maps (io/DicomSegReader.h). DCMTK's dcmseg reads the
// object: its segments (number, SegmentLabel, RecommendedDisplayCIELabValue), the shared and
// per-frame functional groups (plane position and orientation, pixel measures, the segment a
// frame belongs to) and fractional frames. Ours: placing the frames on a grid and the checks.
//
// Binary frames are unpacked here from the Pixel Data bit stream (frame f's pixel p is bit
// f * Rows * Columns + p, the lowest bit of a byte first): DCMTK 3.6.7's frame splitting
// misreads binary frames whose pixel count is not a multiple of 8 (DCMTK issue #1132, fixed in
// 3.6.9).
#include "io/DicomSegReader.h"

#include "halo/Volume.h"
#include "io/DicomSlice.h"
#include "io/IoCommon.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <dcmtk/dcmfg/fginterface.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmfg/fgseg.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmiod/iodutil.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace halo::io {

namespace {

/// How far (in voxels) a frame may lie off the grid: room for the rounding of decimal strings.
constexpr double kGridTol = 0.02;
/// Largest difference of unit axis vectors taken as the same direction (as checkLabelGrid).
constexpr double kDirTol = 1e-3;
/// Relative difference of spacings taken as equal.
constexpr double kSpacingTol = 1e-3;

std::string num(double v, int digits = 4) {
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}
std::string mm(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}
std::string vec(glm::dvec3 v) {
    for (int k = 0; k < 3; ++k)
        if (std::fabs(v[k]) < 5e-7) v[k] = 0;  // no "-0" or "1e-17"
    char b[100];
    std::snprintf(b, sizeof b, "(%.3g, %.3g, %.3g)", v.x, v.y, v.z);
    return b;
}
std::string frameName(std::size_t f) { return "frame " + std::to_string(f + 1); }  // DICOM counts from 1

// DcmSegmentation::loadDataset leaks the object when reading fails (DCMTK 3.6.7); the same steps
// through the protected constructor, so the caller owns the object either way: an RLE-compressed
// dataset decompressed first (the caller refuses other compressions), then read().
class SegDocument : public DcmSegmentation {
public:
    OFCondition load(DcmDataset& d) {
        if (DcmXfer(d.getOriginalXfer()).isEncapsulated() && !d.hasRepresentation(EXS_LittleEndianExplicit, nullptr)) {
            const OFCondition c = DcmIODUtil::decompress(d);
            if (c.bad()) return c;
        }
        return read(d);
    }
};

struct SegFrame {
    int segment = 0;
    glm::dvec3 position{0};  ///< ImagePositionPatient: the centre of the frame's first pixel
};

/// What the reader takes from the file. Not copyable (holds the DCMTK objects).
struct SegFile {
    DcmFileFormat file;
    SegDocument doc;
    int rows = 0, cols = 0;
    bool fractional = false;
    std::string fractionalType;
    unsigned maxFractional = 1;
    const Uint8* bits = nullptr;  ///< binary: the packed Pixel Data, frame after frame
    std::vector<const Uint8*> fractionalFrames;  ///< fractional: one byte a pixel, per frame
    glm::dvec3 rowDir{1, 0, 0};   ///< along a row (the column index grows), unit
    glm::dvec3 colDir{0, 1, 0};   ///< down a column (the row index grows), unit
    glm::dvec2 pixelSpacing{1, 1};  ///< DICOM order: between rows, between columns
    double sliceSpacing = 0;      ///< SpacingBetweenSlices, else SliceThickness; 0: neither
    std::vector<SegFrame> frames;
    std::vector<LabelEntry> segments;  ///< segment n at n - 1
};

/// Where a frame's pixels go: the voxel of pixel (row 0, column 0) and the voxel steps from one
/// column and one row to the next.
struct Placement {
    glm::ivec3 first{0}, alongRow{1, 0, 0}, downColumn{0, 1, 0};
};

struct Grid {
    glm::ivec3 dims{0};
    glm::dvec3 spacing{1};
    glm::dmat3 direction{1.0};
    glm::dvec3 origin{0};
    std::vector<Placement> frames;
};

// The segments: numbered 1, 2, 3... in order as DICOM requires (DCMTK's getSegment(n) takes the
// n-th), with their names and colours.
void readSegments(const std::string& path, DcmDataset& d, SegFile& s) {
    DcmSequenceOfItems* seq = nullptr;
    if (d.findAndGetSequence(DCM_SegmentSequence, seq).bad() || !seq || seq->card() == 0)
        fail(path, "the segmentation defines no segments (its SegmentSequence is missing or empty)");
    if (seq->card() >= unsigned(kMaxLabels))
        fail(path, "the segmentation defines " + std::to_string(seq->card()) + " segments; at most " +
                       std::to_string(kMaxLabels - 1) + " can be shown");
    for (unsigned long i = 0; i < seq->card(); ++i) {
        Uint16 n = 0;
        if (seq->getItem(i)->findAndGetUint16(DCM_SegmentNumber, n).bad() || n != i + 1)
            fail(path, "segment item " + std::to_string(i + 1) + " has SegmentNumber " + std::to_string(n) +
                           "; DICOM numbers a segmentation's segments 1, 2, 3... in order");
    }
    if (s.doc.getNumberOfSegments() != seq->card()) fail(path, "DCMTK's dcmseg could not read every segment");
    for (std::size_t n = 1; n <= seq->card(); ++n) {
        DcmSegment* g = s.doc.getSegment(n);
        if (!g) fail(path, "DCMTK's dcmseg could not read segment " + std::to_string(n));
        LabelEntry e;
        e.value = int(n);
        OFString label;
        if (g->getSegmentLabel(label).good()) e.name = trim(label.c_str());
        Uint16 L = 0, a = 0, b = 0;
        e.color = glm::dvec3(-1);  // none: the caller's tables or palette
        if (g->getRecommendedDisplayCIELabValue(L, a, b).good()) {
            double r = 0, gr = 0, bl = 0;
            IODCIELabUtil::dicomLab2RGB(r, gr, bl, L, a, b);
            e.color = glm::clamp(glm::dvec3(r, gr, bl), 0.0, 1.0);
        }
        s.segments.push_back(e);
    }
}

// Each frame's segment and position; the orientation and pixel spacing every frame shares.
void readFrames(const std::string& path, SegFile& s) {
    FGInterface& fg = s.doc.getFunctionalGroups();
    const int count = int(s.doc.getNumberOfFrames());
    for (int f = 0; f < count; ++f) {
        const Uint32 fn = Uint32(f);
        const std::string name = frameName(std::size_t(f));
        auto* sg = dynamic_cast<FGSegmentation*>(fg.get(fn, DcmFGTypes::EFG_SEGMENTATION));
        Uint16 seg = 0;
        if (!sg || sg->getReferencedSegmentNumber(seg).bad())
            fail(path, name + " names no segment (no SegmentIdentificationSequence)");
        if (seg < 1 || seg > s.segments.size())
            fail(path, name + " belongs to segment " + std::to_string(seg) + ", which the segmentation does not define "
                                  "(it defines segments 1.." + std::to_string(s.segments.size()) + ")");
        auto* pos = dynamic_cast<FGPlanePosPatient*>(fg.get(fn, DcmFGTypes::EFG_PLANEPOSPATIENT));
        Float64 x = 0, y = 0, z = 0;
        if (!pos || pos->getImagePositionPatient(x, y, z).bad() || !std::isfinite(x + y + z))
            fail(path, name + " has no position (ImagePositionPatient in a PlanePositionSequence)");
        auto* ori = dynamic_cast<FGPlaneOrientationPatient*>(fg.get(fn, DcmFGTypes::EFG_PLANEORIENTPATIENT));
        Float64 o[6] = {0, 0, 0, 0, 0, 0};
        if (!ori || ori->getImageOrientationPatient(o[0], o[1], o[2], o[3], o[4], o[5]).bad())
            fail(path, name + " has no orientation (ImageOrientationPatient in a PlaneOrientationSequence)");
        auto* pm = dynamic_cast<FGPixelMeasures*>(fg.get(fn, DcmFGTypes::EFG_PIXELMEASURES));
        Float64 ps[2] = {0, 0};
        if (!pm || pm->getPixelSpacing(ps[0], 0).bad() || pm->getPixelSpacing(ps[1], 1).bad() ||
            !(ps[0] > 0 && ps[1] > 0 && std::isfinite(ps[0] + ps[1])))
            fail(path, name + " has no pixel spacing (PixelSpacing in a PixelMeasuresSequence)");
        const glm::dvec3 r(o[0], o[1], o[2]), c(o[3], o[4], o[5]);
        if (!(glm::length(r) > 1e-6 && glm::length(c) > 1e-6) || !std::isfinite(glm::length(r) + glm::length(c)) ||
            std::fabs(glm::dot(glm::normalize(r), glm::normalize(c))) > kDirTol)
            fail(path, name + ": ImageOrientationPatient " + vec(r) + " " + vec(c) + " is not two perpendicular directions");
        if (f == 0) {
            s.rowDir = glm::normalize(r);
            s.colDir = glm::normalize(c);
            s.pixelSpacing = {ps[0], ps[1]};
            Float64 between = 0, thick = 0;
            if (pm->getSpacingBetweenSlices(between).good() && between > 0 && std::isfinite(between)) s.sliceSpacing = between;
            else if (pm->getSliceThickness(thick).good() && thick > 0 && std::isfinite(thick)) s.sliceSpacing = thick;
        } else if (glm::length(glm::normalize(r) - s.rowDir) > kDirTol || glm::length(glm::normalize(c) - s.colDir) > kDirTol) {
            fail(path, name + " is oriented differently from frame 1; the frames must be parallel slices");
        } else if (std::fabs(ps[0] - s.pixelSpacing[0]) > kSpacingTol * s.pixelSpacing[0] ||
                   std::fabs(ps[1] - s.pixelSpacing[1]) > kSpacingTol * s.pixelSpacing[1]) {
            fail(path, name + "'s pixel spacing " + num(ps[0]) + " x " + num(ps[1]) + " mm differs from frame 1's");
        }
        s.frames.push_back({int(seg), glm::dvec3(x, y, z)});
    }
}

// Loads the file through DCMTK and checks what the placement needs.
void readSeg(const std::string& path, SegFile& s) {
    initDcmtk();
    const std::uint64_t size = regularFileSize(path, path);
    if (size > (std::uint64_t(4) << 30)) fail(path, "a DICOM segmentation larger than 4 GiB is not supported");
    const OFCondition c = s.file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect);
    if (c.bad()) fail(path, std::string("cannot read the DICOM segmentation (") + c.text() + "): the file is truncated or damaged");
    DcmDataset& d = *s.file.getDataset();
    const std::string sop = dicomString(&d, DCM_SOPClassUID);
    if (sop != UID_SegmentationStorage)
        fail(path, "a DICOM segmentation of SOP class '" + sop +
                       "'; label maps read Segmentation Storage (" UID_SegmentationStorage ") objects");
    Sint32 frames = 0;
    if (d.findAndGetSint32(DCM_NumberOfFrames, frames).bad() || frames < 1)
        fail(path, "the segmentation holds no frames (NumberOfFrames " + std::to_string(frames) + ")");
    const DcmXfer xfer(d.getOriginalXfer());
    if (xfer.isEncapsulated() && xfer.getXfer() != EXS_RLELossless)
        fail(path, std::string("the segmentation's pixel data are compressed as ") + xfer.getXferName() +
                       " (possibly lossy); segmentations are read uncompressed, deflated or RLE-compressed");
    const OFCondition r = s.doc.load(d);
    if (r.bad()) fail(path, std::string("DCMTK's dcmseg cannot read the segmentation: ") + r.text());
    Uint16 rows = 0, cols = 0;
    d.findAndGetUint16(DCM_Rows, rows);
    d.findAndGetUint16(DCM_Columns, cols);
    if (rows == 0 || cols == 0) fail(path, "the segmentation's frames have no size (Rows / Columns)");
    s.rows = rows;
    s.cols = cols;
    if (s.doc.getNumberOfFrames() != std::size_t(frames))
        fail(path, "DCMTK's dcmseg read " + std::to_string(s.doc.getNumberOfFrames()) + " of the " +
                       std::to_string(frames) + " frames");
    const std::size_t bitsNeeded = std::size_t(frames) * std::size_t(rows) * cols;
    switch (s.doc.getSegmentationType()) {
    case DcmSegTypes::ST_BINARY: {
        unsigned long bytes = 0;
        if (d.findAndGetUint8Array(DCM_PixelData, s.bits, &bytes).bad() || !s.bits || bytes * 8 < bitsNeeded)
            fail(path, "the segmentation's pixel data hold fewer than the " + std::to_string(bitsNeeded) + " bits of " +
                           std::to_string(frames) + " frames of " + std::to_string(cols) + " x " + std::to_string(rows));
        break;
    }
    case DcmSegTypes::ST_FRACTIONAL: {
        s.fractional = true;
        const auto type = s.doc.getSegmentationFractionalType();
        s.fractionalType = type == DcmSegTypes::SFT_PROBABILITY ? "PROBABILITY"
                           : type == DcmSegTypes::SFT_OCCUPANCY ? "OCCUPANCY" : "";
        Uint16 maxValue = 0;
        if (d.findAndGetUint16(DCM_MaximumFractionalValue, maxValue).bad() || maxValue == 0)
            fail(path, "a fractional segmentation without a MaximumFractionalValue");
        s.maxFractional = maxValue;
        for (Sint32 f = 0; f < frames; ++f) {
            const DcmIODTypes::Frame* fr = s.doc.getFrame(std::size_t(f));
            if (!fr || !fr->pixData || fr->length < std::size_t(rows) * cols)
                fail(path, frameName(std::size_t(f)) + " has no pixel data");
            s.fractionalFrames.push_back(fr->pixData);
        }
        break;
    }
    default:
        fail(path, "the segmentation is neither BINARY nor FRACTIONAL (SegmentationType)");
    }
    readSegments(path, d, s);
    readFrames(path, s);
}

// Frame f's pixels as 0/1, row by row.
void frameMask(const SegFile& s, std::size_t f, std::vector<std::uint8_t>& mask) {
    const std::size_t n = std::size_t(s.rows) * s.cols;
    mask.resize(n);
    if (s.fractional) {
        const Uint8* v = s.fractionalFrames[f];
        for (std::size_t p = 0; p < n; ++p) mask[p] = 2u * v[p] >= s.maxFractional;  // at least half the maximum
        return;
    }
    const std::size_t first = f * n;
    for (std::size_t p = 0; p < n; ++p) {
        const std::size_t b = first + p;
        mask[p] = (s.bits[b >> 3] >> (b & 7)) & 1u;
    }
}

const char* const kAxis[3] = {"i", "j", "k"};

// The frames on the scan's grid: their rows and columns along two of its axes (either way), the
// same pixel spacing, and each frame's first pixel on a voxel centre.
Grid placeOnScan(const std::string& path, const SegFile& s, const Volume& scan, std::vector<std::string>& notes) {
    const glm::ivec3 n = scan.dims();
    const glm::dvec3 sp = scan.spacing();
    glm::dmat3 d = scan.direction();
    for (int a = 0; a < 3; ++a) d[a] = glm::normalize(d[a]);
    auto axisOf = [&](glm::dvec3 v, int& sign) {
        for (int a = 0; a < 3; ++a)
            for (int sg : {1, -1})
                if (glm::length(v - double(sg) * d[a]) <= kDirTol) {
                    sign = sg;
                    return a;
                }
        return -1;
    };
    int sa = 1, sb = 1;
    const int a = axisOf(s.rowDir, sa), b = axisOf(s.colDir, sb);
    if (a < 0 || b < 0 || a == b)
        fail(path, "the segmentation's frames do not lie in a plane of the scan's grid: their rows run " + vec(s.rowDir) +
                       " and their columns " + vec(s.colDir) + " (LPS), the scan's axes " + vec(d[0]) + ", " + vec(d[1]) +
                       ", " + vec(d[2]) + " (" + orientationCode(d) + ")");
    if (std::fabs(s.pixelSpacing[1] - sp[a]) > kSpacingTol * sp[a] || std::fabs(s.pixelSpacing[0] - sp[b]) > kSpacingTol * sp[b])
        fail(path, "the segmentation's pixel spacing is " + num(s.pixelSpacing[0]) + " x " + num(s.pixelSpacing[1]) +
                       " mm, the scan's " + num(sp[b]) + " x " + num(sp[a]) + " mm");
    const int c = 3 - a - b;
    glm::dmat3 m;
    for (int k = 0; k < 3; ++k) m[k] = d[k] * sp[k];
    if (!(std::fabs(glm::determinant(m)) > 1e-12)) fail(path, "the scan's axes are degenerate");
    const glm::dmat3 inv = glm::inverse(m);  // LPS offset -> voxel index offset
    Grid g{n, sp, scan.direction(), scan.origin, {}};
    std::vector<char> covered(std::size_t(n[c]), 0);
    Placement p;
    p.alongRow = glm::ivec3(0);
    p.downColumn = glm::ivec3(0);
    p.alongRow[a] = sa;
    p.downColumn[b] = sb;
    const glm::dvec3 span = glm::dvec3((s.cols - 1) * p.alongRow + (s.rows - 1) * p.downColumn);
    for (std::size_t f = 0; f < s.frames.size(); ++f) {
        const glm::dvec3 x = inv * (s.frames[f].position - scan.origin);
        // The voxels the frame covers, in index units (before any rounding: no overflow).
        const glm::dvec3 lo = glm::min(x, x + span), hi = glm::max(x, x + span);
        if (!(lo.x > -0.5 && lo.y > -0.5 && lo.z > -0.5 && hi.x < n.x - 0.5 && hi.y < n.y - 0.5 && hi.z < n.z - 0.5) ||
            x[c] < -kGridTol || x[c] > n[c] - 1 + kGridTol) {
            auto range = [&](int k) { return k == c ? num(x[k], 4) : num(lo[k], 4) + ".." + num(hi[k], 4); };
            fail(path, frameName(f) + " lies outside the scan: it covers voxels (" + range(0) + ", " + range(1) + ", " +
                           range(2) + "), the scan has (0.." + std::to_string(n.x - 1) + ", 0.." + std::to_string(n.y - 1) +
                           ", 0.." + std::to_string(n.z - 1) + ")");
        }
        p.first = glm::ivec3(glm::round(x));
        if (std::fabs(x[c] - p.first[c]) > kGridTol) {
            const int below = int(std::floor(x[c]));
            fail(path, frameName(f) + " lies " + mm((x[c] - below) * sp[c]) + " mm beyond the scan's slice " +
                           std::to_string(below) + ", between its slices " + std::to_string(below) + " and " +
                           std::to_string(below + 1) + " (" + kAxis[c] + " = 0.." + std::to_string(n[c] - 1) + ", " +
                           num(sp[c]) + " mm apart); each frame must lie on a slice");
        }
        for (int k : {a, b})
            if (std::fabs(x[k] - p.first[k]) > kGridTol)
                fail(path, frameName(f) + " is shifted " + mm(std::fabs(x[k] - p.first[k]) * sp[k]) +
                               " mm within its plane off the scan's voxel centres (along the scan's " + kAxis[k] + " axis)");
        covered[std::size_t(p.first[c])] = 1;
        g.frames.push_back(p);
    }
    const auto first = std::find(covered.begin(), covered.end(), 1) - covered.begin();
    const auto last = covered.rend() - std::find(covered.rbegin(), covered.rend(), 1) - 1;
    notes.push_back("placed on the scan's grid: " + std::to_string(s.frames.size()) + " frames on " +
                    std::to_string(std::count(covered.begin(), covered.end(), 1)) + " of its " + std::to_string(n[c]) +
                    " slices, " + kAxis[c] + " = " + std::to_string(first) + ".." + std::to_string(last));
    return g;
}

// Without a scan: the segmentation's own grid, the frames' plane stacked along its normal from the
// first to the last frame position, slices as far apart as the nearest two frame positions.
Grid ownGrid(const std::string& path, const SegFile& s, std::vector<std::string>& notes) {
    const glm::dvec3 nrm = glm::normalize(glm::cross(s.rowDir, s.colDir));
    const glm::dvec3 p0 = s.frames[0].position;
    const double minSp = std::min(s.pixelSpacing[0], s.pixelSpacing[1]);
    std::vector<double> keys;
    for (std::size_t f = 0; f < s.frames.size(); ++f) {
        const glm::dvec3 off = s.frames[f].position - p0;
        const double du = glm::dot(off, s.rowDir), dv = glm::dot(off, s.colDir);
        if (std::fabs(du) > kGridTol * s.pixelSpacing[1] || std::fabs(dv) > kGridTol * s.pixelSpacing[0])
            fail(path, frameName(f) + " is shifted " + mm(std::hypot(du, dv)) + " mm within its plane from frame 1; "
                       "without the scan the frames must stack on one grid (give the scan to place them on its grid)");
        keys.push_back(glm::dot(off, nrm));
    }
    std::vector<double> uniq = keys;
    std::sort(uniq.begin(), uniq.end());
    uniq.erase(std::unique(uniq.begin(), uniq.end(), [&](double x, double y) { return y - x <= kGridTol * minSp; }), uniq.end());
    double step = s.sliceSpacing > 0 ? s.sliceSpacing : 1.0;
    if (uniq.size() >= 2) {
        step = uniq[1] - uniq[0];
        for (std::size_t i = 2; i < uniq.size(); ++i) step = std::min(step, uniq[i] - uniq[i - 1]);
    }
    const double span = uniq.back() - uniq.front();
    if (span / step > 65535) fail(path, "the frames span " + mm(span) + " mm in steps of " + mm(step) + " mm: too many slices");
    const int slices = int(std::lround(span / step)) + 1;
    if (checkedVoxelCount(path, s.cols, s.rows, slices, 2) > (std::uint64_t(1) << 30))
        fail(path, "the segmentation's own grid would be " + std::to_string(s.cols) + " x " + std::to_string(s.rows) +
                       " x " + std::to_string(slices) + " voxels; too large without the scan");
    Grid g;
    g.dims = {s.cols, s.rows, slices};
    g.spacing = {s.pixelSpacing[1], s.pixelSpacing[0], step};
    g.direction = glm::dmat3(s.rowDir, s.colDir, nrm);
    g.origin = p0 + uniq.front() * nrm;
    for (std::size_t f = 0; f < s.frames.size(); ++f) {
        const double t = (keys[f] - uniq.front()) / step;
        if (std::fabs(t - std::round(t)) > kGridTol)
            fail(path, "the frames are unevenly spaced: " + frameName(f) + " lies " + mm((t - std::floor(t)) * step) +
                           " mm past a slice of the grid the nearest two frames make (" + mm(step) + " mm apart)");
        Placement p;
        p.first = {0, 0, int(std::lround(t))};
        g.frames.push_back(p);
    }
    std::string what = "no scan given: the segmentation's own grid, " + std::to_string(slices) + " slices " + num(step) +
                       " mm apart";
    if (int(uniq.size()) < slices) what += ", " + std::to_string(slices - int(uniq.size())) + " of them without a frame";
    notes.push_back(what);
    return g;
}

} // namespace

bool isDicomSeg(const std::string& path) {
    if (!looksLikeDicom(path)) return false;
    initDcmtk();
    DcmFileFormat ff;
    // Up to the Modality; a file cut short later still counts (the full read then says so).
    (void)ff.loadFileUntilTag(path.c_str(), EXS_Unknown, EGL_noChange, 256, ERM_autoDetect, DcmTagKey(0x0008, 0x0061));
    const std::string media = dicomString(ff.getMetaInfo(), DCM_MediaStorageSOPClassUID);
    const std::string sop = dicomString(ff.getDataset(), DCM_SOPClassUID);
    return media == UID_SegmentationStorage || sop == UID_SegmentationStorage ||
           dicomString(ff.getDataset(), DCM_Modality) == "SEG";
}

LabelMap loadDicomSeg(const std::string& path, const LabelLoadOptions& options) {
    SegFile s;
    readSeg(path, s);
    LabelMap m;
    m.path = path;
    const Grid g = options.scan ? placeOnScan(path, s, *options.scan, m.notes) : ownGrid(path, s, m.notes);
    m.dims = g.dims;
    m.spacing = g.spacing;
    m.direction = g.direction;
    m.origin = g.origin;
    const std::size_t total = std::size_t(g.dims.x) * std::size_t(g.dims.y) * std::size_t(g.dims.z);
    m.voxels.assign(total, 0);
    std::vector<std::uint8_t> overlap;  // per voxel, made at the first overlap
    std::size_t overlapped = 0;
    std::vector<std::uint8_t> mask;
    LoadOptions progress;
    progress.progress = options.progress;
    for (std::size_t f = 0; f < s.frames.size(); ++f) {
        frameMask(s, f, mask);
        const Placement& p = g.frames[f];
        const auto seg = std::uint16_t(s.frames[f].segment);
        for (int r = 0; r < s.rows; ++r)
            for (int c = 0; c < s.cols; ++c) {
                if (!mask[std::size_t(r) * s.cols + c]) continue;
                const glm::ivec3 v = p.first + c * p.alongRow + r * p.downColumn;
                const std::size_t i = m.index(v.x, v.y, v.z);
                std::uint16_t& cur = m.voxels[i];
                if (cur != 0 && cur != seg) {  // the higher segment number wins
                    if (overlap.empty()) overlap.assign(total, 0);
                    overlapped += overlap[i] == 0;
                    overlap[i] = 1;
                }
                cur = std::max(cur, seg);
            }
        if (f % 16 == 15) reportProgress(progress, double(f + 1) / double(s.frames.size()));
    }
    m.entries.push_back({0, "(none)", {0, 0, 0}});
    for (const LabelEntry& e : s.segments) m.entries.push_back(e);
    m.voxelCounts.assign(m.entries.size(), 0);
    for (std::uint16_t v : m.voxels) ++m.voxelCounts[v];
    std::string kind = s.fractional ? "DICOM SEG, fractional" : "DICOM SEG, binary";
    if (!s.fractionalType.empty()) kind += " (" + s.fractionalType + ")";
    m.notes.insert(m.notes.begin(), kind + ": " + std::to_string(s.segments.size()) + " segments in " +
                                        std::to_string(s.frames.size()) + " frames");
    if (s.fractional)
        m.notes.push_back("fractional: a voxel belongs to a segment where its value is at least half of the "
                          "MaximumFractionalValue (" + std::to_string(s.maxFractional) + ")");
    if (overlapped)
        m.notes.push_back(std::to_string(overlapped) + " voxels lie in more than one segment; each shows the highest "
                          "segment number among them");
    for (std::size_t e = 1; e < m.entries.size(); ++e)
        if (m.voxelCounts[e] == 0)
            m.notes.push_back("segment " + std::to_string(m.entries[e].value) + " (" + m.entries[e].name +
                              ") has no voxel on the grid");
    return m;
}

} // namespace halo::io
