// DICOM Segmentation objects (SEG) as label maps: written here with DCMTK's dcmseg for a DICOM
// series written here too (or the shared MR series), then loaded back with the series' scan and
// compared voxel for voxel with the labels they were made from; the overlap and fractional
// rules; and the files that must be refused, each naming the file.
#include "SegFiles.h"
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/LabelMap.h"
#include "halo/SceneSetup.h"
#include "halo/Volume.h"
#include "halo/VolumeIO.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <random>

using namespace halo;
using namespace halo::test;

namespace {

using LabelFn = std::function<int(int c, int r, int s)>;

/// A coronal series: rows along +x, columns along -z, slice s at first + s * step (+y).
struct Series {
    int rows = 6, cols = 8, slices = 10;
    glm::dvec3 rowDir{1, 0, 0}, colDir{0, 0, -1};
    glm::dvec2 pixelSpacing{0.5, 0.75};  // between rows, between columns
    glm::dvec3 first{10, 20, 30}, step{0, 2, 0};
    glm::dvec3 position(int s) const { return first + double(s) * step; }
};

// Writes the series with each pixel holding 100 * label + 1 (+1 on odd columns), so the scan's
// values say which label a voxel has.
std::string writeSeries(const TempDir& t, const Series& ser, const LabelFn& label) {
    const std::string dir = t.sub("series");
    for (int s = 0; s < ser.slices; ++s) {
        DicomSliceSpec d;
        d.rows = ser.rows;
        d.cols = ser.cols;
        d.position = ser.position(s);
        const double o[6] = {ser.rowDir.x, ser.rowDir.y, ser.rowDir.z, ser.colDir.x, ser.colDir.y, ser.colDir.z};
        std::copy(o, o + 6, d.orientation);
        d.pixelSpacing = ser.pixelSpacing;
        d.instance = s + 1;
        std::vector<std::uint16_t> px(std::size_t(ser.rows) * ser.cols);
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) px[std::size_t(r) * ser.cols + c] = std::uint16_t(100 * label(c, r, s) + 1 + c % 2);
        writeDicomSlice(dir + "/slice" + std::to_string(s) + ".dcm", d, px);
    }
    return dir;
}

SegSpec specFor(const Series& ser) {
    SegSpec spec;
    spec.rows = ser.rows;
    spec.cols = ser.cols;
    spec.rowDir = ser.rowDir;
    spec.colDir = ser.colDir;
    spec.pixelSpacing = ser.pixelSpacing;
    spec.sliceThickness = glm::length(ser.step);
    return spec;
}

// One frame per segment and slice that holds it (empty ones left out, as SEG writers do).
void addFrames(SegSpec& spec, const Series& ser, const LabelFn& label, int segment) {
    for (int s = 0; s < ser.slices; ++s) {
        SegFrameSpec f;
        f.segment = segment;
        f.position = ser.position(s);
        f.pixels.resize(std::size_t(ser.rows) * ser.cols);
        bool any = false;
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) {
                const bool in = label(c, r, s) == segment;
                f.pixels[std::size_t(r) * ser.cols + c] = in;
                any = any || in;
            }
        if (any) spec.frames.push_back(f);
    }
}

void shuffle(SegSpec& spec, unsigned seed) {
    std::mt19937 rng(seed);
    std::shuffle(spec.frames.begin(), spec.frames.end(), rng);
}

// Voxels whose label differs from the one the scan's value encodes (value / 100).
std::size_t mismatches(const LabelMap& m, const Volume& scan) {
    std::size_t bad = 0;
    const glm::ivec3 d = scan.dims();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) bad += m.entries[std::size_t(m.at(i, j, k))].value != int(scan.value(i, j, k)) / 100;
    return bad;
}

std::string expectInputError(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

LabelMap loadOn(const std::string& path, const Volume* scan) {
    LabelLoadOptions o;
    o.scan = scan;
    return loadLabelMap(path, o);
}

// Three segments: 1 in the low corner of slices 2..5, 2 on the right of slices 4..7, 3 a bar on
// slice 6; none overlap.
int threeSegments(int c, int r, int s) {
    if (c + r < 5 && s >= 2 && s <= 5) return 1;
    if (c >= 5 && s >= 4 && s <= 7) return 2;
    if (r == 3 && c < 3 && s == 6) return 3;
    return 0;
}

} // namespace

