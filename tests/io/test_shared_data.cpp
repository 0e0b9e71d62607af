// The real scans in ../shared/data open with the right dims, spacing, orientation and values.
#include "halo/VolumeIO.h"

#include <gtest/gtest.h>

#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace halo;

namespace {

std::string shared(const std::string& rel) { return std::string(HALO_SHARED_DATA) + "/" + rel; }

#define REQUIRE_SHARED(rel)                                                                     \
    if (!fs::exists(shared(rel)))                                                               \
        GTEST_SKIP() << "shared data not found: " << shared(rel)                                \
                     << " (../shared/data is absent on this machine)";

void expectDir(const Volume& v, glm::dvec3 i, glm::dvec3 j, glm::dvec3 k, double tol = 1e-6) {
    const glm::dmat3 d = v.direction();
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(d[0][a], i[a], tol) << "i axis component " << a;
        EXPECT_NEAR(d[1][a], j[a], tol) << "j axis component " << a;
        EXPECT_NEAR(d[2][a], k[a], tol) << "k axis component " << a;
    }
}

void expectSpacing(const Volume& v, glm::dvec3 s, double tol = 1e-6) {
    EXPECT_NEAR(v.spacing().x, s.x, tol);
    EXPECT_NEAR(v.spacing().y, s.y, tol);
    EXPECT_NEAR(v.spacing().z, s.z, tol);
}

const glm::dvec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

} // namespace

TEST(SharedData, CtHeadNrrdPatternBigEndian) {
    REQUIRE_SHARED("cthead_unc/CThead.nhdr");
    VolumeInfo info;
    Volume v = loadVolume(shared("cthead_unc/CThead.nhdr"), {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(256, 256, 113));
    EXPECT_EQ(v.type(), VoxelType::Int16);
    expectSpacing(v, {1, 1, 2});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 3272);
    expectDir(v, X, Y, Z);
    EXPECT_NE(info.format.find("113 files"), std::string::npos) << info.format;
    EXPECT_EQ(info.sourceType, "int16 big-endian");
}

TEST(SharedData, HeadsqQuarterNrrdFileList) {
    REQUIRE_SHARED("headsq_quarter/quarter.nhdr");
    Volume v = loadVolume(shared("headsq_quarter/quarter.nhdr"));
    EXPECT_EQ(v.dims(), glm::ivec3(64, 64, 93));
    EXPECT_EQ(v.type(), VoxelType::Int16);
    expectSpacing(v, {3.2, 3.2, 1.5});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 3926);
    // Its space is "3D-left-handed": taken as L, P, I, a left-handed frame (the face is upright
    // from the anterior view; LPS, right-handed, would mirror it upside down).
    EXPECT_EQ(orientationCode(v.direction()), "LPI");
}

TEST(SharedData, WalnutVoreenVvd) {
    REQUIRE_SHARED("walnut_ct/walnut.vvd");
    VolumeInfo info;
    Volume v = loadVolume(shared("walnut_ct/walnut.vvd"), {}, &info);
    EXPECT_EQ(info.format, "Voreen .vvd");
    EXPECT_EQ(v.dims(), glm::ivec3(128, 96, 114));
    EXPECT_EQ(v.type(), VoxelType::UInt16);
    expectSpacing(v, {0.015625, 0.015625, 0.015625});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 22526); // the .vvd's normalised max 0.34372473 * 65535
}

TEST(SharedData, WalnutVoreenDat) {
    REQUIRE_SHARED("walnut_ct/walnut.dat");
    VolumeInfo info;
    Volume v = loadVolume(shared("walnut_ct/walnut.dat"), {}, &info);
    EXPECT_EQ(info.format, "Voreen .dat");
    EXPECT_EQ(v.dims(), glm::ivec3(128, 96, 114));
    EXPECT_EQ(v.type(), VoxelType::UInt16);
    expectSpacing(v, {1, 1, 1}); // the .dat says SliceThickness 1 1 1
    EXPECT_EQ(v.maxValue(), 22526);
}

TEST(SharedData, ToothRawDimsInName) {
    REQUIRE_SHARED("tooth_ct/tooth_103x94x161_uint8.raw");
    Volume v = loadVolume(shared("tooth_ct/tooth_103x94x161_uint8.raw"));
    EXPECT_EQ(v.dims(), glm::ivec3(103, 94, 161));
    EXPECT_EQ(v.type(), VoxelType::UInt8);
    expectSpacing(v, {1, 1, 1});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 255);
}

