// VolumeInfo::orientationKnown and Volume::orientationKnown, a format family a test: true only
// where the file states where its axes point, false where the reader assumed a direction (the
// files the tests write themselves; each case's direction is checked too, so a reader that
// changes what it assumes is seen). probeVolume must agree with loadVolume.
#include "TestFiles.h"

#include "halo/VolumeIO.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstring>

using namespace halo;
using namespace halo::test;

namespace {

const glm::ivec3 D(5, 4, 3);

std::string nrrd(const std::string& extra) {
    return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 5 4 3\nencoding: raw\n" + extra + "\n" +
           bytesOf(ramp<std::uint8_t>(D));
}

/// Loads `path` and checks the flag (on the info, the volume and the probe) and the axes' code.
void expectOrientation(const std::string& path, bool known, const std::string& code) {
    SCOPED_TRACE(path);
    VolumeInfo info;
    const Volume v = loadVolume(path, {}, &info);
    EXPECT_EQ(info.orientationKnown, known);
    EXPECT_EQ(v.orientationKnown, known);
    EXPECT_EQ(probeVolume(path).orientationKnown, known);
    EXPECT_EQ(orientationCode(v.direction()), code);
}

} // namespace

TEST(OrientationKnown, Nrrd) {
    TempDir t("orient-nrrd");
    writeFile(t.file("spacings.nrrd"), nrrd("spacings: 1 1 2\n"));
    writeFile(t.file("bare.nrrd"), nrrd(""));
    writeFile(t.file("lps.nrrd"), nrrd("space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,2)\n"));
    writeFile(t.file("ras.nrrd"), nrrd("space: RAS\nspace directions: (1,0,0) (0,1,0) (0,0,-2)\n"));
    // A space without anatomical meaning gives directions, but not the patient's.
    writeFile(t.file("scanner.nrrd"), nrrd("space: scanner-xyz\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n"));
    writeFile(t.file("lefthanded.nrrd"), nrrd("space: 3D-left-handed\nspacings: 1 1 1\n"));
    expectOrientation(t.file("spacings.nrrd"), false, "LPS");
    expectOrientation(t.file("bare.nrrd"), false, "LPS");
    expectOrientation(t.file("lps.nrrd"), true, "LPS");
    expectOrientation(t.file("ras.nrrd"), true, "RAI");
    expectOrientation(t.file("scanner.nrrd"), false, "LPS");
    expectOrientation(t.file("lefthanded.nrrd"), false, "LPI");
}

TEST(OrientationKnown, NiftiAndAnalyze) {
    TempDir t("orient-nii");
    const std::string voxels = bytesOf(ramp<std::uint8_t>(D));
    NiftiSpec s;
    s.dims = D;
    writeFile(t.file("none.nii"), niftiHeader(s) + voxels);
    NiftiSpec q = s;
    q.qformCode = 1;  // identity quaternion: RAS
    writeFile(t.file("qform.nii"), niftiHeader(q) + voxels);
    NiftiSpec f = s;
    f.sformCode = 2;
    f.srow[0][0] = -1;  // i along -x of RAS: towards the patient's left; j A, k S
    writeFile(t.file("sform.nii"), niftiHeader(f) + voxels);
    expectOrientation(t.file("none.nii"), false, "RAS");
    expectOrientation(t.file("qform.nii"), true, "RAS");
    expectOrientation(t.file("sform.nii"), true, "LAS");
    // Analyze 7.5: a .hdr without NIfTI's magic; LAS is assumed.
    NiftiSpec a = s;
    a.voxOffset = 0;
    std::string h = niftiHeader(a).substr(0, 348);
    std::memcpy(h.data() + 344, "\0\0\0\0", 4);
    writeFile(t.file("brain.hdr"), h);
    writeFile(t.file("brain.img"), voxels);
    expectOrientation(t.file("brain.hdr"), false, "LAS");
}

TEST(OrientationKnown, MetaImage) {
    TempDir t("orient-mha");
    const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\n";
    const std::string voxels = bytesOf(ramp<std::uint8_t>(D));
    writeFile(t.file("matrix.mha"), head + "TransformMatrix = 0 1 0 1 0 0 0 0 1\nElementDataFile = LOCAL\n" + voxels);
    writeFile(t.file("identity.mha"), head + "TransformMatrix = 1 0 0 0 1 0 0 0 1\nElementDataFile = LOCAL\n" + voxels);
    writeFile(t.file("none.mha"), head + "ElementDataFile = LOCAL\n" + voxels);
    expectOrientation(t.file("matrix.mha"), true, "PLS");
    expectOrientation(t.file("identity.mha"), true, "LPS");  // stated, even if it is the default
    expectOrientation(t.file("none.mha"), false, "LPS");     // ITK's default, assumed
}

