// Print size and colour profiles of exported figures (issue 34): the resolution and the sRGB
// profile as the files hold them, read byte by byte (PNG chunks) or with libtiff, not through
// the writer's own library; the embedded profile decoded by LittleCMS and checked against the
// sRGB formulas; a CMYK separation converted back and measured in CIEDE2000.
#include <gtest/gtest.h>

#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include <OpenImageIO/imageio.h>
#include <lcms2.h>
#include <tiffio.h>
#include <zlib.h>

namespace fs = std::filesystem;
using namespace halo;

namespace {

const char* kCmykProfile = "/usr/share/color/icc/ghostscript/default_cmyk.icc";  // Debian libgs-common

std::string out(const std::string& name) {
    const fs::path d = fs::path(HALO_TEST_OUTPUT) / "print";
    fs::create_directories(d);
    return (d / name).string();
}

std::vector<unsigned char> fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint32_t be32(const unsigned char* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

struct Chunk { std::string type; std::vector<unsigned char> data; };

// The PNG's chunks in file order; fails the test on a bad signature or CRC.
std::vector<Chunk> pngChunks(const std::string& path) {
    const std::vector<unsigned char> b = fileBytes(path);
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    std::vector<Chunk> chunks;
    if (b.size() < 8 || std::memcmp(b.data(), sig, 8) != 0) { ADD_FAILURE() << path << ": not a PNG"; return chunks; }
    std::size_t i = 8;
    while (i + 12 <= b.size()) {
        const uint32_t n = be32(&b[i]);
        if (i + 12 + n > b.size()) { ADD_FAILURE() << path << ": truncated chunk"; break; }
        Chunk c{std::string(reinterpret_cast<const char*>(&b[i + 4]), 4), {b.begin() + long(i + 8), b.begin() + long(i + 8 + n)}};
        uint32_t crc = uint32_t(crc32(0, &b[i + 4], 4));
        if (n > 0) crc = uint32_t(crc32(crc, c.data.data(), uInt(n)));  // a null buffer would restart it
        EXPECT_EQ(crc, be32(&b[i + 8 + n])) << path << ": CRC of " << c.type;
        chunks.push_back(std::move(c));
        i += 12 + n;
    }
    return chunks;
}

const Chunk* find(const std::vector<Chunk>& cs, const std::string& type) {
    for (const Chunk& c : cs) if (c.type == type) return &c;
    return nullptr;
}

std::vector<unsigned char> inflateAll(const unsigned char* p, std::size_t n) {
    std::vector<unsigned char> o(1 << 16);
    for (;;) {
        uLongf len = uLongf(o.size());
        const int r = uncompress(o.data(), &len, p, uLong(n));
        if (r == Z_OK) { o.resize(len); return o; }
        if (r != Z_BUF_ERROR) return {};
        o.resize(o.size() * 4);
    }
}

// sRGB's electro-optical transfer and CIE L*: the independent reference for a grey.
double srgbToLinear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double lStar(double y) { return y > 216.0 / 24389 ? 116 * std::cbrt(y) - 16 : y * 24389.0 / 27; }

// The embedded profile is an RGB display profile that LittleCMS decodes, and what it says of
// greys and of red is sRGB: L* from the sRGB formulas (a*, b* 0) within 0.5 and sRGB red at its
// D50 Lab (54.29, 80.80, 69.89, Bradford-adapted) within 1 (CIEDE2000).
void expectSrgbProfile(const void* icc, std::size_t n, const std::string& where) {
    cmsHPROFILE p = cmsOpenProfileFromMem(icc, cmsUInt32Number(n));
    ASSERT_NE(p, nullptr) << where << ": the embedded profile does not decode";
    EXPECT_EQ(cmsGetColorSpace(p), cmsSigRgbData) << where;
    EXPECT_EQ(cmsGetDeviceClass(p), cmsSigDisplayClass) << where;
    cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
    cmsHTRANSFORM t = cmsCreateTransform(p, TYPE_RGB_DBL, lab, TYPE_Lab_DBL, INTENT_RELATIVE_COLORIMETRIC, 0);
    ASSERT_NE(t, nullptr) << where;
    double worstGrey = 0;
    for (int k = 0; k <= 10; ++k) {
        const double v = k / 10.0, rgb[3] = {v, v, v};
        cmsCIELab got;
        cmsDoTransform(t, rgb, &got, 1);
        const cmsCIELab want{lStar(srgbToLinear(v)), 0, 0};
        worstGrey = std::max(worstGrey, cmsCIE2000DeltaE(&got, &want, 1, 1, 1));
    }
    EXPECT_LT(worstGrey, 0.5) << where << ": greys";
    const double red[3] = {1, 0, 0};
    cmsCIELab got;
    cmsDoTransform(t, red, &got, 1);
    const cmsCIELab want{54.29, 80.80, 69.89};
    EXPECT_LT(cmsCIE2000DeltaE(&got, &want, 1, 1, 1), 1.0) << where << ": red is Lab " << got.L << ", " << got.a << ", " << got.b;
    cmsDeleteTransform(t);
    cmsCloseProfile(lab);
    cmsCloseProfile(p);
}

// A small figure with colour, a gradient and some transparency.
Image testFigure(int w = 40, int h = 30) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.at(x, y);
            const float a = x < 4 ? 0.5f : 1.0f;
            p[0] = a * float(x) / float(w - 1); p[1] = a * float(y) / float(h - 1); p[2] = a * 0.5f; p[3] = a;
        }
    return img;
}

