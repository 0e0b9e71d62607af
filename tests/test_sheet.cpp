// Figure sheets: the reader's checks (unknown keys warn, bad fields fail with their JSON path,
// a missing panel scene is named), the layout, and a rendered sheet whose panels are the
// standalone renders of their scenes away from the letters, whose gutter is the background and
// whose letters are really drawn.
#include <gtest/gtest.h>

#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/SceneSetup.h"
#include "halo/SheetRender.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace halo;

namespace {

std::string failure(const std::string& text, const std::string& baseDir = "") {
    try {
        sheetFromJson(text, "sheet.json", baseDir);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

const char* kTwo = R"({"format": "halo-studio-sheet", "version": 1, "panelSize": [96, 96], "gutter": 6,
    "panels": [{"noHalos": true}, {"preset": "dark-depth-halo"}]})";

TEST(SheetReader, ReadsFieldsAndRoundTrips) {
    ReadReport rep;
    const FigureSheet s = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "columns": 2,
        "panelSize": [120, 80], "gutter": 10, "letters": false, "letterStyle": "A", "background": [0, 0, 0.5],
        "print": {"widthMm": 170, "dpi": 300, "cmykProfile": "press.icc"},
        "panels": [{"scene": "a.json", "caption": "without"}, {"preset": "mine/p.json", "view": "left"}, {}]})",
                                        "sheet.json", "/figs", &rep);
    EXPECT_TRUE(rep.warnings.empty());
    ASSERT_EQ(s.panels.size(), 3u);
    EXPECT_EQ(s.panels[0].scene, "/figs/a.json");
    EXPECT_EQ(s.panels[0].caption, "without");
    EXPECT_EQ(s.panels[1].preset, "/figs/mine/p.json");
    EXPECT_EQ(s.panels[1].view, "left");
    EXPECT_TRUE(s.panels[2].scene.empty());
    EXPECT_EQ(s.columns, 2);
    EXPECT_EQ(s.panelWidth, 120);
    EXPECT_EQ(s.panelHeight, 80);
    EXPECT_EQ(s.letterStyle, LetterStyle::Upper);
    EXPECT_FALSE(s.letters);
    EXPECT_EQ(s.print.dpi, 300);
    EXPECT_EQ(s.cmykProfile, "/figs/press.icc");
    ImageWriteOptions wo;
    wo.alpha = true;
    wo.sceneJson = "{}";
    applySheetPrint(s, wo);
    EXPECT_EQ(wo.dpi, 300);
    EXPECT_EQ(wo.cmykProfile, "/figs/press.icc");
    EXPECT_FALSE(wo.alpha);
    EXPECT_TRUE(wo.sceneJson.empty());
    EXPECT_EQ(sheetFromJson(sheetToJson(s, "/figs"), "again.json", "/figs"), s);
    EXPECT_EQ(panelLetter(1, LetterStyle::Parenthesised), "(b)");
    EXPECT_EQ(panelLetter(2, LetterStyle::Lower), "c");
}

TEST(SheetReader, UnknownKeyWarnsAndBadFieldsFailWithTheirPath) {
    ReadReport rep;
    sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "colour": 3, "panels": [{"noHalo": true}]})",
                  "sheet.json", "", &rep);
    ASSERT_EQ(rep.warnings.size(), 2u);
    EXPECT_NE(std::find(rep.warnings.begin(), rep.warnings.end(), "sheet.json: $.colour: unknown key (ignored)"), rep.warnings.end());
    EXPECT_NE(std::find(rep.warnings.begin(), rep.warnings.end(), "sheet.json: $.panels[0].noHalo: unknown key (ignored)"), rep.warnings.end());

    const std::string head = R"({"format": "halo-studio-sheet", "version": 1, )";
    EXPECT_EQ(failure(head + R"("panels": [{}, {"view": "frontal"}]})"),
              "sheet.json: $.panels[1].view: 'frontal' is not a view (anterior, posterior, left, right, superior, inferior)");
    EXPECT_EQ(failure(head + R"("gutter": "wide", "panels": [{}]})"), "sheet.json: $.gutter: expected an integer, found string");
    EXPECT_EQ(failure(head + R"("panelSize": [96, 8], "panels": [{}]})"), "sheet.json: $.panelSize[1]: 8 is out of range [16, 4096]");
    EXPECT_EQ(failure(head + R"("panels": [{"noHalos": "yes"}]})"), "sheet.json: $.panels[0].noHalos: expected true or false, found string");
    EXPECT_EQ(failure(head + R"("panels": [{"noHalos": true, "preset": "cartoon"}]})"),
              "sheet.json: $.panels[0].preset: a panel has either \"noHalos\" or a \"preset\", not both");
    EXPECT_EQ(failure(head + R"("letterStyle": "i", "panels": [{}]})"), "sheet.json: $.letterStyle: 'i' is not \"(a)\", \"a\" or \"A\"");
    EXPECT_EQ(failure(head + R"("panels": []})"), "sheet.json: $.panels: 0 panels; a sheet has 1 to 26");
    EXPECT_EQ(failure(head + R"("print": {"widthMm": 170}, "panels": [{}]})"),
              "sheet.json: $.print.dpi: missing (the resolution the print size is at)");
    EXPECT_EQ(failure(R"({"format": "halo-studio-scene", "version": 1, "panels": [{}]})"),
              "sheet.json: $.format: \"halo-studio-scene\" is not \"halo-studio-sheet\"");
    EXPECT_NE(failure(R"({"format": "halo-studio-sheet", "version": 2, "panels": [{}]})").find("newer than this program reads"), std::string::npos);
}