TEST(OrientationKnown, RawAndDatFiles) {
    TempDir t("orient-raw");
    const auto v16 = ramp<std::uint16_t>(D, 4000);
    writeFile(t.file("vol_5x4x3_uint16.raw"), bytesOf(v16));
    const std::uint16_t dims[3] = {5, 4, 3};
    writeFile(t.file("vv.dat"), std::string(reinterpret_cast<const char*>(dims), 6) + bytesOf(v16));
    writeFile(t.file("v.raw"), bytesOf(v16));
    writeFile(t.file("v.dat"), "ObjectFileName:\tv.raw\nResolution:\t5 4 3\nSliceThickness:\t1 1 1\nFormat:\t\tUSHORT\nObjectModel:\tI\n");
    writeFile(t.file("v.vvd"), R"(<?xml version="1.0" ?><VoreenData version="1"><Volumes><Volume>
        <RawData filename="v.raw" format="uint16" x="5" y="4" z="3" /></Volume></Volumes></VoreenData>)");
    for (const char* f : {"vol_5x4x3_uint16.raw", "vv.dat", "v.dat", "v.vvd"}) expectOrientation(t.file(f), false, "LPS");
}

TEST(OrientationKnown, TiffStack) {
    TempDir t("orient-tif");
    const std::string dir = t.sub("stack");
    const auto v8 = ramp<std::uint8_t>(D);
    OIIO::ImageSpec spec(D.x, D.y, 1, OIIO::TypeDesc::UINT8);
    for (int k = 0; k < D.z; ++k) {
        auto out = OIIO::ImageOutput::create("tiff");
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(dir + "/slice_" + std::to_string(k + 1) + ".tif", spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, v8.data() + std::size_t(k) * D.x * D.y));
        out->close();
    }
    expectOrientation(dir, false, "LPS");
}

TEST(OrientationKnown, Dicom) {
    TempDir t("orient-dcm");
    const std::string oriented = t.sub("oriented"), bare = t.sub("bare");
    for (int k = 0; k < 3; ++k) {
        DicomSliceSpec s;
        // Sagittal slices: rows along posterior, columns along inferior, so the normal (k) points
        // right; the positions step along it.
        const double sagittal[6] = {0, 1, 0, 0, 0, -1};
        std::memcpy(s.orientation, sagittal, sizeof sagittal);
        s.position = {-2.0 * k, 0, 0};
        s.instance = k + 1;
        std::vector<std::uint16_t> px(std::size_t(s.rows) * s.cols, std::uint16_t(10 * k));
        writeDicomSlice(oriented + "/im" + std::to_string(k) + ".dcm", s, px);
        s.writePosition = false;  // neither ImagePositionPatient nor ImageOrientationPatient
        writeDicomSlice(bare + "/im" + std::to_string(k) + ".dcm", s, px);
    }
    expectOrientation(oriented, true, "PIR");
    expectOrientation(bare, false, "LPS");
    expectOrientation(oriented + "/im1.dcm", true, "PIR");
}

TEST(OrientationKnown, InfoTextSaysUnknown) {
    TempDir t("orient-info");
    writeFile(t.file("spacings.nrrd"), nrrd("spacings: 1 1 2\n"));
    writeFile(t.file("lps.nrrd"), nrrd("space: LPS\nspace directions: (1,0,0) (0,1,0) (0,0,2)\n"));
    VolumeInfo info;
    Volume v = loadVolume(t.file("spacings.nrrd"), {}, &info);
    const std::string unknown = formatVolumeInfo(v, info);
    EXPECT_NE(unknown.find("orientation: unknown (the file stores none; LPS assumed)\n"), std::string::npos) << unknown;
    v = loadVolume(t.file("lps.nrrd"), {}, &info);
    const std::string known = formatVolumeInfo(v, info);
    EXPECT_NE(known.find("orientation: LPS  (i -> (1, 0, 0), j -> (0, 1, 0), k -> (0, 0, 1) in LPS)\n"), std::string::npos)
        << known;
    EXPECT_EQ(known.find("orientation: unknown"), std::string::npos) << known;
}