struct TiffPage { float xres = 0, yres = 0; uint16_t unit = 0, photometric = 0, inkset = 0, samples = 0, bits = 0;
                  std::vector<unsigned char> icc; };

std::vector<TiffPage> tiffPages(const std::string& path) {
    std::vector<TiffPage> pages;
    TIFF* t = TIFFOpen(path.c_str(), "r");
    if (!t) { ADD_FAILURE() << path << ": libtiff cannot open it"; return pages; }
    do {
        TiffPage p;
        TIFFGetField(t, TIFFTAG_XRESOLUTION, &p.xres);
        TIFFGetField(t, TIFFTAG_YRESOLUTION, &p.yres);
        TIFFGetField(t, TIFFTAG_RESOLUTIONUNIT, &p.unit);
        TIFFGetField(t, TIFFTAG_PHOTOMETRIC, &p.photometric);
        TIFFGetField(t, TIFFTAG_INKSET, &p.inkset);
        TIFFGetField(t, TIFFTAG_SAMPLESPERPIXEL, &p.samples);
        TIFFGetField(t, TIFFTAG_BITSPERSAMPLE, &p.bits);
        uint32_t n = 0;
        void* data = nullptr;
        if (TIFFGetField(t, TIFFTAG_ICCPROFILE, &n, &data) && data)
            p.icc.assign(static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + n);
        pages.push_back(std::move(p));
    } while (TIFFReadDirectory(t));
    TIFFClose(t);
    return pages;
}

} // namespace

// pHYs holds 300 dpi as 11811 pixels per metre (unit 1), 72 dpi as 2835; iCCP holds the sRGB
// profile, zlib-compressed, before the image data; without dpi and profile neither is there.
TEST(Print, PngCarriesResolutionAndSrgbProfile) {
    for (int bits : {8, 16}) {
        for (double dpi : {300.0, 72.0}) {
            const std::string f = out("dpi" + std::to_string(int(dpi)) + "_" + std::to_string(bits) + ".png");
            ImageWriteOptions o;
            o.bits = bits;
            o.dpi = dpi;
            o.alpha = bits == 16;
            writeImage(f, testFigure(), o);
            const auto cs = pngChunks(f);
            const Chunk* phys = find(cs, "pHYs");
            ASSERT_NE(phys, nullptr) << f;
            ASSERT_EQ(phys->data.size(), 9u);
            const uint32_t ppm = dpi == 300 ? 11811 : 2835;
            EXPECT_EQ(be32(&phys->data[0]), ppm) << f;
            EXPECT_EQ(be32(&phys->data[4]), ppm) << f;
            EXPECT_EQ(phys->data[8], 1) << f << ": unit metre";
            const Chunk* iccp = find(cs, "iCCP");
            ASSERT_TRUE(iccp || find(cs, "sRGB")) << f << ": neither iCCP nor sRGB";
            ASSERT_NE(iccp, nullptr) << f;
            EXPECT_LT(iccp - &cs[0], find(cs, "IDAT") - &cs[0]) << f << ": iCCP after IDAT";
            const auto nul = std::find(iccp->data.begin(), iccp->data.end(), 0);
            ASSERT_LT(nul + 2, iccp->data.end());
            EXPECT_EQ(*(nul + 1), 0) << "compression method 0 (zlib)";
            const std::size_t at = std::size_t(nul - iccp->data.begin()) + 2;
            const auto icc = inflateAll(&iccp->data[at], iccp->data.size() - at);
            ASSERT_FALSE(icc.empty()) << f << ": iCCP does not inflate";
            expectSrgbProfile(icc.data(), icc.size(), f);
        }
    }
    const std::string bare = out("bare.png");
    ImageWriteOptions o;
    o.srgbProfile = false;
    writeImage(bare, testFigure(), o);
    const auto cs = pngChunks(bare);
    EXPECT_FALSE(find(cs, "pHYs") || find(cs, "iCCP") || find(cs, "sRGB")) << bare;
}

