// Colour volumes from files: RGB NRRD (8 and 16 bits, with and without space directions), RGB
// TIFF stacks, RGB DICOM (interleaved, planar, YBR_FULL, and copies compressed by gdcmconv) load
// with their colours, scalar values from the chosen channel, downsampled by the box filter; what
// cannot be a colour volume is refused naming the file and the problem.
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace halo;
using namespace halo::test;

namespace {

const glm::ivec3 kDims(7, 5, 4);

glm::ivec3 colourOf(int i, int j, int k) { return {(i * 37 + 5) % 256, (j * 53 + k * 11) % 256, (k * 71 + i * 13) % 256}; }

// Interleaved RGB of the whole test volume (x fastest, then y, then z).
std::vector<std::uint8_t> rgbBytes(glm::ivec3 dims = kDims) {
    std::vector<std::uint8_t> b;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                for (int c = 0; c < 3; ++c) b.push_back(std::uint8_t(colourOf(i, j, k)[c]));
    return b;
}

std::string dir(const std::string& name) {
    const std::string d = (fs::temp_directory_path() / ("halo_color_" + name)).string();
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Every voxel's colour equals the test colours within `tol`, and the scalar values are the
// luminance of the loaded colours.
void expectTestColours(const Volume& v, int tol = 0) {
    ASSERT_TRUE(v.hasColor());
    ASSERT_EQ(v.dims(), kDims);
    ASSERT_EQ(v.type(), VoxelType::UInt8);
    int worst = 0;
    for (int k = 0; k < kDims.z; ++k)
        for (int j = 0; j < kDims.y; ++j)
            for (int i = 0; i < kDims.x; ++i) {
                const glm::dvec3 got = v.colorAt(i, j, k) * 255.0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, int(std::lround(std::abs(got[c] - colourOf(i, j, k)[c]))));
                const double y = 0.2126 * got.r + 0.7152 * got.g + 0.0722 * got.b;
                ASSERT_EQ(v.value(i, j, k), std::lround(y)) << "voxel " << i << "," << j << "," << k;
            }
    EXPECT_LE(worst, tol);
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string nrrdHeader(const std::string& type, const std::string& extra) {
    return "NRRD0004\ntype: " + type + "\ndimension: 4\nsizes: 3 7 5 4\n" + extra + "encoding: raw\n\n";
}

struct DicomColour {
    std::string photometric = "RGB";
    bool planar = false;
    int bits = 8;
    glm::ivec3 dims = kDims;
};

// One RGB slice a file, 0.5 x 0.5 mm pixels, 2 mm apart.
std::string writeColourSeries(const std::string& name, const DicomColour& dc) {
    const std::string d = dir(name);
    const auto rgb = rgbBytes(dc.dims);
    const std::size_t n = std::size_t(dc.dims.x) * dc.dims.y;
    for (int k = 0; k < dc.dims.z; ++k) {
        DcmFileFormat ff;
        DcmDataset* ds = ff.getDataset();
        auto str = [&](const DcmTagKey& t, const std::string& s) { ds->putAndInsertString(t, s.c_str()); };
        str(DCM_SOPClassUID, UID_SecondaryCaptureImageStorage);
        str(DCM_SOPInstanceUID, ("1.2.3.9." + std::to_string(k + 1)).c_str());
        str(DCM_StudyInstanceUID, "1.2.3");
        str(DCM_SeriesInstanceUID, "1.2.3.9");
        str(DCM_Modality, "XC");
        str(DCM_InstanceNumber, std::to_string(k + 1));
        str(DCM_ImagePositionPatient, "0\\0\\" + std::to_string(2 * k));
        str(DCM_ImageOrientationPatient, "1\\0\\0\\0\\1\\0");
        str(DCM_PixelSpacing, "0.5\\0.5");
        str(DCM_PhotometricInterpretation, dc.photometric);
        ds->putAndInsertUint16(DCM_SamplesPerPixel, 3);
        ds->putAndInsertUint16(DCM_PlanarConfiguration, dc.planar ? 1 : 0);
        ds->putAndInsertUint16(DCM_Rows, Uint16(dc.dims.y));
        ds->putAndInsertUint16(DCM_Columns, Uint16(dc.dims.x));
        ds->putAndInsertUint16(DCM_BitsAllocated, Uint16(dc.bits));
        ds->putAndInsertUint16(DCM_BitsStored, Uint16(dc.bits));
        ds->putAndInsertUint16(DCM_HighBit, Uint16(dc.bits - 1));
        ds->putAndInsertUint16(DCM_PixelRepresentation, 0);
        std::vector<double> px(3 * n);
        for (std::size_t p = 0; p < n; ++p) {
            double c[3];
            for (int ch = 0; ch < 3; ++ch) c[ch] = rgb[3 * (n * std::size_t(k) + p) + std::size_t(ch)];
            if (dc.photometric == "YBR_FULL") {  // PS3.3 C.7.6.3.1.2
                const double y = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
                const double cb = -0.168736 * c[0] - 0.331264 * c[1] + 0.5 * c[2] + 128;
                const double cr = 0.5 * c[0] - 0.418688 * c[1] - 0.081312 * c[2] + 128;
                c[0] = y, c[1] = cb, c[2] = cr;
            }
            for (int ch = 0; ch < 3; ++ch) {
                const std::size_t at = dc.planar ? std::size_t(ch) * n + p : 3 * p + std::size_t(ch);
                px[at] = std::clamp(std::round(c[ch]), 0.0, 255.0) * (dc.bits == 16 ? 257.0 : 1.0);
            }
        }
        if (dc.bits == 8) {
            std::vector<Uint8> b(px.begin(), px.end());
            ds->putAndInsertUint8Array(DCM_PixelData, b.data(), static_cast<unsigned long>(b.size()));
        } else {
            std::vector<Uint16> b(px.begin(), px.end());
            ds->putAndInsertUint16Array(DCM_PixelData, b.data(), static_cast<unsigned long>(b.size()));
        }
        const OFCondition c = ff.saveFile((d + "/slice" + std::to_string(k) + ".dcm").c_str(), EXS_LittleEndianExplicit);
        if (c.bad()) throw std::runtime_error(c.text());
    }
    return d;
}

std::string loadError(const std::string& path, const LoadOptions& o = {}) {
    try {
        loadVolume(path, o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(loaded)";
}

} // namespace

TEST(ColourFiles, RgbNrrdEightAndSixteenBits) {
    const std::string d = dir("nrrd");
    const auto rgb = rgbBytes();
    const std::string p8 = d + "/rgb8.nrrd";
    writeText(p8, nrrdHeader("uchar", "kinds: RGB-color domain domain domain\nspacings: nan 0.5 0.6 0.7\n") +
                      std::string(rgb.begin(), rgb.end()));
    VolumeInfo info;
    const Volume v8 = loadVolume(p8, {}, &info);
    expectTestColours(v8);
    EXPECT_TRUE(info.color);
    EXPECT_EQ(v8.spacing(), glm::dvec3(0.5, 0.6, 0.7));
    EXPECT_NE(formatVolumeInfo(v8, info).find("RGB"), std::string::npos);

    // 16 bits a component (scaled to 8), with space directions and an alpha component left out.
    std::string body;
    for (std::size_t v = 0; v < rgb.size() / 3; ++v)
        for (int c = 0; c < 4; ++c) {
            const std::uint16_t w = c < 3 ? std::uint16_t(rgb[3 * v + std::size_t(c)] * 257) : 1234;
            body.push_back(char(w & 0xff));
            body.push_back(char(w >> 8));
        }
    const std::string p16 = d + "/rgba16.nrrd";
    writeText(p16, "NRRD0004\ntype: ushort\ndimension: 4\nsizes: 4 7 5 4\nkinds: RGBA-color domain domain domain\n"
                   "space: left-posterior-superior\nspace directions: none (0.5,0,0) (0,0.5,0) (0,0,2)\nendian: little\n"
                   "encoding: raw\n\n" + body);
    expectTestColours(loadVolume(p16));

    // The scalar values from one component.
    LoadOptions green;
    green.colorScalar = ColorScalar::Green;
    const Volume g = loadVolume(p8, green);
    EXPECT_EQ(g.value(3, 2, 1), colourOf(3, 2, 1).y);
    EXPECT_EQ(g.colorAt(3, 2, 1), v8.colorAt(3, 2, 1));
}

TEST(ColourFiles, DownsampledColoursAreBoxAverages) {
    const std::string d = dir("nrrd_down");
    const auto rgb = rgbBytes();
    const std::string p = d + "/rgb.nrrd";
    writeText(p, nrrdHeader("uchar", "kinds: RGB-color domain domain domain\n") + std::string(rgb.begin(), rgb.end()));
    LoadOptions o;
    o.downsample = 2;
    const Volume v = loadVolume(p, o);
    ASSERT_EQ(v.dims(), glm::ivec3(4, 3, 2));
    for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int k = 2; k < 4; ++k)
            for (int j = 0; j < 2; ++j)
                for (int i = 4; i < 6; ++i) sum += colourOf(i, j, k)[c];
        EXPECT_EQ(std::lround(v.colorAt(2, 0, 1)[c] * 255.0), std::lround(sum / 8.0)) << "component " << c;
    }
    // The last column and row average what they have (7 and 5 are odd).
    EXPECT_EQ(std::lround(v.colorAt(3, 2, 0).r * 255.0),
              std::lround((colourOf(6, 4, 0).x + colourOf(6, 4, 1).x) / 2.0));
}

TEST(ColourFiles, RgbTiffStack) {
    const std::string d = dir("tiff");
    const auto rgb = rgbBytes();
    const std::size_t slice = 3 * std::size_t(kDims.x) * kDims.y;
    for (int k = 0; k < kDims.z; ++k) {
        auto out = OIIO::ImageOutput::create("tif");
        ASSERT_TRUE(out);
        const OIIO::ImageSpec spec(kDims.x, kDims.y, 3, OIIO::TypeDesc::UINT8);
        const std::string f = d + "/cryo_" + std::to_string(k + 1) + ".tif";
        ASSERT_TRUE(out->open(f, spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data() + slice * std::size_t(k)));
        out->close();
    }
    VolumeInfo info;
    const Volume v = loadVolume(d, {}, &info);
    expectTestColours(v);
    for (const std::string& n : info.notes) EXPECT_EQ(n.find("first is loaded"), std::string::npos) << n;
}

TEST(ColourFiles, RgbDicomInterleavedPlanarAndYbr) {
    expectTestColours(loadVolume(writeColourSeries("dcm_rgb", {})));
    expectTestColours(loadVolume(writeColourSeries("dcm_planar", {"RGB", true, 8})));
    expectTestColours(loadVolume(writeColourSeries("dcm_rgb16", {"RGB", false, 16})));
    // YBR_FULL stored as 8-bit integers: the round trip through it costs up to 2 levels.
    VolumeInfo info;
    const Volume ybr = loadVolume(writeColourSeries("dcm_ybr", {"YBR_FULL", false, 8}), {}, &info);
    expectTestColours(ybr, 2);
    EXPECT_EQ(ybr.spacing(), glm::dvec3(0.5, 0.5, 2));
    EXPECT_NE(info.sourceType.find("YBR_FULL"), std::string::npos) << info.sourceType;
}

// The series browser's thumbnail of an RGB series: the middle slice's own colours (k = 2 of 4),
// at its size (7 x 5, never enlarged) or scaled down keeping its shape.
TEST(ColourFiles, RgbDicomThumbnailShowsTheMiddleSlicesColours) {
    for (const DicomColour& dc : {DicomColour{}, DicomColour{"RGB", true, 8}, DicomColour{"RGB", false, 16},
                                  DicomColour{"YBR_FULL", false, 8}}) {
        SCOPED_TRACE(dc.photometric + (dc.planar ? " planar " : " ") + std::to_string(dc.bits));
        const std::string d = writeColourSeries("dcm_thumb", dc);
        const auto series = listDicomSeries(d);
        ASSERT_EQ(series.size(), 1u);
        const SeriesThumbnail t = dicomSeriesThumbnail(series[0], 96);
        EXPECT_TRUE(t.color);
        EXPECT_EQ(fs::path(t.file).filename(), "slice2.dcm");
        ASSERT_EQ(t.width, kDims.x);
        ASSERT_EQ(t.height, kDims.y);
        int worst = 0;
        for (int j = 0; j < kDims.y; ++j)
            for (int i = 0; i < kDims.x; ++i)
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(int(t.rgb[3 * std::size_t(j * kDims.x + i) + std::size_t(c)]) - colourOf(i, j, 2)[c]));
        EXPECT_LE(worst, dc.photometric == "YBR_FULL" ? 2 : 0);
        const SeriesThumbnail small = dicomSeriesThumbnail(series[0], 4);
        EXPECT_EQ(small.width, 4);
        EXPECT_EQ(small.height, 3);
    }
}