TEST(SegLabels, PlacedOnTheScansGridVoxelForVoxel) {
    TempDir t("seg-place");
    const Series ser;
    const Volume scan = loadVolume(writeSeries(t, ser, threeSegments));
    SegSpec spec = specFor(ser);
    spec.segments = {{"Liver", glm::dvec3(1, 0.5, 0.25)}, {"Kidney", glm::dvec3(0.2, 0.8, 0.3)}, {"Tumour", std::nullopt}};
    for (int g = 1; g <= 3; ++g) addFrames(spec, ser, threeSegments, g);
    shuffle(spec, 7);
    const std::string path = t.file("seg.dcm");
    writeSeg(path, spec);

    const LabelMap m = loadOn(path, &scan);
    EXPECT_NO_THROW(checkLabelGrid(m, scan));
    EXPECT_EQ(m.dims, scan.dims());
    EXPECT_EQ(mismatches(m, scan), 0u);
    ASSERT_EQ(m.entries.size(), 4u);
    const char* names[] = {"(none)", "Liver", "Kidney", "Tumour"};
    for (int e = 0; e < 4; ++e) {
        EXPECT_EQ(m.entries[std::size_t(e)].value, e);
        EXPECT_EQ(m.entries[std::size_t(e)].name, names[e]);
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(m.entries[1].color[c], glm::dvec3(1, 0.5, 0.25)[c], 1 / 255.0);
        EXPECT_NEAR(m.entries[2].color[c], glm::dvec3(0.2, 0.8, 0.3)[c], 1 / 255.0);
    }
    EXPECT_EQ(m.entries[3].color, paletteColor(3));  // no colour in the file
    std::vector<std::size_t> counts(4, 0);
    for (int s = 0; s < ser.slices; ++s)
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) ++counts[std::size_t(threeSegments(c, r, s))];
    EXPECT_EQ(m.voxelCounts, counts);
    // The scene's path (the studio's and halo-render's) places it the same; conformLabelGrid keeps it.
    LabelSettings ls;
    ls.path = path;
    const auto scene = loadSceneLabels(ls, scan);
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->voxels, m.voxels);
    EXPECT_EQ(scene->origin, scan.origin);
}

TEST(SegLabels, WithoutAScanItsOwnGridSpansTheFrames) {
    TempDir t("seg-own");
    const Series ser;
    SegSpec spec = specFor(ser);
    spec.segments = {{"Liver", std::nullopt}, {"Kidney", std::nullopt}, {"Tumour", std::nullopt}};
    for (int g = 1; g <= 3; ++g) addFrames(spec, ser, threeSegments, g);
    shuffle(spec, 3);
    const std::string path = t.file("seg.dcm");
    writeSeg(path, spec);
    const LabelMap m = loadLabelMap(path);
    ASSERT_EQ(m.dims, glm::ivec3(8, 6, 6));  // slices 2..7 hold frames
    EXPECT_NEAR(m.spacing.x, 0.75, 1e-9);
    EXPECT_NEAR(m.spacing.y, 0.5, 1e-9);
    EXPECT_NEAR(m.spacing.z, 2.0, 1e-9);
    EXPECT_NEAR(glm::length(m.direction[2] - glm::dvec3(0, 1, 0)), 0, 1e-9);
    EXPECT_NEAR(glm::length(m.origin - ser.position(2)), 0, 1e-6);
    std::size_t bad = 0;
    for (int k = 0; k < 6; ++k)
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) bad += m.at(c, r, k) != threeSegments(c, r, k + 2);
    EXPECT_EQ(bad, 0u);
    // Opened as a scan, it says what it is and where it goes.
    try {
        loadVolume(path);
        ADD_FAILURE() << "a SEG loaded as a volume";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("DICOM Segmentation, not a scan"), std::string::npos) << e.what();
    }
}