// libtiff reads XResolution = YResolution = 300, ResolutionUnit inch and an sRGB ICC profile,
// from the flat writer and from the band-by-band writer of tiled figures alike.
TEST(Print, TiffCarriesResolutionAndSrgbProfile) {
    for (int bits : {8, 16}) {
        const std::string f = out("dpi300_" + std::to_string(bits) + ".tif");
        ImageWriteOptions o;
        o.bits = bits;
        o.dpi = 300;
        const Image img = testFigure(40, 30);
        ImageWriter w(f, img.width, img.height, o);
        Image top(40, 10), bottom(40, 20);  // two bands, top first
        std::copy_n(img.at(0, 20), top.pixels.size(), top.pixels.begin());
        std::copy_n(img.at(0, 0), bottom.pixels.size(), bottom.pixels.begin());
        w.writeBand(top);
        w.writeBand(bottom);
        w.finish();
        const auto pages = tiffPages(f);
        ASSERT_EQ(pages.size(), 1u);
        EXPECT_FLOAT_EQ(pages[0].xres, 300) << f;
        EXPECT_FLOAT_EQ(pages[0].yres, 300) << f;
        EXPECT_EQ(pages[0].unit, RESUNIT_INCH) << f;
        EXPECT_EQ(pages[0].bits, bits) << f;
        ASSERT_FALSE(pages[0].icc.empty()) << f << ": no TIFFTAG_ICCPROFILE";
        expectSrgbProfile(pages[0].icc.data(), pages[0].icc.size(), f);
        EXPECT_LT(compareImages(readImage(f), overBackground(img, {1, 1, 1})).maxAbs, 0.5 / 255 * (bits == 8 ? 1 : 0.01) + 1e-4);
    }
}

// JPEG's JFIF density and EXR's attributes hold the dpi; the JPEG carries the profile (APP2).
TEST(Print, JpegAndExrCarryResolution) {
    ImageWriteOptions o;
    o.dpi = 150;
    writeImage(out("dpi150.jpg"), testFigure(), o);
    writeImage(out("dpi150.exr"), testFigure(), o);
    auto jpg = OIIO::ImageInput::open(out("dpi150.jpg"));
    ASSERT_TRUE(jpg);
    EXPECT_FLOAT_EQ(jpg->spec().get_float_attribute("XResolution"), 150);
    EXPECT_EQ(jpg->spec().get_string_attribute("ResolutionUnit"), "in");
    const OIIO::ParamValue* icc = jpg->spec().find_attribute("ICCProfile");
    ASSERT_NE(icc, nullptr);
    expectSrgbProfile(icc->data(), icc->type().size(), "dpi150.jpg");
    auto exr = OIIO::ImageInput::open(out("dpi150.exr"));
    ASSERT_TRUE(exr);
    EXPECT_FLOAT_EQ(exr->spec().get_float_attribute("HaloStudio:DPI"), 150);
    EXPECT_FLOAT_EQ(exr->spec().get_float_attribute("XResolution"), 150);
}