// Colour DICOM compressed by GDCM's gdcmconv (lossless JPEG, JPEG-LS: DCMTK decodes them; JPEG
// 2000: GDCM decodes it) and DCMTK's dcmcrle (RLE) gives the uncompressed colours exactly.
TEST(ColourFiles, CompressedRgbDicomEqualsUncompressed) {
#if !defined(HALO_GDCMCONV) || !defined(HALO_DCMCRLE)
    GTEST_SKIP() << "gdcmconv or dcmcrle not found (Debian packages libgdcm-tools and dcmtk, in .ci/packages-io.txt)";
#else
    // OpenJPEG, under gdcmconv, cannot code a 7 x 5 image in its default five resolutions.
    const glm::ivec3 dims(64, 48, 3);
    const std::string src = writeColourSeries("dcm_src", {"RGB", false, 8, dims});
    const Volume ref = loadVolume(src);
    for (const std::string flag : {"--jpeg", "--jpegls", "rle", "--j2k"}) {
        const std::string d = dir("dcm" + flag);
        for (int k = 0; k < dims.z; ++k) {
            const std::string tool = flag == "rle" ? std::string(HALO_DCMCRLE) : std::string(HALO_GDCMCONV) + " " + flag;
            const std::string cmd = tool + " " + src + "/slice" + std::to_string(k) + ".dcm " + d + "/slice" +
                                    std::to_string(k) + ".dcm";
            ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        }
        VolumeInfo info;
        const Volume v = loadVolume(d, {}, &info);
        SCOPED_TRACE(flag);
        ASSERT_TRUE(v.hasColor());
        EXPECT_EQ(v.colors(), ref.colors());
    }
#endif
}