// The scan stored with other axes: i along the slice normal, j down the frames' columns, k
// against their rows. Every frame pixel lands on the voxel at its point.
TEST(SegLabels, PlacedOnAScanWithPermutedAndFlippedAxes) {
    TempDir t("seg-perm");
    const Series ser;
    SegSpec spec = specFor(ser);
    spec.segments = {{"Liver", std::nullopt}, {"Kidney", std::nullopt}, {"Tumour", std::nullopt}};
    for (int g = 1; g <= 3; ++g) addFrames(spec, ser, threeSegments, g);
    const std::string path = t.file("seg.dcm");
    writeSeg(path, spec);
    Volume scan({ser.slices, ser.rows, ser.cols}, VoxelType::UInt8, {2, 0.5, 0.75});
    scan.setDirection(glm::dmat3(glm::dvec3(0, 1, 0), ser.colDir, -ser.rowDir));
    scan.origin = ser.first + (ser.cols - 1) * ser.pixelSpacing[1] * ser.rowDir;
    const LabelMap m = loadOn(path, &scan);
    EXPECT_NO_THROW(checkLabelGrid(m, scan));
    std::size_t bad = 0;
    for (int s = 0; s < ser.slices; ++s)
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) bad += m.at(s, r, ser.cols - 1 - c) != threeSegments(c, r, s);
    EXPECT_EQ(bad, 0u);
}

TEST(SegLabels, OverlappingSegmentsTheHigherNumberWins) {
    TempDir t("seg-overlap");
    const Series ser;
    const Volume scan = loadVolume(writeSeries(t, ser, [](int, int, int) { return 0; }));
    auto a = [](int c, int, int s) { return c < 5 && s >= 3 && s <= 5 ? 1 : 0; };
    auto b = [](int c, int, int s) { return c >= 3 && s >= 4 && s <= 6 ? 2 : 0; };
    SegSpec spec = specFor(ser);
    spec.segments = {{"A", std::nullopt}, {"B", std::nullopt}};
    addFrames(spec, ser, b, 2);  // the higher number first: the order of frames does not matter
    addFrames(spec, ser, a, 1);
    const std::string path = t.file("overlap.dcm");
    writeSeg(path, spec);
    const LabelMap m = loadOn(path, &scan);
    std::size_t bad = 0;
    for (int s = 0; s < ser.slices; ++s)
        for (int r = 0; r < ser.rows; ++r)
            for (int c = 0; c < ser.cols; ++c) {
                const glm::dvec3 p = ser.position(s) + c * 0.75 * ser.rowDir + r * 0.5 * ser.colDir;
                const glm::dvec3 x = glm::inverse(scan.direction()) * (p - scan.origin) / scan.spacing();
                const int want = std::max(a(c, r, s), b(c, r, s));
                bad += m.at(int(std::lround(x.x)), int(std::lround(x.y)), int(std::lround(x.z))) != want;
            }
    EXPECT_EQ(bad, 0u);
    // Columns 3 and 4 of 6 rows on slices 4 and 5.
    const bool noted = std::any_of(m.notes.begin(), m.notes.end(), [](const std::string& n) {
        return n.find("24 voxels lie in more than one segment") != std::string::npos;
    });
    EXPECT_TRUE(noted) << ::testing::PrintToString(m.notes);
}

TEST(SegLabels, FractionalVoxelsBelongFromHalfTheMaximum) {
    TempDir t("seg-frac");
    const Series ser;
    SegSpec spec = specFor(ser);
    spec.fractional = true;
    spec.maxFractional = 200;
    spec.segments = {{"Probable", std::nullopt}, {"Other", std::nullopt}};
    for (int s : {4, 5}) {
        SegFrameSpec f;
        f.segment = s == 4 ? 1 : 2;
        f.position = ser.position(s);
        for (int p = 0; p < ser.rows * ser.cols; ++p) f.pixels.push_back(std::uint8_t(p % 2 ? 99 + p % 4 : (p * 37) % 201));
        spec.frames.push_back(f);
    }
    const std::string path = t.file("frac.dcm");
    writeSeg(path, spec);
    const LabelMap m = loadLabelMap(path);
    ASSERT_EQ(m.dims, glm::ivec3(8, 6, 2));
    std::size_t bad = 0;
    for (int k = 0; k < 2; ++k)
        for (int p = 0; p < ser.rows * ser.cols; ++p) {
            const int v = spec.frames[std::size_t(k)].pixels[std::size_t(p)];
            bad += m.at(p % ser.cols, p / ser.cols, k) != (v >= 100 ? k + 1 : 0);
        }
    EXPECT_EQ(bad, 0u);
    const bool noted = std::any_of(m.notes.begin(), m.notes.end(), [](const std::string& n) {
        return n.find("at least half of the MaximumFractionalValue (200)") != std::string::npos;
    });
    EXPECT_TRUE(noted) << ::testing::PrintToString(m.notes);
}