// Every page of a layered TIFF has the resolution and the sRGB profile; every EXR part the dpi.
TEST(Print, LayeredFilesCarryResolution) {
    std::vector<Layer> layers{{"Background", overBackground(testFigure(), {0.2, 0.2, 0.2})}, {"Volume", testFigure()},
                              {"Halo: glow", testFigure()}};
    writeLayeredImage(out("layers.tif"), layers, "{}", 300);
    const auto pages = tiffPages(out("layers.tif"));
    ASSERT_EQ(pages.size(), 3u);
    for (std::size_t k = 0; k < pages.size(); ++k) {
        EXPECT_FLOAT_EQ(pages[k].xres, 300) << "page " << k;
        EXPECT_FLOAT_EQ(pages[k].yres, 300) << "page " << k;
        EXPECT_EQ(pages[k].unit, RESUNIT_INCH) << "page " << k;
        ASSERT_FALSE(pages[k].icc.empty()) << "page " << k;
        expectSrgbProfile(pages[k].icc.data(), pages[k].icc.size(), "layers.tif page " + std::to_string(k));
    }
    writeLayeredImage(out("layers.exr"), layers, "{}", 300);
    auto in = OIIO::ImageInput::open(out("layers.exr"));
    ASSERT_TRUE(in);
    int parts = 0;
    for (int s = 0; in->seek_subimage(s, 0); ++s, ++parts)
        EXPECT_FLOAT_EQ(in->spec().get_float_attribute("HaloStudio:DPI"), 300) << "part " << s;
    EXPECT_EQ(parts, 3);
}

// A bad --cmyk profile or a CMYK figure in anything but a TIFF: an InputError naming the file
// and the problem, and no file written.
TEST(Print, BadCmykProfilesAreRejected) {
    const std::string notIcc = out("notes.icc"), rgbIcc = out("srgb.icc");
    std::ofstream(notIcc) << "this is not a colour profile\n";
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    ASSERT_TRUE(cmsSaveProfileToFile(srgb, rgbIcc.c_str()));
    cmsCloseProfile(srgb);
    const std::string linkIcc = out("inklimit.icc");  // CMYK, but a device link
    cmsHPROFILE link = cmsCreateInkLimitingDeviceLink(cmsSigCmykData, 300);
    ASSERT_TRUE(cmsSaveProfileToFile(link, linkIcc.c_str()));
    cmsCloseProfile(link);
    const std::map<std::string, std::string> cases{{"/nonexistent/press.icc", "no such colour profile"},
                                                   {notIcc, "not an ICC colour profile"},
                                                   {rgbIcc, "not a CMYK profile (its colour space is RGB)"},
                                                   {linkIcc, "not an output (printer) profile but a device link"}};
    for (const auto& [profile, why] : cases) {
        const std::string f = out("bad_cmyk.tif");
        fs::remove(f);
        ImageWriteOptions o;
        o.cmykProfile = profile;
        try {
            writeImage(f, testFigure(), o);
            ADD_FAILURE() << profile << ": accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(profile + ": " + why), std::string::npos) << e.what();
        }
        EXPECT_THROW(checkCmykProfile(profile), InputError);
        EXPECT_FALSE(fs::exists(f));
    }
    ImageWriteOptions o;
    o.cmykProfile = kCmykProfile;
    try {
        writeImage(out("cmyk.png"), testFigure(), o);
        ADD_FAILURE() << "a CMYK PNG was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cmyk.png: a CMYK figure"), std::string::npos) << e.what();
    }
}

namespace {

// Lab (D50) of straight sRGB floats.
std::vector<cmsCIELab> labOfSrgb(const float* rgb, std::size_t n) {
    cmsHPROFILE srgb = cmsCreate_sRGBProfile(), lab = cmsCreateLab4Profile(nullptr);
    cmsHTRANSFORM t = cmsCreateTransform(srgb, TYPE_RGB_FLT, lab, TYPE_Lab_DBL, INTENT_RELATIVE_COLORIMETRIC, 0);
    std::vector<cmsCIELab> o(n);
    cmsDoTransform(t, rgb, o.data(), cmsUInt32Number(n));
    cmsDeleteTransform(t);
    cmsCloseProfile(lab);
    cmsCloseProfile(srgb);
    return o;
}

// 8/16-bit CMYK back to sRGB through its profile, then to Lab: relative colorimetric (where the
// inks land; this profile's perceptual table back lifts darks by 5 L*, which is not the
// separation's doing) with black point compensation, undoing the forward one's. With `look`,
// the sRGB of a 256 x 256 figure is written there, to see.
std::vector<cmsCIELab> labOfCmyk(cmsHPROFILE cmyk, cmsUInt32Number format, const void* px, std::size_t n,
                                 const std::string& look = {}) {
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    cmsHTRANSFORM t = cmsCreateTransform(cmyk, format, srgb, TYPE_RGB_FLT, INTENT_RELATIVE_COLORIMETRIC,
                                             cmsFLAGS_BLACKPOINTCOMPENSATION);
    std::vector<float> rgb(n * 3);
    cmsDoTransform(t, px, rgb.data(), cmsUInt32Number(n));
    cmsDeleteTransform(t);
    cmsCloseProfile(srgb);
    if (!look.empty()) {
        Image img(256, int(n / 256));
        for (std::size_t i = 0; i < n; ++i) {
            float* p = img.at(int(i % 256), img.height - 1 - int(i / 256));
            for (int c = 0; c < 3; ++c) p[c] = rgb[i * 3 + c];
            p[3] = 1;
        }
        writeImage(look, img);
    }
    return labOfSrgb(rgb.data(), n);
}

struct DeltaE { double mean = 0, p99 = 0, max = 0; };

DeltaE deltaE(const std::vector<cmsCIELab>& a, const std::vector<cmsCIELab>& b) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = cmsCIE2000DeltaE(&a[i], &b[i], 1, 1, 1);
    DeltaE r;
    for (double v : d) r.mean += v / double(d.size());
    std::sort(d.begin(), d.end());
    r.p99 = d[std::min(d.size() - 1, std::size_t(0.99 * double(d.size())))];
    r.max = d.back();
    return r;
}

} // namespace

