// Files the tests write themselves: every format and its options load back exactly.
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

using namespace halo;
using namespace halo::test;

namespace {

const glm::ivec3 D(5, 4, 3);

template <class T> void expectVoxels(const Volume& v, const std::vector<T>& want, double scale = 1, double off = 0) {
    ASSERT_EQ(v.voxelCount(), want.size());
    std::size_t n = 0;
    for (int k = 0; k < v.dims().z; ++k)
        for (int j = 0; j < v.dims().y; ++j)
            for (int i = 0; i < v.dims().x; ++i, ++n)
                ASSERT_NEAR(v.value(i, j, k), static_cast<double>(want[n]) * scale + off, 1e-4)
                    << "voxel " << i << "," << j << "," << k;
}

std::string nrrdHead(const std::string& type, glm::ivec3 d, const std::string& extra) {
    return "NRRD0004\n# test\ntype: " + type + "\ndimension: 3\nsizes: " + std::to_string(d.x) + " " + std::to_string(d.y) +
           " " + std::to_string(d.z) + "\n" + extra;
}

} // namespace

TEST(RoundTrip, NrrdAttachedRawLittleAndBig) {
    TempDir t("nrrd");
    const auto v16 = ramp<std::int16_t>(D);
    writeFile(t.file("le.nrrd"), nrrdHead("short", D, "endian: little\nencoding: raw\nspacings: 0.5 0.25 2\n\n") + bytesOf(v16));
    writeFile(t.file("be.nrrd"), nrrdHead("int16", D, "endian: big\nencoding: raw\nspacings: 0.5 0.25 2\n\n") + bytesOfSwapped(v16));
    for (const char* f : {"le.nrrd", "be.nrrd"}) {
        Volume v = loadVolume(t.file(f));
        EXPECT_EQ(v.type(), VoxelType::Int16);
        EXPECT_EQ(v.dims(), D);
        EXPECT_EQ(v.spacing(), glm::dvec3(0.5, 0.25, 2));
        expectVoxels(v, v16);
    }
}

TEST(RoundTrip, NrrdGzipDetachedListPatternSkips) {
    TempDir t("nrrd2");
    const auto v8 = ramp<std::uint8_t>(D);
    const std::string raw = bytesOf(v8);
    writeFile(t.file("gz.nrrd"), nrrdHead("uchar", D, "encoding: gzip\n\n") + gzipBytes(raw));
    writeFile(t.file("data.raw"), raw);
    writeFile(t.file("single.nhdr"), nrrdHead("uchar", D, "encoding: raw\ndata file: data.raw\n"));
    // List and pattern: one file per slice.
    const std::size_t slice = static_cast<std::size_t>(D.x) * D.y;
    for (int k = 0; k < D.z; ++k) {
        writeFile(t.file("s" + std::to_string(k)), raw.substr(k * slice, slice));
        writeFile(t.file("p" + std::string(k < 10 ? "00" : "0") + std::to_string(k * 2 + 1) + ".gz"), gzipBytes(raw.substr(k * slice, slice)));
    }
    writeFile(t.file("list.nhdr"), nrrdHead("uchar", D, "encoding: raw\ndata file: LIST\ns0\ns1\ns2\n"));
    writeFile(t.file("pattern.nhdr"), nrrdHead("uchar", D, "encoding: gzip\ndata file: p%03d.gz 1 5 2\n"));
    // byte skip -1 (data at the end) and line skip.
    writeFile(t.file("tail.raw"), "junk junk junk" + raw);
    writeFile(t.file("tail.nhdr"), nrrdHead("uchar", D, "encoding: raw\nbyte skip: -1\ndata file: tail.raw\n"));
    writeFile(t.file("lines.raw"), "line one\nline two\n" + raw);
    writeFile(t.file("lines.nhdr"), nrrdHead("uchar", D, "encoding: raw\nline skip: 2\ndata file: lines.raw\n"));
    for (const char* f : {"gz.nrrd", "single.nhdr", "list.nhdr", "pattern.nhdr", "tail.nhdr", "lines.nhdr"}) {
        SCOPED_TRACE(f);
        Volume v = loadVolume(t.file(f));
        EXPECT_EQ(v.type(), VoxelType::UInt8);
        expectVoxels(v, v8);
    }
}

