// halo-render --sheet: the sheet's panels equal the standalone halo-render runs of their scenes
// at the panel size (the files compared, away from the letters), and bad sheets, panels and
// option combinations exit with the documented codes and name the field.
#include <gtest/gtest.h>

#include "CliRun.h"
#include "halo/Image.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace {

using Result = halo::test::CliResult;
Result run(const std::string& args) { return halo::test::runHaloRender(args); }
fs::path tmp() { return halo::test::processTempDir("halo_sheet_cli_"); }
std::string write(const std::string& name, const std::string& text) { return halo::test::writeTextFile(tmp(), name, text); }

// Largest channel difference of a 96x96 panel at a top-down origin of the sheet and a
// standalone render, leaving out the top-left corner where the letter is (32x20 pixels: "(a)"
// at 96/14 pixels a em takes about 17x12 with its inset).
double panelDifference(const halo::Image& sheet, int ox, const halo::Image& ref) {
    double m = 0;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x) {
            if (x < 32 && 95 - y < 20) continue;
            const float* a = sheet.at(ox + x, sheet.height - 96 + y);
            for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(a[c] - ref.at(x, y)[c])));
        }
    return m;
}

TEST(SheetCli, PanelsEqualTheStandaloneRuns) {
    const std::string sheet = write("two.json", R"({"format": "halo-studio-sheet", "version": 1,
        "panelSize": [96, 96], "gutter": 4, "panels": [{"noHalos": true}, {"preset": "dark-depth-halo"}]})");
    const std::string out = (tmp() / "sheet.png").string(), a = (tmp() / "a.png").string(), b = (tmp() / "b.png").string();
    const Result r = run("--sheet " + sheet + " --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("panel 1 of 2 (a): the base scene, no halos, 96x96"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("panel 2 of 2 (b): the base scene, dark-depth-halo, 96x96"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("loading the built-in demo"), r.err.rfind("loading the built-in demo")) << "loaded once: " << r.err;
    ASSERT_EQ(run("--no-halos --size 96x96 --quiet --out " + a).code, 0);
    ASSERT_EQ(run("--preset dark-depth-halo --size 96x96 --quiet --out " + b).code, 0);
    const halo::Image s = halo::readImage(out), ra = halo::readImage(a), rb = halo::readImage(b);
    ASSERT_EQ(s.width, 96 * 2 + 4);
    ASSERT_EQ(s.height, 96);
    // The same floats written to 8-bit files: equal, or one step apart at most.
    const double da = panelDifference(s, 0, ra), db = panelDifference(s, 100, rb);
    std::cout << "max |sheet - standalone| away from the letters: (a) " << da << ", (b) " << db << "\n";
    EXPECT_LE(da, 1.0 / 255 + 1e-6);
    EXPECT_LE(db, 1.0 / 255 + 1e-6);
    EXPECT_GT(panelDifference(s, 100, ra), 0.2) << "panel (b) must not equal panel (a)'s render";
    // A scene file of its own and the same panel from the command line's base scene agree too.
    const std::string scene = write("halo.json", R"({"format": "halo-studio-scene", "version": 13, "volume": {"builtin": "demo", "size": 64}})");
    const std::string one = write("one.json", R"({"format": "halo-studio-sheet", "version": 1, "panelSize": [96, 96],
        "panels": [{"scene": "halo.json", "view": "left"}, {"view": "left"}]})");
    ASSERT_EQ(run("--sheet " + one + " --scene " + scene + " --preset cartoon --quiet --out " + out).code, 0);
    ASSERT_EQ(run("--scene " + scene + " --view left --size 96x96 --quiet --out " + a).code, 0);
    ASSERT_EQ(run("--scene " + scene + " --preset cartoon --view left --size 96x96 --quiet --out " + b).code, 0);
    const halo::Image s2 = halo::readImage(out), ra2 = halo::readImage(a), rb2 = halo::readImage(b);
    EXPECT_LE(panelDifference(s2, 0, ra2), 1.0 / 255 + 1e-6);
    EXPECT_LE(panelDifference(s2, 96 + 16, rb2), 1.0 / 255 + 1e-6);
}

struct Case { const char* name; std::string args; int code; std::string expect; };
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
class SheetCliErrors : public ::testing::TestWithParam<Case> {};

TEST_P(SheetCliErrors, ExitCodeAndMessage) {
    const Case& c = GetParam();
    const Result r = run(c.args);
    EXPECT_EQ(r.code, c.code) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
}

const std::string out = " --quiet --out " + (tmp() / "bad.png").string();
const std::string head = R"({"format": "halo-studio-sheet", "version": 1, "panelSize": [32, 32], )";