// 5 x 3 pixels a frame: the frames do not start on byte boundaries in the packed pixel data.
TEST(SegLabels, BinaryFramesOfAnyPixelCountUnpack) {
    TempDir t("seg-odd");
    Series ser;
    ser.rows = 3;
    ser.cols = 5;
    auto label = [](int c, int r, int s) { return (c * 3 + r * 5 + s) % 4 == 0 ? 1 : (c + s) % 3 == 0 ? 2 : 0; };
    const Volume scan = loadVolume(writeSeries(t, ser, label));
    SegSpec spec = specFor(ser);
    spec.segments = {{"One", std::nullopt}, {"Two", std::nullopt}};
    addFrames(spec, ser, label, 1);
    addFrames(spec, ser, label, 2);
    shuffle(spec, 11);
    const std::string path = t.file("odd.dcm");
    writeSeg(path, spec);
    repackBinaryFrames(path, spec);  // DCMTK 3.6.7 packs such frames wrongly
    EXPECT_EQ(mismatches(loadOn(path, &scan), scan), 0u);
}

// ---- files that must be refused ------------------------------------------------------------

namespace {

struct BadSeg {
    TempDir t{"seg-bad"};
    Series ser;
    Volume scan;
    SegSpec spec;
    std::string path;
    BadSeg() {
        scan = loadVolume(writeSeries(t, ser, threeSegments));
        spec = specFor(ser);
        spec.segments = {{"Liver", std::nullopt}, {"Kidney", std::nullopt}, {"Tumour", std::nullopt}};
        for (int g = 1; g <= 3; ++g) addFrames(spec, ser, threeSegments, g);
        path = t.file("bad.dcm");
    }
    void edit(const std::function<void(DcmDataset&)>& f) const {
        DcmFileFormat ff;
        ASSERT_TRUE(ff.loadFile(path.c_str()).good());
        f(*ff.getDataset());
        ASSERT_TRUE(ff.saveFile(path.c_str(), EXS_LittleEndianExplicit).good());
    }
    // The message of loading with the scan (or without): it names the file and says `what`.
    void expectRefused(const std::string& what, bool withScan = true) const {
        const std::string msg = expectInputError([&] { loadOn(path, withScan ? &scan : nullptr); });
        EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << msg;
        std::cout << "  " << msg << "\n";
    }
};

} // namespace

TEST(SegMalformed, NoFrames) {
    BadSeg b;
    writeSeg(b.path, b.spec);
    b.edit([](DcmDataset& d) {
        d.putAndInsertString(DCM_NumberOfFrames, "0");
        d.findAndDeleteElement(DCM_PixelData);
        d.findAndDeleteElement(DCM_PerFrameFunctionalGroupsSequence);
    });
    b.expectRefused("holds no frames");
    b.expectRefused("holds no frames", false);
}

TEST(SegMalformed, NoSegments) {
    BadSeg b;
    writeSeg(b.path, b.spec);
    b.edit([](DcmDataset& d) {
        DcmSequenceOfItems* seq = nullptr;
        ASSERT_TRUE(d.findAndGetSequence(DCM_SegmentSequence, seq).good() && seq);
        while (seq->card()) delete seq->remove(0UL);
    });
    b.expectRefused("defines no segments");
}

TEST(SegMalformed, FrameOfAnUndefinedSegment) {
    BadSeg b;
    writeSeg(b.path, b.spec);
    b.edit([](DcmDataset& d) {
        DcmItem* frame = nullptr;
        DcmItem* ident = nullptr;
        ASSERT_TRUE(d.findAndGetSequenceItem(DCM_PerFrameFunctionalGroupsSequence, frame, 2).good());
        ASSERT_TRUE(frame->findAndGetSequenceItem(DCM_SegmentIdentificationSequence, ident, 0).good());
        ident->putAndInsertUint16(DCM_ReferencedSegmentNumber, 7);
    });
    b.expectRefused("frame 3 belongs to segment 7, which the segmentation does not define");
}