TEST(SheetReader, MissingPanelSceneIsNamedBeforeAnythingLoads) {
    const FigureSheet s = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1,
        "panels": [{}, {"scene": "gone.json"}]})", "/figs/sheet.json", "/figs");
    SheetBase base;
    base.scene = builtinScene("demo", &base.report);
    try {
        prepareSheetPanels(s, "/figs/sheet.json", &base, layoutSheet(s));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/figs/sheet.json: $.panels[1].scene: /figs/gone.json: ", 0), 0u) << e.what();
    }
    const FigureSheet p = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "panels": [{"preset": "no-such"}]})", "s.json");
    try {
        prepareSheetPanels(p, "s.json", &base, layoutSheet(p));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("s.json: $.panels[0].preset: "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no-such"), std::string::npos) << e.what();
    }
}

TEST(SheetLayout, GridGuttersCaptionsAndPrintSize) {
    FigureSheet s = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "columns": 2, "panelSize": [100, 50],
        "gutter": 8, "panels": [{}, {}, {"caption": "c"}]})", "s.json");
    SheetLayout l = layoutSheet(s);
    EXPECT_EQ(l.columns, 2);
    EXPECT_EQ(l.rows, 2);
    EXPECT_EQ(l.captionHeight, 5);  // ceil(1.8 * 50 / 22)
    EXPECT_EQ(l.width, 2 * 100 + 8);
    EXPECT_EQ(l.height, 2 * (50 + 5) + 8);
    ASSERT_EQ(l.origins.size(), 3u);
    EXPECT_EQ(l.origins[1], glm::ivec2(108, 0));
    EXPECT_EQ(l.origins[2], glm::ivec2(0, 63));
    // 85 mm at 300 dpi is 1004 pixels: two panels and one gutter of 8 fill it.
    s.print = {85, 0, 300};
    l = layoutSheet(s);
    EXPECT_EQ(l.width, 1004);
    EXPECT_EQ(l.panelWidth, 498);
    EXPECT_EQ(l.panelHeight, 249);
}

// A panel's standalone render, by the steps halo-render takes (not through SheetRender.cpp).
Image standalone(const std::string& preset, bool noHalos, int w, int h) {
    ReadReport rep;
    Scene s = builtinScene("demo", &rep);
    if (!preset.empty()) applyPreset(s, builtinPreset(preset));
    if (noHalos) s.halos.clear();
    s.width = w, s.height = h;
    static const std::shared_ptr<Volume> v = loadSceneVolume(s.volume);
    completeScene(s, rep, *v);
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.setLabels(nullptr);
    RenderOptions o;
    o.supersample = exportSupersample(s, w, h);  // halo panels below the reference size: 2x
    r.render(s, w, h, o);
    return r.readImage();
}

// The panel's pixels (bottom-up) cut out of the sheet at a top-down origin.
Image cut(const Image& sheet, glm::ivec2 o, int w, int h) {
    Image p(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            std::copy_n(sheet.at(o.x + x, sheet.height - 1 - (o.y + h - 1 - y)), 4, p.at(x, y));
    return p;
}

// Largest channel difference inside (or outside) a top-down box of panel pixels.
double maxDiff(const Image& a, const Image& b, glm::dvec2 lo, glm::dvec2 hi, bool inside) {
    double m = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const int yd = a.height - 1 - y;
            const bool in = x + 1 > lo.x && x < hi.x && yd + 1 > lo.y && yd < hi.y;
            if (in != inside) continue;
            for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(a.at(x, y)[c] - b.at(x, y)[c])));
        }
    return m;
}