TEST(RoundTrip, NrrdSpaceDirectionsRasToLps) {
    TempDir t("nrrd3");
    const auto v8 = ramp<std::uint8_t>(D);
    writeFile(t.file("ras.nrrd"),
              nrrdHead("uchar", D, "space: right-anterior-superior\nspace directions: (2,0,0) (0,3,0) (0,0,4)\n"
                                   "space origin: (10,20,30)\nencoding: raw\n\n") + bytesOf(v8));
    VolumeInfo info;
    Volume v = loadVolume(t.file("ras.nrrd"), {}, &info);
    EXPECT_EQ(v.spacing(), glm::dvec3(2, 3, 4));
    EXPECT_EQ(v.direction()[0], glm::dvec3(-1, 0, 0));
    EXPECT_EQ(v.direction()[1], glm::dvec3(0, -1, 0));
    EXPECT_EQ(v.direction()[2], glm::dvec3(0, 0, 1));
    EXPECT_EQ(info.origin, glm::dvec3(-10, -20, 30));
    EXPECT_EQ(orientationCode(v.direction()), "RAS");
}

TEST(RoundTrip, Nrrd2DAndInt32AndDouble) {
    TempDir t("nrrd4");
    const glm::ivec3 d2(6, 5, 1);
    const auto v8 = ramp<std::uint8_t>(d2);
    writeFile(t.file("img.nrrd"), "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 6 5\nencoding: raw\n\n" + bytesOf(v8));
    Volume a = loadVolume(t.file("img.nrrd"));
    EXPECT_EQ(a.dims(), d2);
    expectVoxels(a, v8);
    // int32 values that fit int16 load as int16; others as float32.
    std::vector<std::int32_t> small = ramp<std::int32_t>(D);
    small[3] = -1000;
    writeFile(t.file("i32.nrrd"), nrrdHead("int", D, "endian: little\nencoding: raw\n\n") + bytesOf(small));
    VolumeInfo info;
    Volume b = loadVolume(t.file("i32.nrrd"), {}, &info);
    EXPECT_EQ(b.type(), VoxelType::Int16);
    expectVoxels(b, small);
    std::vector<std::int32_t> big = small;
    big[0] = 1000000;
    writeFile(t.file("i32big.nrrd"), nrrdHead("int", D, "endian: little\nencoding: raw\n\n") + bytesOf(big));
    Volume c = loadVolume(t.file("i32big.nrrd"));
    EXPECT_EQ(c.type(), VoxelType::Float32);
    expectVoxels(c, big);
    const auto iv = ramp<int>(D);
    std::vector<double> dv(iv.begin(), iv.end());
    for (auto& x : dv) x = x * 0.25 - 3;
    writeFile(t.file("f64.nrrd"), nrrdHead("double", D, "endian: little\nencoding: raw\n\n") + bytesOf(dv));
    Volume e = loadVolume(t.file("f64.nrrd"));
    EXPECT_EQ(e.type(), VoxelType::Float32);
    expectVoxels(e, dv);
}

TEST(RoundTrip, NiftiScaleQformSform) {
    TempDir t("nii");
    const auto v8 = ramp<std::uint8_t>(D);
    NiftiSpec s;
    s.dims = D;
    s.pixdim = {0.5, 0.6, 0.7};
    // Integer scaling: uint8 * 2 + 1 fits uint16.
    s.slope = 2;
    s.inter = 1;
    writeFile(t.file("a.nii"), niftiHeader(s) + bytesOf(v8));
    Volume a = loadVolume(t.file("a.nii"));
    EXPECT_EQ(a.type(), VoxelType::UInt16);
    expectVoxels(a, v8, 2, 1);
    EXPECT_NEAR(a.spacing().x, 0.5, 1e-6);
    // Non-integer scaling: float32.
    s.slope = 0.5;
    s.inter = -2;
    writeFile(t.file("b.nii.gz"), gzipBytes(niftiHeader(s) + bytesOf(v8)));
    Volume b = loadVolume(t.file("b.nii.gz"));
    EXPECT_EQ(b.type(), VoxelType::Float32);
    expectVoxels(b, v8, 0.5, -2);
    // qform: 90 degrees about z (b=c=0, d=sin(45deg)), in RAS; LPS flips x and y.
    s.slope = 0;
    s.inter = 0;
    s.qformCode = 1;
    s.quat[2] = std::sqrt(0.5);
    writeFile(t.file("q.nii"), niftiHeader(s) + bytesOf(v8));
    Volume q = loadVolume(t.file("q.nii"));
    // RAS: i -> +y (anterior), j -> -x (right). LPS: i -> (0,-1,0), j -> (1,0,0).
    EXPECT_NEAR(q.direction()[0].y, -1, 1e-6);
    EXPECT_NEAR(q.direction()[1].x, 1, 1e-6);
    EXPECT_NEAR(q.direction()[2].z, 1, 1e-6);
    EXPECT_NEAR(q.spacing().y, 0.6, 1e-6);
    // sform wins over qform and gives spacing from its columns.
    s.sformCode = 2;
    double sr[3][4] = {{0, 0, 3, 1}, {2, 0, 0, 2}, {0, -1.5, 0, 3}};
    std::memcpy(s.srow, sr, sizeof sr);
    writeFile(t.file("s.nii"), niftiHeader(s) + bytesOf(v8));
    VolumeInfo info;
    Volume sv = loadVolume(t.file("s.nii"), {}, &info);
    EXPECT_NEAR(sv.spacing().x, 2, 1e-6);
    EXPECT_NEAR(sv.spacing().y, 1.5, 1e-6);
    EXPECT_NEAR(sv.spacing().z, 3, 1e-6);
    EXPECT_NEAR(sv.direction()[0].y, -1, 1e-6); // RAS +y -> LPS -y
    EXPECT_NEAR(sv.direction()[1].z, -1, 1e-6);
    EXPECT_NEAR(sv.direction()[2].x, -1, 1e-6);
    EXPECT_NEAR(info.origin.x, -1, 1e-6);
}

