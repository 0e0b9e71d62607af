// halo-render's command line: bad scene files and bad arguments give clear messages and the
// documented exit codes (2 usage, 3 unreadable input, 4 rendering failure); good ones write.
#include <gtest/gtest.h>

#include "CliRun.h"
#include "halo/Image.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/VolumeIO.h"

#include <OpenImageIO/imageio.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using Result = halo::test::CliResult;
Result run(const std::string& args) { return halo::test::runHaloRender(args); }
fs::path tmp() { return halo::test::processTempDir("halo_cli_test_"); }
std::string write(const std::string& name, const std::string& text) { return halo::test::writeTextFile(tmp(), name, text); }

struct Case { const char* name; std::string args; int code; const char* expect; };

class Cli : public ::testing::TestWithParam<Case> {};

TEST_P(Cli, ExitCodeAndMessage) {
    const Case& c = GetParam();
    const Result r = run(c.args);
    EXPECT_EQ(r.code, c.code) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
}

const std::string out = " --out " + (tmp() / "o.png").string() + " --size 32x32 --quiet";

INSTANTIATE_TEST_SUITE_P(BadInput, Cli, ::testing::Values(
    Case{"noOut", "", 2, "--out FILE is required"},
    Case{"unknownFlag", "--frobnicate" + out, 2, "unknown option '--frobnicate'"},
    Case{"badSize", "--size 12by3 --out x.png", 2, "--size"},
    Case{"hugeSize", "--size 99999x2 --out x.png", 2, "--size"},
    Case{"badSupersample", "--supersample 3 --out x.png", 2, "--supersample: auto, 1 or 2 (got '3')"},
    Case{"badExtension", "--out figure.bmp", 2, "no known image extension"},
    Case{"missingValue", "--scene", 2, "--scene needs a value"},
    Case{"badContext", "--context vulkan" + out, 2, "--context"},
    Case{"badView", "--view sideways" + out, 2, "--view"},
    Case{"missingScene", "--scene /nonexistent/scene.json" + out, 3, "/nonexistent/scene.json: no such file"},
    Case{"truncatedScene", "--scene " + write("trunc.json", R"({"format": "halo-studio-scene", "version": 2, "render": {"shad)") + out, 3, "not valid JSON"},
    Case{"wrongType", "--scene " + write("type.json", R"({"format": "halo-studio-scene", "version": 2, "render": {"shading": "yes"}})") + out, 3, "$.render.shading"},
    Case{"outOfRange", "--scene " + write("range.json", R"({"format": "halo-studio-scene", "version": 2, "haloSettings": {"M": 0}})") + out, 3, "$.haloSettings.M"},
    Case{"unknownVersion", "--scene " + write("ver.json", R"({"format": "halo-studio-scene", "version": 99})") + out, 3, "newer than this program reads"},
    Case{"sceneIsFolder", "--scene " + tmp().string() + out, 3, "is a folder"},
    Case{"missingVolume", "--volume /nonexistent/head.nrrd" + out, 3, "/nonexistent/head.nrrd"},
    Case{"missingVolumeInScene", "--scene " + write("vol.json", R"({"format": "halo-studio-scene", "version": 2, "volume": {"path": "gone.nrrd"}})") + out, 3, "gone.nrrd"},
    Case{"unknownPreset", "--preset no-such-style" + out, 3, "no built-in preset named 'no-such-style'"},
    Case{"badPresetFile", "--preset " + write("p.json", R"({"format": "halo-studio-halo-preset", "version": 1, "halos": [{"alpha": -3}]})") + out, 3, "$.halos[0].alpha"},
    Case{"layersInPng", "--layers" + out, 2, "cannot hold layers"},
    Case{"layersOnCpu", "--layers --cpu-reference --out x.tif", 2, "--layers renders with OpenGL"},
    Case{"badTile", "--tile 8" + out, 2, "--tile"},
    Case{"badReferenceSize", "--reference-size -3" + out, 2, "--reference-size"},
    Case{"tileTooSmallForReach", "--size 600x600 --tile 64 --quiet --out " + (tmp() / "o.png").string(), 4, "halos' reach"},
    Case{"unwritableTiledOutput", "--out /nonexistent-dir/x.png --size 160x160 --tile 128 --no-halos --quiet", 4, "/nonexistent-dir/x.png"},
    Case{"unwritableOutput", "--out /nonexistent-dir/x.png --size 16x16 --quiet", 4, "/nonexistent-dir/x.png"},
    Case{"zeroDpi", "--dpi 0" + out, 2, "--dpi: dots per inch, 1 to 10000 (got '0')"},
    Case{"negativeDpi", "--dpi -300" + out, 2, "--dpi: dots per inch"},
    Case{"tinyWidth", "--width-mm 0.2" + out, 2, "--width-mm: millimetres, 1 to 5000 (got '0.2')"},
    Case{"hugeWidth", "--width-mm 90000" + out, 2, "--width-mm: millimetres, 1 to 5000"},
    Case{"hugeHeightInches", "--height-in 300" + out, 2, "--height-in: inches"},
    Case{"widthTwice", "--width-mm 85 --width-in 3" + out, 2, "--width-in: the width is already given"},
    Case{"tooManyPixels", "--width-mm 5000 --dpi 10000" + out, 3, "at most 65535 a side"},
    Case{"downsampleZero", "--downsample 0" + out, 2, "--downsample: downsampling factor, 1 to 16 (got '0')"},
    Case{"downsampleHuge", "--downsample 17" + out, 2, "--downsample: downsampling factor, 1 to 16 (got '17')"},
    Case{"downsampleWord", "--downsample two" + out, 2, "--downsample: downsampling factor"},
    Case{"downsampleDemo", "--downsample 2" + out, 3, "--downsample: the built-in demo is generated at its size"},
    Case{"cmykPng", "--cmyk /usr/share/color/icc/ghostscript/default_cmyk.icc" + out, 2, "--cmyk: the CMYK figure is a TIFF"},
    Case{"cmykLayers", "--cmyk x.icc --layers --out x.tif", 2, "--cmyk: layers stay RGB"},
    Case{"cmykMissing", "--cmyk /nonexistent/press.icc --size 16x16 --quiet --out " + (tmp() / "c.tif").string(), 3,
         "/nonexistent/press.icc: no such colour profile"},
    Case{"cmykNotIcc", "--cmyk " + write("notes.icc", "not a profile") + " --size 16x16 --quiet --out " + (tmp() / "c.tif").string(), 3,
         "notes.icc: not an ICC colour profile"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, HelpAndPresetList) {
    EXPECT_EQ(run("--help").code, 0);
    const Result r = run("--list-presets");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.err.find("cartoon"), std::string::npos);
}

TEST(Cli, RendersDemoWithAlphaAndScene) {
    const fs::path png = tmp() / "demo_alpha.png";
    const fs::path scene = tmp() / "rendered.json";
    const Result r = run("--out " + png.string() + " --size 48x40 --transparent --quiet --save-scene " + scene.string());
    ASSERT_EQ(r.code, 0) << r.err;
    std::string meta;
    const halo::Image img = halo::readImage(png.string(), &meta);
    EXPECT_EQ(img.width, 48);
    EXPECT_EQ(img.height, 40);
    EXPECT_NE(meta.find("halo-studio-scene"), std::string::npos);
    // Transparent corners, opaque-ish middle.
    EXPECT_LT(img.at(0, 0)[3], 0.01f);
    EXPECT_GT(img.at(24, 20)[3], 0.5f);
    // The saved scene renders the same image again.
    const fs::path png2 = tmp() / "demo_again.png";
    ASSERT_EQ(run("--scene " + scene.string() + " --out " + png2.string() + " --quiet").code, 0);
    const halo::Image again = halo::readImage(png2.string());
    const auto d = halo::compareImages(img, again);
    EXPECT_LT(d.maxAbs, 1.0 / 255 + 1e-6);
}

TEST(Cli, WritesEveryFormat) {
    for (const char* ext : {"png", "tif", "exr", "jpg"}) {
        const fs::path f = tmp() / (std::string("fmt.") + ext);
        fs::remove(f);
        const Result r = run("--out " + f.string() + " --size 24x24 --no-halos --quiet --bits " +
                             (std::string(ext) == "png" ? "16" : "8"));
        EXPECT_EQ(r.code, 0) << ext << ": " << r.err;
        EXPECT_TRUE(fs::exists(f)) << ext;
    }
}

// --layers writes one page a layer with its name.
TEST(Cli, LayeredTiff) {
    const fs::path tif = tmp() / "layers.tif";
    const Result r = run("--layers --size 64x48 --out " + tif.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("[Background] [Volume] [Halo:"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(tif));
    // Annotations are a layer of their own, on top.
    const Result a = run("--layers --scale-bar 50 --orientation-letters --size 64x48 --out " + tif.string());
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_NE(a.err.find("] [Annotations]\n"), std::string::npos) << a.err;
}

// --supersample auto (the default): a halo figure below the reference size renders at 2x and
// says so; --supersample 2 is the same image, 1 another; a figure without halos is not.
TEST(Cli, SupersamplesHaloFiguresBelowTheReferenceSize) {
    const fs::path a = tmp() / "ss_auto.png", two = tmp() / "ss_2.png", one = tmp() / "ss_1.png";
    const Result r = run("--size 48x40 --out " + a.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("rendered 48x40 (supersampled 2x)"), std::string::npos) << r.err;
    ASSERT_EQ(run("--size 48x40 --supersample 2 --quiet --out " + two.string()).code, 0);
    const Result r1 = run("--size 48x40 --supersample 1 --out " + one.string());
    ASSERT_EQ(r1.code, 0) << r1.err;
    EXPECT_EQ(r1.err.find("supersampled"), std::string::npos) << r1.err;
    const Result plain = run("--size 48x40 --no-halos --out " + one.string());
    EXPECT_EQ(plain.err.find("supersampled"), std::string::npos) << plain.err;
    const halo::Image ia = halo::readImage(a.string()), i2 = halo::readImage(two.string());
    EXPECT_EQ(halo::compareImages(ia, i2).maxAbs, 0.0);
    ASSERT_EQ(run("--size 48x40 --supersample 1 --quiet --out " + one.string()).code, 0);
    EXPECT_GT(halo::compareImages(ia, halo::readImage(one.string())).maxAbs, 0.02);
}

// A figure beyond one tile streams to the file band by band and equals the untiled render.
TEST(Cli, TiledFigureEqualsUntiled) {
    const fs::path whole = tmp() / "whole.png", tiled = tmp() / "tiled.png";
    const std::string common = " --size 300x240 --reference-size 120 --quiet --out ";
    ASSERT_EQ(run(common + whole.string()).code, 0);
    const Result r = run("--tile 200" + common + tiled.string());
    ASSERT_EQ(r.code, 0) << r.err;
    const halo::Image a = halo::readImage(whole.string()), b = halo::readImage(tiled.string());
    ASSERT_EQ(b.width, 300);
    ASSERT_EQ(b.height, 240);
    const auto d = halo::compareImages(a, b);
    EXPECT_LE(d.rmse, 1.0 / 255) << "max " << d.maxAbs;  // 8-bit files: rounding of equal floats
    // With a scale bar and letters, drawn into each band of the tiled figure from one layout.
    const std::string ann = " --scale-bar 40 --orientation-letters";
    ASSERT_EQ(run(ann + common + whole.string()).code, 0);
    ASSERT_EQ(run("--tile 200" + ann + common + tiled.string()).code, 0);
    const halo::Image c = halo::readImage(whole.string()), e = halo::readImage(tiled.string());
    const auto da = halo::compareImages(c, e);
    EXPECT_LE(da.rmse, 1.0 / 255) << "max " << da.maxAbs;
    EXPECT_GT(halo::compareImages(a, c).maxAbs, 0.3) << "the annotations are drawn";
}

} // namespace

// Labels on the command line: a map on another grid is refused (exit 3, the file and the
// problem named), a table without a map is a usage error, --label-info lists the labels, and a
// map on the demo's grid renders with a label-limited halo.
TEST(Cli, LabelMaps) {
    auto nrrd = [](const std::string& name, int n) {
        std::string s = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: " + std::to_string(n) + " " + std::to_string(n) +
                        " " + std::to_string(n) + "\nspacings: 6 6 6\nencoding: raw\n\n";
        for (int k = 0; k < n; ++k)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) s.push_back(char(i < n / 2 ? 1 : 2));
        return write(name, s);
    };
    const std::string good = nrrd("demo32.nrrd", 32), bad = nrrd("demo31.nrrd", 31);
    write("demo32.txt", "1 LeftHalf\n2 RightHalf\n");
    Result r = run("--label-table x.txt --out a.png");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--label-table needs --labels"), std::string::npos) << r.err;
    r = run("--label-info " + good);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("LeftHalf"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("16384 voxels"), std::string::npos) << r.err;
    const std::string scene = write("labels-scene.json", R"({"format": "halo-studio-scene", "version": 4,
        "volume": {"builtin": "demo", "size": 32},
        "halos": [{"name": "Left", "labelInfluence": {"labels": [{"name": "LeftHalf"}]},
                   "profile": [{"pos": 0, "rgba": [1, 0.5, 0, 0]}, {"pos": 1, "rgba": [1, 0.5, 0, 1]}]}]})");
    const std::string out = (tmp() / "labels.png").string();
    r = run("--scene " + scene + " --labels " + bad + " --size 48x48 --out " + out);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find(bad + ": the label map's grid is 31 x 31 x 31 voxels"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
    r = run("--scene " + scene + " --labels " + good + " --size 48x48 --out " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    // A name the map does not hold is a warning, not an error.
    r = run("--scene " + scene + " --labels " + good + " --label-table " + write("other.txt", "1 A\n2 B\n") +
            " --size 32x32 --out " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("has no label 'LeftHalf'"), std::string::npos) << r.err;
}

// --gradient-smoothing: a sigma in mm or auto; anything else is a usage error that names it,
// and the value reaches the scene that was rendered.
TEST(Cli, GradientSmoothing) {
    Result r = run("--gradient-smoothing strong --out a.png");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--gradient-smoothing"), std::string::npos) << r.err;
    r = run("--gradient-smoothing -1 --out a.png");
    EXPECT_EQ(r.code, 2) << r.err;
    const std::string out = (tmp() / "smoothed.png").string(), scene = (tmp() / "smoothed.json").string();
    r = run("--gradient-smoothing 2.5 --no-halos --size 32x32 --out " + out + " --save-scene " + scene + " --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(halo::readSceneFile(scene).render.gradientSmoothing, 2.5);
}

// DICOM series on the command line: --list-series lists the shared MR series (headers only) and
// --series picks by number or UID; a number beyond the list is an input error naming the choices.
TEST(Cli, DicomSeries) {
    const std::string dir = std::string(HALO_SHARED_DATA) + "/dicom_series_mr";
    if (!fs::exists(dir)) GTEST_SKIP() << "no " << dir << " (../shared/data absent)";
    Result r = run("--list-series " + dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("1 series"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("MR     35 slices of  256 x 256"), std::string::npos) << r.err;
    r = run("--volume " + dir + " --series 2 --out x.png");
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("no series '2'"), std::string::npos) << r.err;
    const std::string scene = (tmp() / "series.json").string();
    r = run("--volume " + dir + " --series 1 --no-halos --size 24x24 --quiet --out " + (tmp() / "s.png").string() +
            " --save-scene " + scene);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(halo::readSceneFile(scene).volume.series.rfind("1.3.12.2.1107.5.2.43", 0), 0u);
}

// --downsample 2: the volume renders at half its dims per axis (rounded up), the saved scene says
// 2, and the scene reloads to the same half-size volume; --volume on a scene resets it to 1.
TEST(Cli, DownsampleIsRecorded) {
    const std::string tooth = std::string(HALO_SHARED_DATA) + "/tooth_ct/tooth_103x94x161_uint8.raw";
    if (!fs::exists(tooth)) GTEST_SKIP() << "no " << tooth << " (../shared/data absent)";
    const std::string scene = (tmp() / "down.json").string(), png = (tmp() / "down.png").string();
    Result r = run("--volume " + tooth + " --downsample 2 --size 48x48 --out " + png + " --save-scene " + scene);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("downsampled by 2"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(png));
    const halo::Scene saved = halo::readSceneFile(scene);
    EXPECT_EQ(saved.volume.downsample, 2);
    const halo::Volume full = halo::loadVolume(tooth);
    const auto reloaded = halo::loadSceneVolume(saved.volume);
    EXPECT_EQ(reloaded->dims(), (full.dims() + glm::ivec3(1)) / 2);  // 103x94x161 -> 52x47x81
    EXPECT_NEAR(reloaded->spacing().x, 2 * full.spacing().x, 1e-12);
    const std::string again = (tmp() / "again.json").string();
    r = run("--scene " + scene + " --volume " + tooth + " --no-halos --size 16x16 --quiet --out " + png +
            " --save-scene " + again);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(halo::readSceneFile(again).volume.downsample, 1);
}

// --turntable: to an MP4 or a frame pattern; anything else for --out is a usage error, as are
// --layers and --cpu-reference with it, and a bad axis.
TEST(Cli, Turntable) {
    Result r = run("--turntable 4 --out a.png");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("frame pattern"), std::string::npos) << r.err;
    r = run("--turntable 4 --layers --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    r = run("--turntable 4 --turntable-axis Q --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--turntable-axis"), std::string::npos) << r.err;
    r = run("--turntable 0 --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    const fs::path mp4 = tmp() / "turn.mp4", frames = tmp() / "frames";
    r = run("--turntable 3 --turntable-axis s --size 32x32 --quiet --out " + mp4.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GT(fs::file_size(mp4), 100u);
    r = run("--turntable 2 --turntable-degrees 45 --size 32x32 --quiet --out " + (frames / "f_%03d.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(frames / "f_000.png"));
    EXPECT_TRUE(fs::exists(frames / "f_001.png"));
    EXPECT_FALSE(fs::exists(frames / "f_002.png"));
    r = run("--turntable 2 --size 33x32 --quiet --out " + (tmp() / "odd.mp4").string());
    EXPECT_EQ(r.code, 4) << r.err;
    EXPECT_NE(r.err.find("even width and height"), std::string::npos) << r.err;
}

// Halo sweeps and camera keyframes from the command line.
TEST(Cli, AnimationSweepsAndKeyframes) {
    Result r = run("--sweep 1:opacity:0:1 --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--sweep needs an animation"), std::string::npos) << r.err;
    r = run("--turntable 3 --sweep 1:colour:0:1 --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    r = run("--turntable 3 --sweep 1:focusPoint:0,0:1,1,1 --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    const fs::path frames = tmp() / "swept";
    r = run("--turntable 3 --turntable-degrees 0 --sweep 1:opacity:0:1 --size 32x32 --quiet --out " +
            (frames / "s_%d.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    std::string j0, j2;
    halo::readImage((frames / "s_0.png").string(), &j0);
    halo::readImage((frames / "s_2.png").string(), &j2);
    EXPECT_DOUBLE_EQ(halo::sceneFromJson(j0, "s_0.png").halos.at(0).opacityScale, 0.0);
    EXPECT_DOUBLE_EQ(halo::sceneFromJson(j2, "s_2.png").halos.at(0).opacityScale, 1.0);
    // A sweep of a halo the scene lacks is an input error naming it.
    r = run("--turntable 2 --sweep 9:spread:0:1 --size 32x32 --out " + (frames / "t_%d.png").string());
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("sweep 1: halo 9 does not exist"), std::string::npos) << r.err;
    // An animation file with keys at standard views.
    const std::string anim = write("anim.json", R"({"format": "halo-studio-animation", "version": 1, "turntable":
        {"frames": 3, "keys": [{"frame": 0, "view": "anterior"}, {"frame": 2, "view": "left"}],
         "sweeps": [{"halo": 1, "parameter": "spread", "from": 0.5, "to": 0.9}]}})");
    r = run("--animation " + anim + " --size 32x32 --quiet --out " + (frames / "k_%d.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(frames / "k_2.png"));
    r = run("--animation " + anim + " --turntable 5 --out a.mp4");
    EXPECT_EQ(r.code, 2) << r.err;
    r = run("--animation " + write("bad.json", R"({"format": "halo-studio-animation", "version": 1, "turntable": {"keys": [{"frame": 0}]}})") +
            " --size 32x32 --out " + (frames / "b_%d.png").string());
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("$.turntable.keys[0]"), std::string::npos) << r.err;
}

// A scan whose file stores no orientation (the shared CT head's NRRD has only spacings, and a
// cropped copy of it written here as an attached raw NRRD): --info says the orientation is
// unknown, and a render warns once, naming --orient; not with --orient, not for a scene that sets
// "orientation", not for a file that states one (the same crop with an LPS space) or the demo.
TEST(Cli, UnknownOrientationIsReportedAndWarned) {
    const std::string head = std::string(HALO_SHARED_DATA) + "/cthead_unc/CThead.nhdr";
    if (!fs::exists(head)) GTEST_SKIP() << "no " << head << " (../shared/data absent)";
    const halo::Volume ct = halo::loadVolume(head);
    const glm::ivec3 lo(64, 40, 20), d(128, 160, 60);
    std::string voxels;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const auto v = static_cast<std::int16_t>(ct.value(lo.x + i, lo.y + j, lo.z + k));
                voxels.append(reinterpret_cast<const char*>(&v), 2);  // little-endian host
            }
    const std::string sizes = "NRRD0004\ntype: short\ndimension: 3\nsizes: 128 160 60\nendian: little\nencoding: raw\n";
    const std::string crop = write("ct_crop.nrrd", sizes + "spacings: 1 1 2\n\n" + voxels);
    const std::string stated = write("ct_crop_lps.nrrd", sizes + "space: left-posterior-superior\n"
                                     "space directions: (1,0,0) (0,1,0) (0,0,2)\n\n" + voxels);
    const std::string unknownLine = "orientation: unknown (the file stores none; LPS assumed)\n";
    for (const std::string& f : {head, crop}) {
        const Result r = run("--info " + f);
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.err.find(unknownLine), std::string::npos) << r.err;
    }
    Result r = run("--info " + stated);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("orientation: LPS  (i -> (1, 0, 0)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("orientation: unknown"), std::string::npos) << r.err;

    const std::string warning = "halo-render: warning: ct_crop.nrrd stores no orientation; LPS assumed, so left/right "
                                "and front/back may be mirrored: give --orient (e.g. --orient LPI) or set it in the studio\n";
    auto warnings = [](const std::string& err) {
        int n = 0;
        for (std::size_t at = err.find("stores no orientation"); at != std::string::npos;
             at = err.find("stores no orientation", at + 1))
            ++n;
        return n;
    };
    const std::string png = " --size 32x32 --no-halos --out " + (tmp() / "orient.png").string();
    const std::string bare = (tmp() / "bare.json").string(), oriented = (tmp() / "oriented.json").string();
    r = run("--volume " + crop + png + " --save-scene " + bare);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(warning), std::string::npos) << r.err;
    EXPECT_EQ(warnings(r.err), 1) << r.err;
    r = run("--volume " + crop + png + " --quiet");  // a warning, so --quiet keeps it
    EXPECT_EQ(warnings(r.err), 1) << r.err;
    r = run("--scene " + bare + png);  // the scene names the file but sets no orientation
    EXPECT_EQ(warnings(r.err), 1) << r.err;
    r = run("--volume " + crop + " --orient LPI" + png + " --save-scene " + oriented);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(warnings(r.err), 0) << r.err;
    ASSERT_EQ(halo::readSceneFile(oriented).volume.orientation, "LPI");
    r = run("--scene " + oriented + png);
    EXPECT_EQ(warnings(r.err), 0) << r.err;
    r = run("--volume " + stated + png);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(warnings(r.err), 0) << r.err;
    r = run(png);  // the built-in demo, generated in LPS
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(warnings(r.err), 0) << r.err;
}

namespace {
// The pHYs chunk's pixels per metre (x) of a PNG, or 0 when it has none.
uint32_t pngPixelsPerMetre(const fs::path& png) {
    std::ifstream in(png, std::ios::binary);
    const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = b.find("pHYs");
    if (at == std::string::npos || at + 8 > b.size()) return 0;
    const auto* p = reinterpret_cast<const unsigned char*>(&b[at + 4]);
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}
} // namespace

// --width-mm 170 at 300 dpi with the aspect of --size 800x600: round(170 / 25.4 * 300) = 2008
// pixels across, 2008 * 600 / 800 = 1506 down, rendered at that size (the scene saved with the
// figure says so) and 11811 pixels per metre in pHYs.
TEST(Cli, PrintSize) {
    const fs::path png = tmp() / "column.png";
    Result r = run("--width-mm 170 --dpi 300 --size 800x600 --no-halos --quiet --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    std::string meta;
    halo::Image img = halo::readImage(png.string(), &meta);
    EXPECT_EQ(img.width, 2008);
    EXPECT_EQ(img.height, 1506);
    EXPECT_NE(meta.find("\"width\": 2008"), std::string::npos);
    EXPECT_EQ(pngPixelsPerMetre(png), 11811u);
    // The scene's 512 x 512 gives the aspect without --size; 300 dpi is the default.
    r = run("--width-mm 17 --no-halos --quiet --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    img = halo::readImage(png.string());
    EXPECT_EQ(img.width, 201);
    EXPECT_EQ(img.height, 201);
    EXPECT_EQ(pngPixelsPerMetre(png), 11811u);
    // Both sides given: the aspect is theirs; inches work the same.
    r = run("--width-mm 20 --height-mm 10 --dpi 254 --size 64x64 --no-halos --quiet --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    img = halo::readImage(png.string());
    EXPECT_EQ(img.width, 200);
    EXPECT_EQ(img.height, 100);
    r = run("--width-in 1 --dpi 100 --size 40x20 --no-halos --quiet --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    img = halo::readImage(png.string());
    EXPECT_EQ(img.width, 100);
    EXPECT_EQ(img.height, 50);
    // --dpi alone keeps the pixel size and writes the resolution (600 dpi: 23622 per metre).
    r = run("--dpi 600 --size 32x24 --no-halos --quiet --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    img = halo::readImage(png.string());
    EXPECT_EQ(img.width, 32);
    EXPECT_EQ(img.height, 24);
    EXPECT_EQ(pngPixelsPerMetre(png), 23622u);
    // Without --dpi or a print size the file holds no resolution.
    ASSERT_EQ(run("--size 32x24 --no-halos --quiet --out " + png.string()).code, 0);
    EXPECT_EQ(pngPixelsPerMetre(png), 0u);
}

// Turntable frames, layers and the CMYK TIFF get the dpi too; --cmyk with --transparent warns.
TEST(Cli, PrintResolutionEverywhere) {
    const fs::path frames = tmp() / "print_frames";
    fs::remove_all(frames);
    Result r = run("--turntable 2 --dpi 300 --size 24x24 --no-halos --quiet --out " + (frames / "f_%02d.png").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(pngPixelsPerMetre(frames / "f_00.png"), 11811u);
    EXPECT_EQ(pngPixelsPerMetre(frames / "f_01.png"), 11811u);
    const fs::path tif = tmp() / "print_layers.tif";
    r = run("--layers --dpi 300 --size 32x24 --quiet --out " + tif.string());
    ASSERT_EQ(r.code, 0) << r.err;
    auto in = OIIO::ImageInput::open(tif.string());
    ASSERT_TRUE(in);
    int pages = 0;
    for (int s = 0; in->seek_subimage(s, 0); ++s, ++pages) {
        EXPECT_FLOAT_EQ(in->spec().get_float_attribute("XResolution"), 300) << "page " << s;
        EXPECT_EQ(in->spec().get_string_attribute("ResolutionUnit"), "in") << "page " << s;
        EXPECT_NE(in->spec().find_attribute("ICCProfile"), nullptr) << "page " << s;
    }
    EXPECT_GE(pages, 3);
    const char* profile = "/usr/share/color/icc/ghostscript/default_cmyk.icc";
    if (!fs::exists(profile)) GTEST_SKIP() << profile << " is missing (Debian package libgs-common)";
    const fs::path cmyk = tmp() / "print_cmyk.tif";
    r = run(std::string("--cmyk ") + profile + " --transparent --width-mm 10 --quiet --out " + cmyk.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: --cmyk: CMYK has no alpha; the figure is flattened over the scene's background"),
              std::string::npos) << r.err;
    in = OIIO::ImageInput::open(cmyk.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 118);  // 10 mm at 300 dpi
    EXPECT_EQ(in->spec().get_int_attribute("tiff:PhotometricInterpretation"), 5);  // separated
    EXPECT_EQ(in->spec().get_string_attribute("ICCProfile:color_space"), "CMYK");
    EXPECT_FLOAT_EQ(in->spec().get_float_attribute("XResolution"), 300);
}