// The demo figure (256 x 256) separated to CMYK with Ghostscript's default CMYK profile and
// converted back by LittleCMS through the profile embedded in the TIFF: CIEDE2000 against the
// RGB figure, mean < 2 and 99th percentile < 3 (measured on llvmpipe: mean 1.22, 99th
// percentile 1.44, max 2.1 at 8 bit; the round trip's loss is the press gamut's dark end and
// the profile's tables). Swapping the cyan and magenta inks of the same file must break both
// bounds (measured: mean 10.9, 99th percentile 37.9), so the measure sees a wrong separation.
TEST(Print, CmykSeparationMatchesTheFigure) {
    if (!fs::exists(kCmykProfile)) GTEST_SKIP() << kCmykProfile << " is missing (Debian package libgs-common)";
    ReadReport report;
    Scene scene = builtinScene("demo", &report);
    auto volume = loadSceneVolume(scene.volume, {});
    completeScene(scene, report, *volume);
    scene.width = scene.height = 256;
    Renderer& r = test::renderer();
    r.setVolume(volume);
    r.render(scene, 256, 256);
    const Image figure = overBackground(r.readImage(), {1, 1, 1});
    writeImage(out("demo_rgb.png"), figure);
    const std::size_t n = std::size_t(256) * 256;
    std::vector<float> rgb(n * 3);  // top-down like the file
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[(std::size_t(y) * 256 + x) * 3 + c] = std::clamp(figure.at(x, 255 - y)[c], 0.0f, 1.0f);
    const auto want = labOfSrgb(rgb.data(), n);
    for (int bits : {8, 16}) {
        const std::string f = out("demo_cmyk" + std::to_string(bits) + ".tif");
        ImageWriteOptions o;
        o.bits = bits;
        o.dpi = 300;
        o.cmykProfile = kCmykProfile;
        writeImage(f, figure, o);
        const auto pages = tiffPages(f);
        ASSERT_EQ(pages.size(), 1u);
        EXPECT_EQ(pages[0].photometric, PHOTOMETRIC_SEPARATED);
        EXPECT_EQ(pages[0].inkset, INKSET_CMYK);
        EXPECT_EQ(pages[0].samples, 4);
        EXPECT_FLOAT_EQ(pages[0].xres, 300);
        EXPECT_EQ(pages[0].icc, fileBytes(kCmykProfile)) << "the output profile is embedded as it is";
        std::vector<unsigned char> inks(n * 4 * (bits / 8));
        TIFF* t = TIFFOpen(f.c_str(), "r");
        ASSERT_NE(t, nullptr);
        const std::size_t row = std::size_t(256) * 4 * (bits / 8);
        for (uint32_t y = 0; y < 256; ++y) ASSERT_EQ(TIFFReadScanline(t, &inks[y * row], y, 0), 1);
        TIFFClose(t);
        cmsHPROFILE cmyk = cmsOpenProfileFromMem(pages[0].icc.data(), cmsUInt32Number(pages[0].icc.size()));
        ASSERT_NE(cmyk, nullptr);
        const cmsUInt32Number fmt = bits == 8 ? TYPE_CMYK_8 : TYPE_CMYK_16;
        const DeltaE d = deltaE(want, labOfCmyk(cmyk, fmt, inks.data(), n, out("demo_cmyk" + std::to_string(bits) + "_back.png")));
        std::printf("CMYK %d bit vs RGB: CIEDE2000 mean %.3f, 99th percentile %.3f, max %.3f\n", bits, d.mean, d.p99, d.max);
        EXPECT_LT(d.mean, 2.0) << f;
        EXPECT_LT(d.p99, 3.0) << f;
        const std::size_t bytes = bits / 8;
        for (std::size_t i = 0; i < n; ++i)  // cyan <-> magenta
            std::swap_ranges(&inks[i * 4 * bytes], &inks[i * 4 * bytes] + bytes, &inks[i * 4 * bytes + bytes]);
        const DeltaE swapped = deltaE(want, labOfCmyk(cmyk, fmt, inks.data(), n));
        std::printf("  with cyan and magenta swapped: mean %.3f, 99th percentile %.3f\n", swapped.mean, swapped.p99);
        EXPECT_GT(swapped.mean, 2.0);
        EXPECT_GT(swapped.p99, 3.0);
        cmsCloseProfile(cmyk);
    }
}