// Analyze 7.5: a .hdr/.img pair with NIfTI-1's layout but no magic and no orientation. It loads
// with its pixdim, SPM's scale factor (funused1, scl_slope's bytes) and the LAS caveat in a note,
// and big-endian files too (the byte order from sizeof_hdr).
// NRRD spaces without anatomy: a right-handed one is taken as LPS, a left-handed one as LPI (its
// third axis inferior), with and without space directions.
TEST(RoundTrip, NrrdSpaceHandedness) {
    TempDir t("handed");
    const auto v8 = ramp<std::uint8_t>(D);
    writeFile(t.file("l.nrrd"), nrrdHead("uchar", D, "space: 3D-left-handed\nspacings: 1 1 2\nencoding: raw\n\n") + bytesOf(v8));
    writeFile(t.file("r.nrrd"), nrrdHead("uchar", D, "space: 3D-right-handed\nencoding: raw\n\n") + bytesOf(v8));
    writeFile(t.file("ld.nrrd"), nrrdHead("uchar", D, "space: 3D-left-handed\nspace directions: (1,0,0) (0,1,0) (0,0,2)\n"
                                                     "encoding: raw\n\n") + bytesOf(v8));
    EXPECT_EQ(orientationCode(loadVolume(t.file("l.nrrd")).direction()), "LPI");
    EXPECT_EQ(orientationCode(loadVolume(t.file("r.nrrd")).direction()), "LPS");
    const Volume ld = loadVolume(t.file("ld.nrrd"));
    EXPECT_EQ(orientationCode(ld.direction()), "LPI");
    EXPECT_NEAR(ld.spacing().z, 2, 1e-12);
}

TEST(RoundTrip, Analyze75Pair) {
    TempDir t("analyze");
    const auto v16 = ramp<std::int16_t>(D);
    NiftiSpec s;
    s.dims = D;
    s.datatype = 4;
    s.bitpix = 16;
    s.pixdim = {0.9, 0.8, 2.5};
    s.voxOffset = 0;
    s.slope = 2;
    std::string h = niftiHeader(s).substr(0, 348);
    std::memcpy(h.data() + 344, "\0\0\0\0", 4);       // no magic
    std::memcpy(h.data() + 252, "\0\x05\0\x05", 4);  // Analyze's orient and originator, not qform/sform codes
    writeFile(t.file("brain.hdr"), h);
    writeFile(t.file("brain.img"), bytesOf(v16));
    VolumeInfo info;
    Volume a = loadVolume(t.file("brain.hdr"), {}, &info);
    EXPECT_EQ(info.format, "Analyze 7.5");
    EXPECT_EQ(a.dims(), D);
    expectVoxels(a, v16, 2, 0);
    EXPECT_NEAR(a.spacing().x, 0.9, 1e-6);
    EXPECT_NEAR(a.spacing().z, 2.5, 1e-6);
    EXPECT_NEAR(a.direction()[0].x, 1, 1e-12);  // i -> patient left (LPS +x)
    EXPECT_NEAR(a.direction()[1].y, -1, 1e-12); // j -> anterior
    bool caveat = false;
    for (const std::string& n : info.notes) caveat |= n.find("no reliable orientation") != std::string::npos;
    EXPECT_TRUE(caveat);
    // Big-endian: every header field and the voxels swapped.
    std::string be = h;
    auto swapAt = [&](std::size_t off, std::size_t n) { std::reverse(be.begin() + long(off), be.begin() + long(off + n)); };
    swapAt(0, 4);
    for (int i = 0; i < 8; ++i) swapAt(40 + 2 * i, 2);
    swapAt(70, 2);
    swapAt(72, 2);
    for (int i = 0; i < 8; ++i) swapAt(76 + 4 * i, 4);
    swapAt(108, 4);
    swapAt(112, 4);
    std::string img = bytesOf(v16);
    for (std::size_t i = 0; i + 1 < img.size(); i += 2) std::swap(img[i], img[i + 1]);
    writeFile(t.file("be.hdr"), be);
    writeFile(t.file("be.img"), img);
    expectVoxels(loadVolume(t.file("be.hdr")), v16, 2, 0);
    // Without its .img it names the missing file.
    writeFile(t.file("alone.hdr"), h);
    try {
        loadVolume(t.file("alone.hdr"));
        ADD_FAILURE() << "loaded a header without its image";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("alone.img"), std::string::npos) << e.what();
    }
}