INSTANTIATE_TEST_SUITE_P(Bad, SheetCliErrors, ::testing::Values(
    Case{"missingSheet", "--sheet /nonexistent/sheet.json" + out, 3, "/nonexistent/sheet.json"},
    Case{"badView", "--sheet " + write("v.json", head + R"("panels": [{}, {"view": "frontal"}]})") + out, 3,
         "v.json: $.panels[1].view: 'frontal' is not a view"},
    Case{"wrongType", "--sheet " + write("t.json", head + R"("columns": "two", "panels": [{}]})") + out, 3,
         "t.json: $.columns: expected an integer"},
    Case{"missingPanelScene", "--sheet " + write("m.json", head + R"("panels": [{"scene": "nowhere.json"}]})") + out, 3,
         "m.json: $.panels[0].scene: " + (tmp() / "nowhere.json").string()},
    Case{"missingPanelVolume", "--sheet " + write("mv.json", head + R"("panels": [{}]})") + " --volume /nonexistent/head.nrrd" + out, 3,
         "mv.json: $.panels[0]: /nonexistent/head.nrrd"},
    Case{"badBaseScene", "--sheet " + write("ok.json", head + R"("panels": [{}]})") + " --scene /nonexistent/base.json" + out, 3,
         "/nonexistent/base.json"},
    Case{"cmykToPng", "--sheet " + write("c.json", head + R"("print": {"cmykProfile": "press.icc"}, "panels": [{}]})") + out, 3,
         "c.json: $.print.cmykProfile: a CMYK separation is written to TIFF only"},
    Case{"sheetWithSize", "--sheet x.json --size 64x64" + out, 2, "--sheet: the sheet sets the panels' size"},
    Case{"sheetWithLayers", "--sheet x.json --layers --out x.tif", 2, "--sheet"},
    Case{"unwritable", "--sheet " + write("w.json", head + R"("panels": [{"noHalos": true}]})") + " --quiet --out /nonexistent-dir/s.png", 4,
         "/nonexistent-dir/s.png"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SheetCli, UnknownKeyWarnsAndStillRenders) {
    const std::string sheet = write("warn.json", head + R"("gutters": 3, "panels": [{"noHalos": true}]})");
    const Result r = run("--sheet " + sheet + " --out " + (tmp() / "warn.png").string());
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + sheet + ": $.gutters: unknown key (ignored)"), std::string::npos) << r.err;
}

} // namespace

namespace {

// A scene's own annotations (here a scale bar from the command line) are in its panel as in its
// standalone figure.
TEST(SheetCli, PanelsKeepTheSceneAnnotations) {
    const std::string sheet = write("bar.json", R"({"format": "halo-studio-sheet", "version": 1,
        "panelSize": [96, 96], "gutter": 4, "panels": [{"noHalos": true}, {}]})");
    const std::string out = (tmp() / "bar-sheet.png").string(), a = (tmp() / "bar-a.png").string(),
                      plain = (tmp() / "bar-plain.png").string();
    const std::string bar = " --scale-bar 50 --scale-bar-corner bottom-right";
    const Result r = run("--sheet " + sheet + bar + " --quiet --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(run("--no-halos --size 96x96" + bar + " --quiet --out " + a).code, 0);
    ASSERT_EQ(run("--no-halos --size 96x96 --quiet --out " + plain).code, 0);
    const halo::Image s = halo::readImage(out), ra = halo::readImage(a), rp = halo::readImage(plain);
    const double d = panelDifference(s, 0, ra), withoutBar = panelDifference(s, 0, rp);
    std::cout << "max |sheet (a) - standalone with the bar| " << d << ", without the bar " << withoutBar << "\n";
    EXPECT_LE(d, 1.0 / 255 + 1e-6);
    EXPECT_GT(withoutBar, 0.3) << "the bar is drawn in the panel";
}

// Callouts of a scene (the MRI with the AAL atlas): a panel places and lays them out for its own
// view and size, as a standalone render of its scene does.
TEST(SheetCli, PanelsPlaceTheSceneCallouts) {
    const std::string mri = std::string(HALO_SHARED_DATA) + "/nifti_ch2/ch2.nii.gz";
    const std::string aal = std::string(HALO_SHARED_DATA) + "/nifti_ch2/aal.nii.gz";
    if (!fs::exists(mri) || !fs::exists(aal)) GTEST_SKIP() << "no " << mri << " (../shared/data absent)";
    constexpr int kSize = 320;  // room beside the brain for the names
    const std::string size = " --size " + std::to_string(kSize) + "x" + std::to_string(kSize);
    const std::string scene = (tmp() / "callouts-scene.json").string();
    const std::string inputs = " --volume " + mri + " --labels " + aal + " --preset hippocampus-halo" + size;
    const std::string a = (tmp() / "callouts-a.png").string(), out = (tmp() / "callouts-sheet.png").string();
    Result r = run(inputs + " --callouts Hippocampus_L,Hippocampus_R --quiet --save-scene " + scene + " --out " + a);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find("left out"), std::string::npos) << r.err;
    const std::string sheet = write("callouts.json", R"({"format": "halo-studio-sheet", "version": 1,
        "panelSize": [320, 320], "gutter": 4, "panels": [{}, {"noHalos": true}]})");
    r = run("--sheet " + sheet + " --scene " + scene + " --quiet --out " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string plain = (tmp() / "callouts-plain.png").string();
    ASSERT_EQ(run(inputs + " --quiet --out " + plain).code, 0);
    const halo::Image s = halo::readImage(out), ra = halo::readImage(a), rp = halo::readImage(plain);
    ASSERT_EQ(s.height, kSize);
    // Panel (a) against a standalone render, away from its letter (the top-left 64 x 48 pixels).
    auto difference = [&](const halo::Image& ref) {
        double m = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                if (x < 64 && kSize - 1 - y < 48) continue;
                for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(s.at(x, y)[c] - ref.at(x, y)[c])));
            }
        return m;
    };
    const double d = difference(ra), without = difference(rp);
    std::cout << "max |sheet (a) - standalone with callouts| " << d << ", without them " << without << "\n";
    EXPECT_LE(d, 1.0 / 255 + 1e-6);
    EXPECT_GT(without, 0.3) << "the callouts are drawn in the panel";
}

} // namespace