// The separation's settings, which the CIEDE2000 bound cannot see with this profile (its
// perceptual and relative colorimetric tables differ by at most 1.5 % ink): the inks of an 11^3
// sRGB chart, 16 bit, are LittleCMS's perceptual intent with black point compensation within 1
// level, and differ from the relative colorimetric intent's and from those without black point
// compensation by more than 100 levels somewhere.
TEST(Print, CmykSeparationIsPerceptualWithBlackPointCompensation) {
    if (!fs::exists(kCmykProfile)) GTEST_SKIP() << kCmykProfile << " is missing (Debian package libgs-common)";
    constexpr int w = 121, h = 11, n = w * h;  // 11^3 colours
    Image chart(w, h);
    std::vector<float> rgb(std::size_t(n) * 3);  // top-down like the file
    for (int i = 0; i < n; ++i) {
        const float c[3] = {float(i % 11) / 10, float(i / 11 % 11) / 10, float(i / 121) / 10};
        float* p = chart.at(i % w, h - 1 - i / w);
        for (int k = 0; k < 3; ++k) p[k] = rgb[std::size_t(i) * 3 + k] = c[k];
        p[3] = 1;
    }
    const std::string f = out("chart_cmyk16.tif");
    ImageWriteOptions o;
    o.bits = 16;
    o.cmykProfile = kCmykProfile;
    writeImage(f, chart, o);
    std::vector<uint16_t> inks(std::size_t(n) * 4);
    TIFF* t = TIFFOpen(f.c_str(), "r");
    ASSERT_NE(t, nullptr);
    for (uint32_t y = 0; y < uint32_t(h); ++y) ASSERT_EQ(TIFFReadScanline(t, &inks[y * w * 4], y, 0), 1);
    TIFFClose(t);
    cmsHPROFILE srgb = cmsCreate_sRGBProfile(), cmyk = cmsOpenProfileFromFile(kCmykProfile, "r");
    auto largestDifference = [&](int intent, cmsUInt32Number flags) {
        cmsHTRANSFORM x = cmsCreateTransform(srgb, TYPE_RGB_FLT, cmyk, TYPE_CMYK_16, cmsUInt32Number(intent), flags);
        std::vector<uint16_t> ref(inks.size());
        cmsDoTransform(x, rgb.data(), ref.data(), cmsUInt32Number(n));
        cmsDeleteTransform(x);
        int d = 0;
        for (std::size_t i = 0; i < ref.size(); ++i) d = std::max(d, std::abs(int(ref[i]) - int(inks[i])));
        return d;
    };
    const int perceptual = largestDifference(INTENT_PERCEPTUAL, cmsFLAGS_BLACKPOINTCOMPENSATION);
    const int relative = largestDifference(INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_BLACKPOINTCOMPENSATION);
    const int noBpc = largestDifference(INTENT_PERCEPTUAL, 0);
    std::printf("largest ink difference (of 65535) to perceptual+BPC %d, relative+BPC %d, perceptual %d\n", perceptual,
                relative, noBpc);
    EXPECT_LE(perceptual, 1);
    EXPECT_GT(relative, 100);
    EXPECT_GT(noBpc, 100);
    cmsCloseProfile(cmyk);
    cmsCloseProfile(srgb);
}