TEST(RoundTrip, Nifti2AndTypes) {
    TempDir t("nii2");
    std::vector<std::int16_t> v16 = ramp<std::int16_t>(D);
    v16[7] = -300;
    NiftiSpec s;
    s.version = 2;
    s.dims = D;
    s.datatype = 4;
    s.bitpix = 16;
    writeFile(t.file("a.nii"), niftiHeader(s) + bytesOf(v16));
    VolumeInfo info;
    Volume a = loadVolume(t.file("a.nii"), {}, &info);
    EXPECT_EQ(info.format, "NIfTI-2");
    EXPECT_EQ(a.type(), VoxelType::Int16);
    expectVoxels(a, v16);
    // int8 -> int16
    std::vector<std::int8_t> v8(v16.begin(), v16.end());
    for (auto& x : v8) x = static_cast<std::int8_t>(x % 100 - 50);
    s.version = 1;
    s.datatype = 256;
    s.bitpix = 8;
    writeFile(t.file("i8.nii"), niftiHeader(s) + bytesOf(v8));
    Volume b = loadVolume(t.file("i8.nii"));
    EXPECT_EQ(b.type(), VoxelType::Int16);
    expectVoxels(b, v8);
}

TEST(RoundTrip, MetaImageLocalZlibDetachedMsb) {
    TempDir t("mha");
    const auto v16 = ramp<std::uint16_t>(D, 4000);
    const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 5 4 3\nElementSpacing = 1.5 2 2.5\n"
                             "TransformMatrix = 0 1 0 1 0 0 0 0 1\nElementType = MET_USHORT\n";
    writeFile(t.file("raw.mha"), head + "ElementDataFile = LOCAL\n" + bytesOf(v16));
    writeFile(t.file("z.mha"), head + "CompressedData = True\nElementDataFile = LOCAL\n" + zlibBytes(bytesOf(v16)));
    writeFile(t.file("d.raw"), bytesOfSwapped(v16));
    writeFile(t.file("d.mhd"), head + "ElementByteOrderMSB = True\nElementDataFile = d.raw\n");
    for (const char* f : {"raw.mha", "z.mha", "d.mhd"}) {
        SCOPED_TRACE(f);
        Volume v = loadVolume(t.file(f));
        EXPECT_EQ(v.type(), VoxelType::UInt16);
        EXPECT_EQ(v.spacing(), glm::dvec3(1.5, 2, 2.5));
        EXPECT_EQ(v.direction()[0], glm::dvec3(0, 1, 0));
        EXPECT_EQ(v.direction()[1], glm::dvec3(1, 0, 0));
        expectVoxels(v, v16);
    }
}

TEST(RoundTrip, RawNameAndOptions) {
    TempDir t("raw");
    const auto v16 = ramp<std::uint16_t>(D, 3000);
    writeFile(t.file("vol_5x4x3_uint16.raw"), bytesOf(v16));
    writeFile(t.file("vol_5x4x3_uint16_be.raw"), bytesOfSwapped(v16));
    writeFile(t.file("plain.bin"), "HDR!" + bytesOf(v16));
    Volume a = loadVolume(t.file("vol_5x4x3_uint16.raw"));
    expectVoxels(a, v16);
    Volume b = loadVolume(t.file("vol_5x4x3_uint16_be.raw"));
    expectVoxels(b, v16);
    LoadOptions o;
    o.rawDims = D;
    o.rawType = "uint16";
    o.rawOffset = 4;
    o.rawSpacing = {0.1, 0.2, 0.3};
    Volume c = loadVolume(t.file("plain.bin"), o);
    expectVoxels(c, v16);
    EXPECT_EQ(c.spacing(), glm::dvec3(0.1, 0.2, 0.3));
}