TEST(SheetRender, PanelsAreTheStandaloneRendersAwayFromTheLetters) {
    const FigureSheet sheet = sheetFromJson(kTwo, "two.json");
    const SheetLayout layout = layoutSheet(sheet);
    ASSERT_EQ(layout.width, 96 * 2 + 6);
    ASSERT_EQ(layout.height, 96);
    SheetBase base;
    base.scene = builtinScene("demo", &base.report);
    const auto panels = prepareSheetPanels(sheet, "two.json", &base, layout);
    ASSERT_EQ(panels.size(), 2u);
    EXPECT_EQ(panels[0].volume.get(), panels[1].volume.get()) << "the same volume source is loaded once";
    const SheetRender s = renderSheet(test::renderer(), sheet, layout, panels);
    ASSERT_EQ(s.letters.size(), 2u);
    EXPECT_EQ(s.letters[0].text, "(a)");
    EXPECT_EQ(s.letters[1].text, "(b)");
    EXPECT_NEAR(s.letters[0].sizePx, 96 / 22.0, 1e-9);
    const Image ref[2] = {standalone("", true, 96, 96), standalone("dark-depth-halo", false, 96, 96)};
    EXPECT_GT(compareImages(ref[0], ref[1]).maxAbs, 0.2) << "the two panels must differ for the test to mean anything";
    for (int i = 0; i < 2; ++i) {
        const glm::dvec2 o(layout.origins[i]);
        const Image got = cut(s.image, layout.origins[i], 96, 96);
        // The letter's box grown by 2 pixels for its anti-aliased edge.
        const glm::dvec2 lo = s.letters[i].boxLo() - o - 2.0, hi = s.letters[i].boxHi() - o + 2.0;
        const double outside = maxDiff(got, ref[i], lo, hi, false);
        const double inside = maxDiff(got, ref[i], lo, hi, true);
        std::cout << "panel " << i << ": max |sheet - standalone| outside the letter " << outside
                  << ", inside " << inside << "\n";
        EXPECT_EQ(outside, 0.0) << "panel " << i;  // the same floats, copied (opaque background)
        EXPECT_GT(inside, 0.3) << "panel " << i << ": the letter is not drawn";
    }
    // The gutter is the sheet's background (white) on every row.
    for (int y = 0; y < layout.height; ++y)
        for (int x = 96; x < 102; ++x)
            for (int c = 0; c < 4; ++c) ASSERT_EQ(s.image.at(x, y)[c], 1.0f) << x << "," << y;
    if (HasFailure()) writeImage(test::outputDir("sheet") + "/sheet.png", s.image);
}

// The letters' tone follows what lies under them: dark on the demo's white, light on black.
TEST(SheetRender, LetterToneFollowsThePanel) {
    FigureSheet sheet = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "panelSize": [64, 64], "gutter": 0,
        "panels": [{}, {}]})", "s.json");
    const SheetLayout layout = layoutSheet(sheet);
    Image white(64, 64), black(64, 64);
    for (std::size_t i = 0; i < white.pixels.size(); ++i) white.pixels[i] = 1.0f, black.pixels[i] = (i % 4 == 3) ? 1.0f : 0.0f;
    const SheetRender s = composeSheet(sheet, layout, {white, black});
    auto darkest = [&](int i, bool dark) {
        const PlacedText& t = s.letters[i];
        double best = dark ? 1 : 0;
        for (int y = int(t.boxLo().y); y < int(t.boxHi().y); ++y)
            for (int x = int(t.boxLo().x); x < int(t.boxHi().x); ++x) {
                const double v = s.image.at(x, s.image.height - 1 - y)[1];
                best = dark ? std::min(best, v) : std::max(best, v);
            }
        return best;
    };
    EXPECT_LT(darkest(0, true), 0.2) << "dark letter on white";
    EXPECT_GT(darkest(1, false), 0.8) << "light letter on black";
}

} // namespace

namespace {

// Captions sit in the band under their panel, centred; a long one is set smaller and cut to fit.
TEST(SheetRender, CaptionsStayUnderTheirPanel) {
    const FigureSheet sheet = sheetFromJson(R"({"format": "halo-studio-sheet", "version": 1, "panelSize": [110, 110], "gutter": 4,
        "panels": [{"caption": "a"}, {"caption": "a caption far too long for a panel a hundred and ten pixels wide"}]})", "s.json");
    const SheetLayout layout = layoutSheet(sheet);
    Image grey(110, 110);
    for (std::size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = (i % 4 == 3) ? 1.0f : 0.5f;
    const SheetRender s = composeSheet(sheet, layout, {grey, grey});
    ASSERT_EQ(s.captions.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        const PlacedText& t = s.captions[i];
        EXPECT_GE(t.boxLo().x, layout.origins[i].x) << i;
        EXPECT_LE(t.boxHi().x, layout.origins[i].x + 110) << i;
        EXPECT_GE(t.boxLo().y, 110) << i;
        EXPECT_LE(t.boxHi().y, layout.height) << i;
    }
    EXPECT_NEAR(s.captions[0].sizePx, 5.0, 1e-9);
    EXPECT_EQ(s.captions[1].sizePx, 4.0) << "set at the smallest size";
    EXPECT_TRUE(s.captions[1].text.ends_with("\u2026")) << "and cut: " << s.captions[1].text;
    EXPECT_EQ(s.captions[1].text.rfind("a caption far", 0), 0u) << s.captions[1].text;
    EXPECT_NEAR((s.captions[0].boxLo().x + s.captions[0].boxHi().x) / 2, 55, 0.5) << "centred";
}

} // namespace