TEST(SharedData, FlairNrrdGzipOblique) {
    REQUIRE_SHARED("flair_nrrd/FLAIR.nrrd");
    VolumeInfo info;
    Volume v = loadVolume(shared("flair_nrrd/FLAIR.nrrd"), {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(124, 160, 140));
    EXPECT_EQ(v.type(), VoxelType::UInt8);
    expectSpacing(v, {1, 1, 1}, 1e-6);
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 255);
    // space: left-posterior-superior, so the directions are used as they are.
    expectDir(v, {-0.99359200921208746, 0.04970492721885441, -0.10151029228632795},
              {-0.016005020190061219, -0.95093665139041228, -0.30897139733494045},
              {-0.11188725988575336, -0.30536684015686016, 0.94563858529983524}, 1e-6);
    EXPECT_EQ(orientationCode(v.direction()), "Ras"); // lower case: oblique axes
    EXPECT_NEAR(info.origin.x, 64.898239135742202, 1e-9);
    EXPECT_NE(info.format.find("gzip"), std::string::npos);
}

TEST(SharedData, MetaImageMhaZlib) {
    REQUIRE_SHARED("metaimage/mha.mha");
    VolumeInfo info;
    Volume v = loadVolume(shared("metaimage/mha.mha"), {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(64, 64, 37));
    EXPECT_EQ(v.type(), VoxelType::Int16);
    expectSpacing(v, {3.4375, 3.4375, 3.8}, 1e-9);
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 6690);
    expectDir(v, X, -Y, Z); // TransformMatrix = 1 0 0 0 -1 0 0 0 1
    EXPECT_NE(info.format.find("zlib"), std::string::npos);
}

TEST(SharedData, MetaImageMhdRaw) {
    REQUIRE_SHARED("metaimage/HeadMRVolume.mhd");
    Volume v = loadVolume(shared("metaimage/HeadMRVolume.mhd"));
    EXPECT_EQ(v.dims(), glm::ivec3(48, 62, 42));
    EXPECT_EQ(v.type(), VoxelType::UInt8);
    expectSpacing(v, {4, 4, 4});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 255);
}

TEST(SharedData, DicomSeriesFolder) {
    REQUIRE_SHARED("dicom_series_mr");
    VolumeInfo info;
    Volume v = loadVolume(shared("dicom_series_mr"), {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(256, 256, 35));
    EXPECT_EQ(v.type(), VoxelType::UInt16);
    EXPECT_NEAR(v.spacing().x, 1.016, 0.001);
    EXPECT_NEAR(v.spacing().y, 1.016, 0.001);
    EXPECT_NEAR(v.spacing().z, 4.8, 0.001);
    EXPECT_EQ(v.modality, "MR");
    EXPECT_GE(v.minValue(), 0);
    EXPECT_GT(v.maxValue(), 100);
    EXPECT_LE(v.maxValue(), 4095); // 12 bits stored
    // Sagittal: the slice normal (k) runs left-right.
    const std::string code = orientationCode(v.direction());
    EXPECT_TRUE(code[2] == 'L' || code[2] == 'R' || code[2] == 'l' || code[2] == 'r') << code;
    EXPECT_NEAR(glm::determinant(v.direction()), 1.0, 1e-6);
    for (const auto& n : info.notes) EXPECT_EQ(n.find("missing"), std::string::npos) << n;
}

TEST(SharedData, DicomOneFileOpensItsSeries) {
    REQUIRE_SHARED("dicom_series_mr");
    std::string one;
    for (const auto& e : fs::directory_iterator(shared("dicom_series_mr")))
        if (e.path().extension() == ".dcm") { one = e.path().string(); break; }
    ASSERT_FALSE(one.empty());
    Volume a = loadVolume(one);
    Volume b = loadVolume(shared("dicom_series_mr"));
    EXPECT_EQ(a.dims(), b.dims());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.byteSize()));
    // Sorting along the normal makes slice positions increase along k.
    const auto series = listDicomSeries(shared("dicom_series_mr"));
    ASSERT_EQ(series.size(), 1u);
    EXPECT_EQ(series[0].slices, 35);
}