TEST(RoundTrip, VolVisAndVoreen) {
    TempDir t("dat");
    const auto v16 = ramp<std::uint16_t>(D, 4000);
    const std::uint16_t dims[3] = {5, 4, 3};
    writeFile(t.file("vv.dat"), std::string(reinterpret_cast<const char*>(dims), 6) + bytesOf(v16));
    Volume a = loadVolume(t.file("vv.dat"));
    EXPECT_EQ(a.dims(), D);
    expectVoxels(a, v16);
    writeFile(t.file("v.raw"), bytesOf(v16));
    writeFile(t.file("v.dat"), "ObjectFileName:\tv.raw\nResolution:\t5 4 3\nSliceThickness:\t0.5 0.5 1\nFormat:\t\tUSHORT\nObjectModel:\tI\n");
    writeFile(t.file("v.vvd"), R"(<?xml version="1.0" ?><VoreenData version="1"><Volumes><Volume>
        <RawData filename="v.raw" format="uint16" x="5" y="4" z="3" />
        <MetaData><MetaItem name="Spacing" type="Vec3MetaData"><value x="0.25" y="0.5" z="0.75" /></MetaItem></MetaData>
        </Volume></Volumes></VoreenData>)");
    Volume b = loadVolume(t.file("v.dat"));
    EXPECT_EQ(b.spacing(), glm::dvec3(0.5, 0.5, 1));
    expectVoxels(b, v16);
    Volume c = loadVolume(t.file("v.vvd"));
    EXPECT_EQ(c.spacing(), glm::dvec3(0.25, 0.5, 0.75));
    expectVoxels(c, v16);
}

namespace {
std::vector<std::uint16_t> slicePixels(int rows, int cols, int k) {
    std::vector<std::uint16_t> p(static_cast<std::size_t>(rows) * cols);
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) p[static_cast<std::size_t>(j) * cols + i] = static_cast<std::uint16_t>(100 * k + 10 * j + i);
    return p;
}
} // namespace

TEST(RoundTrip, DicomSeriesSortedRescaledOriented) {
    TempDir t("dcm");
    const std::string dir = t.sub("series");
    // Axial slices written in shuffled name order; the normal is +z, positions 10, 12.5, ... mm.
    const int order[5] = {3, 0, 4, 1, 2};
    for (int n = 0; n < 5; ++n) {
        const int k = order[n];
        DicomSliceSpec s;
        s.position = {-5, -7, 10 + 2.5 * k};
        s.intercept = "-1024";
        s.instance = 5 - k; // instance numbers deliberately disagree with positions
        writeDicomSlice(dir + "/im" + std::to_string(n) + ".dcm", s, slicePixels(s.rows, s.cols, k));
    }
    VolumeInfo info;
    Volume v = loadVolume(dir, {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(6, 8, 5));
    EXPECT_EQ(v.type(), VoxelType::Int16); // 12 bits with intercept -1024
    EXPECT_NEAR(v.spacing().x, 0.75, 1e-9); // column spacing
    EXPECT_NEAR(v.spacing().y, 0.5, 1e-9);  // row spacing
    EXPECT_NEAR(v.spacing().z, 2.5, 1e-9);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(v.value(2, 3, k), 100 * k + 30 + 2 - 1024);
    EXPECT_EQ(v.modality, "CT");
    EXPECT_EQ(info.origin, glm::dvec3(-5, -7, 10));
    EXPECT_EQ(orientationCode(v.direction()), "LPS");
    // A single file opens its whole series.
    Volume one = loadVolume(dir + "/im2.dcm");
    EXPECT_EQ(one.dims(), v.dims());
}

TEST(RoundTrip, DicomNonIntegerSlopeSeveralSeriesMissingSlice) {
    TempDir t("dcm2");
    const std::string dir = t.sub("mixed");
    // Series A: 4 slices, one missing (positions 0, 1, 2, 4), slope 0.5.
    const double zs[4] = {0, 1, 2, 4};
    for (int k = 0; k < 4; ++k) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.100";
        s.position = {0, 0, zs[k]};
        s.slope = "0.5";
        s.instance = k + 1;
        writeDicomSlice(dir + "/a" + std::to_string(k) + ".dcm", s, slicePixels(s.rows, s.cols, k));
    }
    // Series B: 2 slices of another size (sagittal).
    for (int k = 0; k < 2; ++k) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.200";
        s.rows = 4;
        s.cols = 4;
        const double sag[6] = {0, 1, 0, 0, 0, -1};
        std::copy(sag, sag + 6, s.orientation);
        s.position = {k * 3.0, 0, 0};
        s.instance = k + 1;
        writeDicomSlice(dir + "/b" + std::to_string(k) + ".dcm", s, slicePixels(4, 4, k));
    }
    const auto series = listDicomSeries(dir);
    ASSERT_EQ(series.size(), 2u);
    EXPECT_EQ(series[0].uid, "1.2.3.100");
    EXPECT_EQ(series[0].slices, 4);
    VolumeInfo info;
    Volume v = loadVolume(dir, {}, &info);
    EXPECT_EQ(v.dims().z, 4);
    EXPECT_EQ(v.type(), VoxelType::Float32);
    EXPECT_NEAR(v.value(1, 1, 3), 0.5 * (300 + 10 + 1), 1e-6);
    bool sawSeries = false, sawMissing = false;
    for (const auto& n : info.notes) {
        sawSeries |= n.find("2 series; took the largest") != std::string::npos;
        sawMissing |= n.find("missing") != std::string::npos;
    }
    EXPECT_TRUE(sawSeries);
    EXPECT_TRUE(sawMissing);
    // Picking the other series; sagittal: i -> P (0,1,0), j -> I (0,0,-1), k = i x j -> R.
    LoadOptions o;
    o.dicomSeries = "1.2.3.200";
    Volume b = loadVolume(dir, o);
    EXPECT_EQ(b.dims(), glm::ivec3(4, 4, 2));
    EXPECT_EQ(orientationCode(b.direction()), "PIR");
    EXPECT_NEAR(b.spacing().z, 3, 1e-9);
    // Opening a file of series B takes series B.
    Volume b2 = loadVolume(dir + "/b1.dcm");
    EXPECT_EQ(b2.dims(), glm::ivec3(4, 4, 2));
}