TEST(SegMalformed, Truncated) {
    BadSeg b;
    writeSeg(b.path, b.spec);
    const std::string bytes = readFile(b.path);
    writeFile(b.path, bytes.substr(0, bytes.size() * 2 / 3));
    b.expectRefused("truncated");
}

// A header value whose length claims gigabytes (found by fuzz_dicom: the SEG check read it and
// allocated the claim) is not read; the file is refused as what it is, without the allocation.
TEST(SegMalformed, HeaderValueClaimingGigabytes) {
    BadSeg b;
    // Implicit VR little endian: SOP Class UID (0008,0016) of length 0xE0000000, then 3 bytes.
    writeFile(b.path, std::string("\x08\x00\x16\x00\x00\x00\x00\xe0" "1.2", 11));
    const std::string e = expectInputError([&] { loadLabelMap(b.path); });
    EXPECT_NE(e.find(b.path), std::string::npos) << e;
}

TEST(SegMalformed, FrameBetweenTheScansSlices) {
    BadSeg b;
    b.spec.frames[1].position += glm::dvec3(0, 0.7, 0);  // slices 2 mm apart along +y
    writeSeg(b.path, b.spec);
    b.expectRefused("frame 2 lies 0.70 mm beyond the scan's slice");
    b.expectRefused("unevenly spaced", false);
}

TEST(SegMalformed, OtherPixelSpacing) {
    BadSeg b;
    b.spec.pixelSpacing = {0.25, 0.75};
    writeSeg(b.path, b.spec);
    b.expectRefused("the segmentation's pixel spacing is 0.25 x 0.75 mm, the scan's 0.5 x 0.75 mm");
}

TEST(SegMalformed, OtherOrientation) {
    BadSeg b;
    const double a = glm::radians(10.0);  // the frames turned 10 degrees about the slice normal
    b.spec.rowDir = {std::cos(a), 0, -std::sin(a)};
    b.spec.colDir = {-std::sin(a), 0, -std::cos(a)};
    writeSeg(b.path, b.spec);
    b.expectRefused("do not lie in a plane of the scan's grid");
    // Frames in another plane of the grid (here i-k, axial on the coronal scan) are placed when
    // their pixels are the scan's voxels; these are 0.5 mm apart where the scan's slices are 2 mm.
    b.spec.rowDir = {1, 0, 0};
    b.spec.colDir = {0, 1, 0};
    writeSeg(b.path, b.spec);
    b.expectRefused("the segmentation's pixel spacing is 0.5 x 0.75 mm, the scan's 2 x 0.75 mm");
}

TEST(SegMalformed, FrameOutsideTheScan) {
    BadSeg b;
    b.spec.frames[0].position = b.ser.position(12);
    writeSeg(b.path, b.spec);
    b.expectRefused("frame 1 lies outside the scan");
    b.spec.frames[0].position = b.ser.position(9) + glm::dvec3(0, 0.6, 0);  // past the last slice
    writeSeg(b.path, b.spec);
    b.expectRefused("frame 1 lies outside the scan");
}

TEST(SegMalformed, FrameShiftedWithinItsPlane) {
    BadSeg b;
    b.spec.frames[4].position += 0.3 * b.ser.rowDir;  // columns 0.75 mm apart
    writeSeg(b.path, b.spec);
    b.expectRefused("frame 5 is shifted 0.30 mm within its plane off the scan's voxel centres");
    b.expectRefused("frame 5 is shifted 0.30 mm within its plane from frame 1", false);
}

// ---- the shared MR series ------------------------------------------------------------------