TEST(SharedData, NiftiCh2Gzip) {
    REQUIRE_SHARED("nifti_ch2/ch2.nii.gz");
    VolumeInfo info;
    Volume v = loadVolume(shared("nifti_ch2/ch2.nii.gz"), {}, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(181, 217, 181));
    EXPECT_EQ(v.type(), VoxelType::UInt8);
    expectSpacing(v, {1, 1, 1});
    EXPECT_EQ(v.minValue(), 0);
    EXPECT_EQ(v.maxValue(), 254);
    // sform = identity in RAS: i -> R... no: +x RAS is Right->Left? +x in RAS points Right, so LPS -x.
    expectDir(v, -X, -Y, Z);
    EXPECT_EQ(orientationCode(v.direction()), "RAS");
    EXPECT_NEAR(info.origin.x, 90, 1e-6);
    EXPECT_NEAR(info.origin.y, 125, 1e-6);
    EXPECT_NEAR(info.origin.z, -71, 1e-6);
}

TEST(SharedData, ProbeIsCheapAndAgrees) {
    REQUIRE_SHARED("cthead_unc/CThead.nhdr");
    VolumeInfo p = probeVolume(shared("cthead_unc/CThead.nhdr"));
    EXPECT_EQ(p.dims, glm::ivec3(256, 256, 113));
    EXPECT_EQ(p.type, VoxelType::Int16);
    VolumeInfo info;
    Volume v = loadVolume(shared("cthead_unc/CThead.nhdr"), {}, &info);
    const std::string text = formatVolumeInfo(v, info);
    EXPECT_NE(text.find("256 x 256 x 113"), std::string::npos) << text;
    EXPECT_NE(text.find("1 x 1 x 2 mm"), std::string::npos) << text;
    EXPECT_NE(text.find("0 .. 3272"), std::string::npos) << text;
    EXPECT_NE(text.find("LPS"), std::string::npos) << text;
}

TEST(SharedData, CtHeadDownsampled) {
    REQUIRE_SHARED("cthead_unc/CThead.nhdr");
    LoadOptions o;
    o.downsample = 2;
    VolumeInfo info;
    Volume v = loadVolume(shared("cthead_unc/CThead.nhdr"), o, &info);
    EXPECT_EQ(v.dims(), glm::ivec3(128, 128, 57));
    expectSpacing(v, {2, 2, 4});
    EXPECT_EQ(info.downsample, 2);
    EXPECT_GT(v.maxValue(), 1000);
    EXPECT_EQ(suggestDownsample(info, 128, std::size_t(1) << 30), 2);
    EXPECT_EQ(suggestDownsample(info, 2048, std::size_t(1) << 30), 1);
}

// The shared MR series compressed by gdcmconv to JPEG 2000 (GDCM decodes it), JPEG-LS and RLE
// (DCMTK) loads with the voxels of the original, bit for bit.
TEST(SharedData, DicomSeriesCompressedCopiesEqualTheOriginal) {
    REQUIRE_SHARED("dicom_series_mr");
#ifndef HALO_GDCMCONV
    GTEST_SKIP() << "gdcmconv not found (Debian package libgdcm-tools, in .ci/packages-io.txt)";
#else
    const std::string src = shared("dicom_series_mr");
    const Volume ref = loadVolume(src);
    const fs::path tmp = fs::temp_directory_path() / ("halo-io-mr-" + std::to_string(::getpid()));
    for (const std::string mode : {"--j2k", "--jpegls", "--rle"}) {
        const fs::path dir = tmp / mode.substr(2);
        fs::create_directories(dir);
        int files = 0;
        for (const auto& e : fs::directory_iterator(src)) {
            if (e.path().extension() != ".dcm") continue;
            const std::string cmd = std::string(HALO_GDCMCONV) + " " + mode + " '" + e.path().string() + "' '" +
                                    (dir / e.path().filename()).string() + "'";
            ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
            ++files;
        }
        EXPECT_EQ(files, 35);
        const Volume v = loadVolume(dir.string());
        ASSERT_EQ(v.dims(), ref.dims()) << mode;
        ASSERT_EQ(v.byteSize(), ref.byteSize()) << mode;
        EXPECT_EQ(std::memcmp(v.data(), ref.data(), ref.byteSize()), 0) << mode << ": voxels differ";
    }
    std::error_code ec;
    fs::remove_all(tmp, ec);
#endif
}