// A patient CD: PATIENT/STUDY/SERIES folders of files without extensions and a DICOMDIR at the
// top (written by DCMTK's dcmmkdir where it is installed). Opening the DICOMDIR, or the CD's folder,
// lists both series with patient, study, date and number from their headers, and each series
// loads from it with the voxels of its own folder.
TEST(RoundTrip, PatientCdWithDicomdir) {
    TempDir t("cd");
    const std::string root = t.file("CD");
    auto writeSeries = [&](const std::string& folder, const std::string& uid, int number, int n, int size) {
        fs::create_directories(root + "/" + folder);
        for (int k = 0; k < n; ++k) {
            DicomSliceSpec s;
            s.seriesUid = uid;
            s.seriesNumber = number;
            s.description = "series " + std::to_string(number);
            s.rows = s.cols = size;
            s.position = {0, 0, 2.0 * k};
            s.instance = k + 1;
            char name[16];
            std::snprintf(name, sizeof name, "/IM%05d", k);
            writeDicomSlice(root + "/" + folder + name, s, slicePixels(size, size, k + number * 10));
        }
    };
    writeSeries("PATIENT1/STUDY1/SERIES1", "1.2.3.301", 3, 5, 6);
    writeSeries("PATIENT1/STUDY1/SERIES2", "1.2.3.302", 4, 3, 8);
#ifdef HALO_DCMMKDIR
    const std::string cmd = std::string(HALO_DCMMKDIR) + " -q +I +r +id " + root + " --output-file " + root + "/DICOMDIR";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
#else
    std::printf("[note] dcmmkdir not found (Debian package dcmtk): a stand-in DICOMDIR is used\n");
    writeFile(root + "/DICOMDIR", "not a real DICOMDIR");
#endif
    for (const std::string& open : {root + "/DICOMDIR", root}) {
        const auto series = listDicomSeries(open);
        ASSERT_EQ(series.size(), 2u) << open;
        EXPECT_EQ(series[0].uid, "1.2.3.301");
        EXPECT_EQ(series[0].slices, 5);
        EXPECT_EQ(series[0].patient, "Test^Patient");
        EXPECT_EQ(series[0].study, "halo test study");
        EXPECT_EQ(series[0].date, "20261215");
        EXPECT_EQ(series[0].number, 3);
        EXPECT_EQ(series[1].size, glm::ivec2(8, 8));
        EXPECT_NE(formatDicomSeries(series).find("2026-12-15"), std::string::npos);
        EXPECT_EQ(pickDicomSeries(open, "2"), "1.2.3.302");
        EXPECT_EQ(pickDicomSeries(open, "1.2.3.301"), "1.2.3.301");
        EXPECT_THROW(pickDicomSeries(open, "3"), InputError);
        LoadOptions o;
        o.dicomSeries = "1.2.3.302";
        const Volume fromCd = loadVolume(open, o), direct = loadVolume(root + "/PATIENT1/STUDY1/SERIES2");
        ASSERT_EQ(fromCd.dims(), glm::ivec3(8, 8, 3));
        ASSERT_EQ(fromCd.byteSize(), direct.byteSize());
        EXPECT_EQ(std::memcmp(fromCd.data(), direct.data(), direct.byteSize()), 0);
        // Without a pick: the largest series, and a note that says so.
        VolumeInfo info;
        EXPECT_EQ(loadVolume(open, {}, &info).dims().z, 5);
        EXPECT_EQ(info.seriesUid, "1.2.3.301");
    }
}