namespace {

std::string shared(const std::string& rel) { return std::string(HALO_SHARED_DATA) + "/" + rel; }

struct SourceSlice {
    std::vector<double> ipp, iop, spacing;
    int rows = 0, cols = 0;
    std::vector<std::uint16_t> pixels;
};

SourceSlice readSource(const std::string& path) {
    DcmFileFormat ff;
    EXPECT_TRUE(ff.loadFile(path.c_str()).good()) << path;
    DcmDataset* d = ff.getDataset();
    SourceSlice s;
    auto numbers = [&](const DcmTagKey& k, int n, std::vector<double>& out) {
        for (int i = 0; i < n; ++i) {
            Float64 v = 0;
            EXPECT_TRUE(d->findAndGetFloat64(k, v, unsigned(i)).good());
            out.push_back(v);
        }
    };
    numbers(DCM_ImagePositionPatient, 3, s.ipp);
    numbers(DCM_ImageOrientationPatient, 6, s.iop);
    numbers(DCM_PixelSpacing, 2, s.spacing);
    Uint16 r = 0, c = 0;
    d->findAndGetUint16(DCM_Rows, r);
    d->findAndGetUint16(DCM_Columns, c);
    s.rows = r;
    s.cols = c;
    const Uint16* px = nullptr;
    unsigned long n = 0;
    EXPECT_TRUE(d->findAndGetUint16Array(DCM_PixelData, px, &n).good());
    s.pixels.assign(px, px + n);
    return s;
}

} // namespace

// The real series thresholded into two segments; the SEG copies each file's position and
// orientation, leaves out every third file, lists its frames shuffled, and loads back equal.
// HALO_SEG_OUT=FILE keeps the SEG (for trying halo-render --labels by hand).
TEST(SegSharedData, MrSeriesThresholdedIntoTwoSegmentsLoadsBackExactly) {
    const std::string dir = shared("dicom_series_mr");
    if (!fs::exists(dir)) GTEST_SKIP() << "shared data not found: " << dir;
    const Volume scan = loadVolume(dir);
    const glm::ivec3 n = scan.dims();
    const int t1 = int(scan.maxValue() * 0.12), t2 = int(scan.maxValue() * 0.35);
    auto label = [&](double v) { return v >= t2 ? 2 : v >= t1 ? 1 : 0; };
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".dcm") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    ASSERT_EQ(int(files.size()), n.z);

    SegSpec spec;
    spec.segments = {{"Tissue", glm::dvec3(0.9, 0.6, 0.4)}, {"Bright", glm::dvec3(0.3, 0.7, 1.0)}};
    std::vector<int> kept(std::size_t(n.z), 0);  // the scan's slices the SEG covers
    for (std::size_t f = 0; f < files.size(); ++f) {
        const SourceSlice src = readSource(files[f]);
        ASSERT_EQ(src.pixels.size(), std::size_t(n.x) * n.y);
        // Its slice in the scan, by content (not by the geometry under test).
        int k = -1;
        for (int z = 0; z < n.z && k < 0; ++z) {
            bool same = true;
            for (int p = 0; p < n.x * n.y && same; ++p) same = scan.value(p % n.x, p / n.x, z) == src.pixels[std::size_t(p)];
            if (same) k = z;
        }
        ASSERT_GE(k, 0) << files[f];
        spec.rows = src.rows;
        spec.cols = src.cols;
        spec.rowDir = {src.iop[0], src.iop[1], src.iop[2]};
        spec.colDir = {src.iop[3], src.iop[4], src.iop[5]};
        spec.pixelSpacing = {src.spacing[0], src.spacing[1]};
        if (f % 3 == 1) continue;
        kept[std::size_t(k)] = 1;
        for (int g = 1; g <= 2; ++g) {
            SegFrameSpec fr;
            fr.segment = g;
            fr.position = {src.ipp[0], src.ipp[1], src.ipp[2]};
            for (std::uint16_t v : src.pixels) fr.pixels.push_back(label(v) == g);
            spec.frames.push_back(fr);
        }
    }
    shuffle(spec, 35);
    TempDir t("seg-mr");
    const std::string path = t.file("mr-seg.dcm");
    writeSeg(path, spec);
    if (const char* keep = std::getenv("HALO_SEG_OUT")) fs::copy_file(path, keep, fs::copy_options::overwrite_existing);

    const LabelMap m = loadOn(path, &scan);
    EXPECT_NO_THROW(checkLabelGrid(m, scan));
    std::size_t bad = 0, set = 0;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i) {
                const int want = kept[std::size_t(k)] ? label(scan.value(i, j, k)) : 0;
                bad += m.at(i, j, k) != want;
                set += want != 0;
            }
    EXPECT_EQ(bad, 0u);
    EXPECT_GT(set, 10000u);
    EXPECT_EQ(m.entries[1].name, "Tissue");
    EXPECT_EQ(m.entries[2].name, "Bright");
    EXPECT_EQ(m.voxelCounts[1] + m.voxelCounts[2], set);
}