TEST(ColourFiles, WhatCannotBeAColourVolumeIsRefused) {
    const std::string d = dir("bad");
    const std::string f = d + "/float.nrrd";
    writeText(f, nrrdHeader("float", "kinds: RGB-color domain domain domain\nendian: little\n") +
                     std::string(4 * 3 * 7 * 5 * 4, '\0'));
    std::string e = loadError(f);
    EXPECT_NE(e.find(f), std::string::npos) << e;
    EXPECT_NE(e.find("colour samples of type float32"), std::string::npos) << e;

    const std::string vec = d + "/vector.nrrd";  // three components that are not a colour
    writeText(vec, nrrdHeader("uchar", "kinds: vector domain domain domain\n") + std::string(3 * 7 * 5 * 4, '\0'));
    e = loadError(vec);
    EXPECT_NE(e.find("RGB-color"), std::string::npos) << e;

    const std::string shortData = d + "/short.nrrd";
    writeText(shortData, nrrdHeader("uchar", "kinds: RGB-color domain domain domain\n") + std::string(7 * 5 * 4, '\0'));
    e = loadError(shortData);
    EXPECT_NE(e.find(shortData), std::string::npos) << e;
    EXPECT_NE(e.find("bytes"), std::string::npos) << e;

    const std::string pal = writeColourSeries("dcm_palette", {"PALETTE COLOR", false, 8});
    e = loadError(pal);
    EXPECT_NE(e.find("PALETTE COLOR"), std::string::npos) << e;
}