// Compressed DICOM: a series copied by GDCM's gdcmconv to JPEG 2000 (decoded by GDCM), JPEG-LS
// and RLE (decoded by DCMTK) loads with the voxels of the uncompressed series, bit for bit; a
// truncated JPEG 2000 file is refused naming the file.
TEST(RoundTrip, CompressedDicomEqualsUncompressed) {
#ifndef HALO_GDCMCONV
    GTEST_SKIP() << "gdcmconv not found (Debian package libgdcm-tools, in .ci/packages-io.txt)";
#else
    TempDir t("j2k");
    const std::string plain = t.file("plain");
    fs::create_directories(plain);
    for (int k = 0; k < 4; ++k) {
        DicomSliceSpec s;
        s.rows = 24;
        s.cols = 20;
        s.position = {0, 0, 1.5 * k};
        s.instance = k + 1;
        std::vector<std::uint16_t> px(std::size_t(s.rows) * s.cols);
        for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint16_t((i * 37 + std::size_t(k) * 911) % 4096);
        writeDicomSlice(plain + "/im" + std::to_string(k) + ".dcm", s, px);
    }
    const Volume ref = loadVolume(plain);
    for (const std::string mode : {"--j2k", "--jpegls", "--rle"}) {
        const std::string dir = t.file(mode.substr(2));
        fs::create_directories(dir);
        for (int k = 0; k < 4; ++k) {
            const std::string cmd = std::string(HALO_GDCMCONV) + " " + mode + " " + plain + "/im" + std::to_string(k) +
                                    ".dcm " + dir + "/im" + std::to_string(k) + ".dcm";
            ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        }
        VolumeInfo info;
        const Volume v = loadVolume(dir, {}, &info);
        ASSERT_EQ(v.dims(), ref.dims()) << mode;
        ASSERT_EQ(v.byteSize(), ref.byteSize()) << mode;
        EXPECT_EQ(std::memcmp(v.data(), ref.data(), ref.byteSize()), 0) << mode << ": voxels differ";
    }
    // A JPEG 2000 stream cut short.
    const std::string cut = t.file("cut");
    fs::create_directories(cut);
    std::string bytes = readFile(t.file("j2k") + "/im0.dcm");
    bytes.resize(bytes.size() - 200);
    writeFile(cut + "/im0.dcm", bytes);
    try {
        loadVolume(cut + "/im0.dcm");
        ADD_FAILURE() << "a truncated JPEG 2000 file loaded";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("im0.dcm"), std::string::npos) << m;
        // Cut short, the encapsulated pixel data's items no longer add up: DCMTK refuses the file.
        EXPECT_TRUE(m.find("JPEG 2000") != std::string::npos || m.find("not readable as DICOM") != std::string::npos) << m;
    }
#endif
}

TEST(RoundTrip, TiffFolderAndMultipage) {
    TempDir t("tif");
    const std::string dir = t.sub("stack");
    const glm::ivec3 d(7, 5, 4);
    const auto v16 = ramp<std::uint16_t>(d, 60000);
    const std::size_t slice = static_cast<std::size_t>(d.x) * d.y;
    OIIO::ImageSpec spec(d.x, d.y, 1, OIIO::TypeDesc::UINT16);
    for (int k = 0; k < d.z; ++k) {
        auto out = OIIO::ImageOutput::create("tiff");
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(dir + "/slice_" + std::to_string(k + 1) + ".tif", spec)); // natural order: 1..4
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, v16.data() + k * slice));
        out->close();
    }
    Volume a = loadVolume(dir);
    EXPECT_EQ(a.dims(), d);
    EXPECT_EQ(a.type(), VoxelType::UInt16);
    expectVoxels(a, v16);
    {
        auto out = OIIO::ImageOutput::create("tiff");
        ASSERT_TRUE(out->supports("multiimage"));
        std::vector<OIIO::ImageSpec> specs(d.z, spec);
        ASSERT_TRUE(out->open(t.file("multi.tif"), d.z, specs.data()));
        for (int k = 0; k < d.z; ++k) {
            if (k) {
                ASSERT_TRUE(out->open(t.file("multi.tif"), spec, OIIO::ImageOutput::AppendSubimage));
            }
            ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, v16.data() + k * slice));
        }
        out->close();
    }
    VolumeInfo info;
    Volume b = loadVolume(t.file("multi.tif"), {}, &info);
    EXPECT_EQ(b.dims(), d);
    expectVoxels(b, v16);
}

TEST(RoundTrip, DownsampleBoxFilter) {
    TempDir t("ds");
    const glm::ivec3 d(5, 4, 3);
    std::vector<float> v(static_cast<std::size_t>(d.x) * d.y * d.z);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i);
    writeFile(t.file("f.nrrd"), nrrdHead("float", d, "endian: little\nencoding: raw\nspacings: 1 1 1\n\n") + bytesOf(v));
    LoadOptions o;
    o.downsample = 2;
    Volume s = loadVolume(t.file("f.nrrd"), o);
    EXPECT_EQ(s.dims(), glm::ivec3(3, 2, 2));
    EXPECT_EQ(s.spacing(), glm::dvec3(2, 2, 2));
    auto at = [&](int i, int j, int k) { return static_cast<double>(v[i + d.x * (j + d.y * k)]); };
    // Full box (0..1)^3 and a partial one at the x edge (i = 4 only), z edge (k = 2 only).
    double full = 0;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) full += at(i, j, k);
    EXPECT_NEAR(s.value(0, 0, 0), full / 8, 1e-4);
    double edge = 0;
    for (int j = 2; j < 4; ++j) edge += at(4, j, 2);
    EXPECT_NEAR(s.value(2, 1, 1), edge / 2, 1e-4);
}

TEST(RoundTrip, ProgressCancelAndLimits) {
    TempDir t("prog");
    const auto v8 = ramp<std::uint8_t>(glm::ivec3(16, 16, 20));
    writeFile(t.file("p_16x16x20_uint8.raw"), bytesOf(v8));
    std::vector<double> seen;
    LoadOptions o;
    o.progress = [&](double f) { seen.push_back(f); return true; };
    loadVolume(t.file("p_16x16x20_uint8.raw"), o);
    ASSERT_FALSE(seen.empty());
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);
    o.progress = [](double f) { return f < 0.5; };
    EXPECT_THROW(loadVolume(t.file("p_16x16x20_uint8.raw"), o), Cancelled);
    LoadOptions small;
    small.maxBytes = 1000;
    try {
        loadVolume(t.file("p_16x16x20_uint8.raw"), small);
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("p_16x16x20_uint8.raw"), std::string::npos) << e.what();
    }
    // The offered smaller load fits.
    const VolumeInfo info = probeVolume(t.file("p_16x16x20_uint8.raw"));
    small.downsample = suggestDownsample(info, 4096, small.maxBytes);
    EXPECT_EQ(small.downsample, 2); // 8x8x10 = 640 bytes
    EXPECT_EQ(loadVolume(t.file("p_16x16x20_uint8.raw"), small).dims(), glm::ivec3(8, 8, 10));
}

TEST(RoundTrip, InfoText) {
    TempDir t("info");
    const auto v16 = ramp<std::int16_t>(D);
    writeFile(t.file("i.nrrd"), nrrdHead("short", D, "endian: big\nencoding: raw\nspacings: 0.5 0.25 2\n\n") + bytesOfSwapped(v16));
    VolumeInfo info;
    Volume v = loadVolume(t.file("i.nrrd"), {}, &info);
    const std::string s = formatVolumeInfo(v, info);
    for (const char* want : {"i.nrrd", "NRRD", "5 x 4 x 3", "0.5 x 0.25 x 2 mm", "int16", "big-endian", "value range: 0 .. 16",
                             "modality:    unknown", "orientation: unknown (the file stores none; LPS assumed)"})
        EXPECT_NE(s.find(want), std::string::npos) << "missing '" << want << "' in\n" << s;
}

// An MR series with localizers: the slices of another orientation and size in the same series
// are left out with a note, the main stack loads.
TEST(RoundTrip, DicomSeriesWithLocalizersLoadsItsMainStack) {
    TempDir t("dcm_loc");
    const std::string dir = t.sub("series");
    for (int k = 0; k < 4; ++k) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.300";
        s.position = {0, 0, double(k)};
        s.instance = k + 2;
        writeDicomSlice(dir + "/ax" + std::to_string(k) + ".dcm", s, slicePixels(s.rows, s.cols, k));
    }
    DicomSliceSpec loc;  // a sagittal localizer of another size, first in the series
    loc.seriesUid = "1.2.3.300";
    loc.rows = 4;
    loc.cols = 4;
    const double sag[6] = {0, 1, 0, 0, 0, -1};
    std::copy(sag, sag + 6, loc.orientation);
    loc.instance = 1;
    writeDicomSlice(dir + "/loc.dcm", loc, slicePixels(4, 4, 9));
    VolumeInfo info;
    const Volume v = loadVolume(dir, {}, &info);
    EXPECT_EQ(v.dims().z, 4);
    bool noted = false;
    for (const auto& n : info.notes) noted = noted || n.find("left out 1 slice(s)") != std::string::npos;
    EXPECT_TRUE(noted);
}
