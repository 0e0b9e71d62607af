// Callouts from labels (Callouts.h, FigureSvg.h): anchors on the structures' visible surfaces, a
// layout without overlapping names or crossing leaders, the SVG a person edits.
#include "CliRun.h"
#include "TestUtil.h"

#include "halo/Annotations.h"
#include "halo/Callouts.h"
#include "halo/Error.h"
#include "halo/FigureSvg.h"
#include "halo/LabelMap.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

using namespace halo;

namespace {

// Two placed texts' boxes (measured again with measureText) overlap.
bool textsOverlap(const PlacedText& a, const PlacedText& b) {
    const TextExtent ea = measureText(a.text, a.sizePx), eb = measureText(b.text, b.sizePx);
    const glm::dvec2 alo(a.pos.x, a.pos.y - ea.ascent), ahi(a.pos.x + ea.width, a.pos.y + ea.descent);
    const glm::dvec2 blo(b.pos.x, b.pos.y - eb.ascent), bhi(b.pos.x + eb.width, b.pos.y + eb.descent);
    return alo.x < bhi.x && blo.x < ahi.x && alo.y < bhi.y && blo.y < ahi.y;
}

// Every check of a layout that does not depend on where the anchors came from: names inside the
// figure, no two boxes overlapping, no two leaders crossing, each leader from its name's inner
// end to its anchor. Returns the number of failures.
int checkLayout(const AnnotationLayout& L) {
    int bad = 0;
    const double cx = 0.5 * (L.contentLo.x + L.contentHi.x);
    for (std::size_t i = 0; i < L.callouts.size(); ++i) {
        const PlacedCallout& c = L.callouts[i];
        const TextExtent e = measureText(c.label.text, c.label.sizePx);
        const bool left = c.anchorPx.x < cx;
        EXPECT_GE(c.label.pos.x, 0) << c.name;
        EXPECT_LE(c.label.pos.x + e.width, L.width) << c.name;
        EXPECT_GE(c.label.pos.y - e.ascent, 0) << c.name;
        EXPECT_LE(c.label.pos.y + e.descent, L.height) << c.name;
        EXPECT_EQ(c.leader.size(), 2u) << c.name;
        if (c.leader.size() < 2) { ++bad; continue; }
        EXPECT_LT(glm::length(c.leader.back() - c.anchorPx), 1e-9) << c.name;
        // The leader starts beside the name's inner end, at the height of its box's middle.
        const double innerX = left ? c.label.pos.x + e.width : c.label.pos.x;
        EXPECT_NEAR(c.leader.front().x, innerX + (left ? 1 : -1) * 0.3 * c.label.sizePx, 0.01 * c.label.sizePx + 1e-9) << c.name;
        EXPECT_GT(c.leader.front().y, c.label.pos.y - e.ascent - 1e-9) << c.name;
        EXPECT_LT(c.leader.front().y, c.label.pos.y + e.descent + 1e-9) << c.name;
        for (std::size_t j = i + 1; j < L.callouts.size(); ++j) {
            const PlacedCallout& d = L.callouts[j];
            if (textsOverlap(c.label, d.label)) { ++bad; ADD_FAILURE() << "the names of " << c.name << " and " << d.name << " overlap"; }
            if (d.leader.size() == 2 && segmentsCross(c.leader[0], c.leader[1], d.leader[0], d.leader[1])) {
                ++bad;
                ADD_FAILURE() << "the leaders of " << c.name << " and " << d.name << " cross";
            }
        }
    }
    return bad;
}

AnnotationLayout syntheticLayout(int w, int h, glm::dvec2 lo, glm::dvec2 hi, double textPx) {
    AnnotationLayout L;
    L.width = w;
    L.height = h;
    L.textPx = textPx;
    L.contentLo = lo;
    L.contentHi = hi;
    return L;
}

} // namespace

TEST(CalloutLayout, SegmentsCross) {
    EXPECT_TRUE(segmentsCross({0, 0}, {10, 10}, {0, 10}, {10, 0}));
    EXPECT_FALSE(segmentsCross({0, 0}, {10, 0}, {0, 1}, {10, 1}));
    EXPECT_TRUE(segmentsCross({0, 0}, {10, 0}, {5, 0}, {5, 5}));    // an end on the other
    EXPECT_FALSE(segmentsCross({0, 0}, {4, 0}, {5, 0}, {9, 0}));    // collinear, apart
    EXPECT_TRUE(segmentsCross({0, 0}, {6, 0}, {5, 0}, {9, 0}));     // collinear, overlapping
}

// Anchors far apart in y: every name at its anchor's height (the least-squares placement moves
// nothing that need not move), left of the content for anchors left of its centre, in order.
TEST(CalloutLayout, NamesAtTheirAnchorsWhenThereIsRoom) {
    AnnotationLayout L = syntheticLayout(800, 600, {250, 50}, {550, 550}, 14);
    std::vector<CalloutTarget> t = {{"Alpha", {300, 100}}, {"Beta", {320, 300}}, {"Gamma", {280, 500}},
                                    {"Delta", {500, 150}}, {"Epsilon", {520, 450}}};
    layoutCalloutTargets(L, t);
    ASSERT_EQ(L.callouts.size(), t.size());
    EXPECT_TRUE(L.notes.empty());
    for (const PlacedCallout& c : L.callouts) {
        const bool left = c.anchorPx.x < 400;
        EXPECT_NEAR(c.leader.front().y, c.anchorPx.y, 1e-9) << c.name;
        if (left) EXPECT_LE(c.label.pos.x + c.label.extent.width, 250.0) << c.name;
        else EXPECT_GE(c.label.pos.x, 550.0) << c.name;
    }
    EXPECT_EQ(checkLayout(L), 0);
}

// A crowd: 40 anchors scattered over the content (a fixed pseudo-random sequence), many at
// nearly the same height. Metric: overlapping name boxes (measureText) and crossing leaders
// (segment intersection), threshold 0; every name placed; within a column the names' order is
// that of their anchors' y wherever that order leaves the leaders uncrossed.
TEST(CalloutLayout, ACrowdWithoutOverlapsOrCrossings) {
    AnnotationLayout L = syntheticLayout(900, 900, {300, 100}, {600, 800}, 12);
    std::vector<CalloutTarget> t;
    unsigned s = 12345;
    auto rnd = [&] { s = s * 1103515245u + 12345u; return double((s >> 8) & 0xffff) / 65535.0; };
    for (int i = 0; i < 40; ++i) t.push_back({"Structure_" + std::to_string(i), {300 + 300 * rnd(), 300 + 300 * rnd()}});
    layoutCalloutTargets(L, t);
    EXPECT_EQ(L.callouts.size(), t.size());
    EXPECT_TRUE(L.notes.empty()) << (L.notes.empty() ? "" : L.notes[0]);
    EXPECT_EQ(checkLayout(L), 0);
}

// More names than a column holds at the layout's text size: they are set smaller, down to
// kCalloutMinTextScale of it, and all placed.
TEST(CalloutLayout, CrowdedColumnsSetNamesSmaller) {
    AnnotationLayout L = syntheticLayout(1000, 500, {300, 50}, {700, 450}, 20);
    std::vector<CalloutTarget> t;
    for (int i = 0; i < 40; ++i) t.push_back({"Name_" + std::to_string(i), {350.0 + (i % 2) * 300.0, 100.0 + 7.0 * i}});
    layoutCalloutTargets(L, t);
    EXPECT_EQ(L.callouts.size(), t.size());
    EXPECT_TRUE(L.notes.empty()) << (L.notes.empty() ? "" : L.notes[0]);
    ASSERT_FALSE(L.callouts.empty());
    EXPECT_LT(L.callouts[0].label.sizePx, 20.0);
    EXPECT_GE(L.callouts[0].label.sizePx, kCalloutMinTextScale * 20.0);
    EXPECT_EQ(checkLayout(L), 0);
}

// A figure too small for its names: what fits is placed without overlaps, the rest is named in
// a note; a content box that fills the figure puts the columns at its edges, over it.
TEST(CalloutLayout, WhatDoesNotFitIsReported) {
    AnnotationLayout L = syntheticLayout(300, 120, {0, 0}, {300, 120}, 12);
    std::vector<CalloutTarget> t;
    for (int i = 0; i < 20; ++i) {
        std::string name = std::to_string(i);
        name.insert(0, 1, 'L');  // not "L" + ...: GCC 12 warns of a memcpy overlap there (-Wrestrict, a false positive)
        t.push_back({name, {100.0 + (i % 2) * 100.0 + i, 50.0 + i}});
    }
    layoutCalloutTargets(L, t);
    EXPECT_LT(L.callouts.size(), t.size());
    EXPECT_GT(L.callouts.size(), 4u);
    ASSERT_FALSE(L.notes.empty());
    EXPECT_NE(L.notes[0].find("no room"), std::string::npos) << L.notes[0];
    EXPECT_EQ(checkLayout(L), 0);
}

// The case y-sorting alone gets wrong: a near anchor among far ones at nearly its height. Its
// slot in y order lies above the crowd's, so its steep leader would cross the next one's long
// shallow leader; the exchange uncrosses them.
TEST(CalloutLayout, CrossingLeadersExchangeSlots) {
    AnnotationLayout L = syntheticLayout(800, 400, {200, 0}, {600, 400}, 12);
    std::vector<CalloutTarget> t = {{"Near", {215, 300}}};
    for (int i = 0; i < 5; ++i) t.push_back({"Far" + std::to_string(i), {380, 301.0 + i}});
    // In y order the first two leaders cross:
    const double pitch = 1.2 * 12 + 0.35 * 12;  // about; the crossing does not hinge on it
    EXPECT_TRUE(segmentsCross({194, 300 - 2.5 * pitch}, {215, 300}, {194, 300 - 1.5 * pitch}, {380, 301}));
    layoutCalloutTargets(L, t);
    ASSERT_EQ(L.callouts.size(), t.size());
    EXPECT_EQ(checkLayout(L), 0);
}

namespace {

struct Mri {
    std::shared_ptr<Volume> volume;
    std::shared_ptr<LabelMap> labels;
};

// The Colin27 MRI and the AAL atlas of ../shared/data, once a process.
const Mri& mri() {
    static const Mri m = [] {
        Mri r;
        const std::string dir = test::sharedData("nifti_ch2");
        r.volume = std::make_shared<Volume>(loadVolume(dir + "/ch2.nii.gz"));
        r.labels = std::make_shared<LabelMap>(loadLabelMap(dir + "/aal.nii.gz"));
        return r;
    }();
    return m;
}

// The label the view shows at the figure pixel holding p (top-down), by pickLabel at its centre.
int labelAtPixel(const Scene& s, glm::dvec2 p) {
    const auto hit = pickLabel(*mri().volume, s, *mri().labels, std::floor(p.x) + 0.5, s.height - std::floor(p.y) - 0.5,
                               s.width, s.height);
    return hit ? hit->label : -1;
}

// The MRI from below with every AAL label in its table colour and the head around the brain
// hidden: the brain's underside shows some 30 labels.
Scene inferiorLabelScene(int size) {
    Scene s = test::sceneFor(*mri().volume, size, size);
    s.labels.path = mri().labels->path;
    s.labels.tint = 1;
    LabelStyle none;
    none.name = "(none)";
    none.visible = false;
    s.labels.styles = {none};
    s.camera.setStandardView(StandardView::Inferior, mri().volume->extent(), sceneAxes(s, *mri().volume));
    return s;
}

} // namespace

// `--callouts visible` on the inferior view: every label showing on at least kCalloutMinPixels
// grid pixels gets a callout. Metric: overlapping name boxes (measureText) and crossing leaders,
// threshold 0; every visible label placed (no notes); each leader ends on a pixel that shows its
// label (pickLabel at that pixel's centre), for at least 90% of them (measured: printed).
TEST(Callouts, VisibleOnTheInferiorView) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data (../shared/data/nifti_ch2)";
    const int size = 640;
    Scene s = inferiorLabelScene(size);
    s.annotations.callouts = calloutsFor("visible", *mri().volume, s, *mri().labels);
    ASSERT_GE(s.annotations.callouts.size(), 10u);
    std::vector<std::string> notes;
    placeCalloutAnchors(s, *mri().volume, *mri().labels, size, size, notes);
    EXPECT_TRUE(notes.empty()) << notes[0];
    Renderer& r = test::renderer();
    r.setVolume(mri().volume);
    r.setLabels(mri().labels);
    r.render(s, size, size);
    const Image img = r.readImage();
    r.setLabels(nullptr);
    // The figure's own layout (its text size and content box from the figure), then the callouts.
    AnnotationInputs in;
    in.preview = &img;
    AnnotationLayout L = layoutAnnotations(s, size, size, in);
    layoutCallouts(L, s, *mri().volume);
    ASSERT_FALSE(L.callouts.empty());
    std::printf("names at %.1f px (the layout's text %.1f px)\n", L.callouts[0].label.sizePx, L.textPx);
    EXPECT_EQ(L.callouts.size(), s.annotations.callouts.size());
    for (const auto& n : L.notes) ADD_FAILURE() << n;
    EXPECT_EQ(checkLayout(L), 0);
    int onLabel = 0;
    for (const PlacedCallout& c : L.callouts) {
        const int l = labelAtPixel(s, c.leader.back());
        if (l >= 0 && mri().labels->entries[std::size_t(l)].name == c.name) ++onLabel;
        else std::printf("  %s: its leader ends on %s\n", c.name.c_str(), l >= 0 ? mri().labels->entries[std::size_t(l)].name.c_str() : "nothing");
    }
    std::printf("%zu callouts, %d leaders end on their label\n", L.callouts.size(), onLabel);
    EXPECT_GE(onLabel, int(std::ceil(0.9 * double(L.callouts.size()))));
    ImageWriteOptions wo;
    wo.alpha = true;
    writeFigureSvg(test::outputDir("callouts") + "/inferior.svg", img, L, wo);
}

// The anchors are 3D points kept in the scene: they survive a save and load exactly, and after a
// 5 degree orbit (four directions) each anchor's projected pixel still shows its label for at
// least 85% of the anchors (measured: printed).
TEST(Callouts, AnchorsSurviveSaveLoadAndAnOrbit) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data (../shared/data/nifti_ch2)";
    const int size = 384;
    Scene s = inferiorLabelScene(size);
    s.annotations.callouts = calloutsFor("visible", *mri().volume, s, *mri().labels);
    std::vector<std::string> notes;
    placeCalloutAnchors(s, *mri().volume, *mri().labels, size, size, notes);
    const Scene back = sceneFromJson(sceneToJson(s), "callouts.json");
    ASSERT_EQ(back.annotations.callouts.size(), s.annotations.callouts.size());
    for (std::size_t i = 0; i < s.annotations.callouts.size(); ++i) {
        const Callout &a = s.annotations.callouts[i], &b = back.annotations.callouts[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.value, b.value);
        EXPECT_TRUE(b.anchored);
        EXPECT_LT(glm::length(a.anchor - b.anchor), 1e-6) << a.name;
    }
    int kept = 0, total = 0;
    const glm::dvec2 turns[] = {{5, 0}, {-5, 0}, {0, 5}, {0, -5}};
    for (const glm::dvec2 d : turns) {
        Scene t = back;
        t.camera.orbit(d.x, d.y);
        for (const Callout& c : t.annotations.callouts) {
            const glm::dvec3 p = projectToView(t, *mri().volume, c.anchor, size, size);
            const int l = labelAtPixel(t, {p.x, size - p.y});
            ++total;
            if (l > 0 && mri().labels->entries[std::size_t(l)].value == c.value) ++kept;
        }
    }
    std::printf("after a 5 degree orbit: %d of %d anchors on their label\n", kept, total);
    EXPECT_GE(kept, int(std::ceil(0.85 * total)));
}

// Unknown names are refused naming the label and the closest names; labels that do not show are
// left out with a note.
TEST(Callouts, UnknownAndHiddenLabels) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data (../shared/data/nifti_ch2)";
    Scene s = inferiorLabelScene(128);
    try {
        calloutsFor("Hippocampus_L,Hipocampus_R", *mri().volume, s, *mri().labels);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("'Hipocampus_R'"), std::string::npos) << m;
        EXPECT_NE(m.find("Hippocampus_R"), std::string::npos) << m;
        EXPECT_NE(m.find("aal.nii.gz"), std::string::npos) << m;
    }
    // A label hidden by its style does not show.
    LabelStyle hide;
    hide.name = "Thalamus_L";
    hide.visible = false;
    s.labels.styles.push_back(hide);
    s.annotations.callouts = calloutsFor("Thalamus_L,cerebelum_8_l", *mri().volume, s, *mri().labels);
    ASSERT_EQ(s.annotations.callouts.size(), 2u);
    EXPECT_EQ(s.annotations.callouts[1].name, "Cerebelum_8_L");
    std::vector<std::string> notes;
    placeCalloutAnchors(s, *mri().volume, *mri().labels, 128, 128, notes);
    EXPECT_FALSE(s.annotations.callouts[0].anchored);
    EXPECT_TRUE(s.annotations.callouts[1].anchored);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("Thalamus_L"), std::string::npos) << notes[0];
}

namespace {

int runCommand(const std::string& cmd, std::string* output = nullptr) {
    const test::CliResult r = test::runCommand(cmd);
    if (output) *output = r.err;
    return r.code;
}

struct SvgCallout {
    std::string text;
    glm::dvec2 first{0}, last{0};
    glm::dvec2 textPos{0};
    double size = 0;
};

// The callouts of an SVG figureSvg wrote: each group's <path d="M x y L x y"> and <text>.
std::vector<SvgCallout> svgCallouts(const std::string& svg) {
    std::vector<SvgCallout> out;
    const std::size_t at = svg.find("<g id=\"annotations\">");
    if (at == std::string::npos) return out;
    const std::string rest = svg.substr(at);
    const std::regex group(R"re(<g id="callout-\d+" class="callout">\s*<path d="M ([-\d.]+) ([-\d.]+) L ([-\d.]+) ([-\d.]+)"[^>]*/>\s*<circle[^>]*/>\s*<text x="([-\d.]+)" y="([-\d.]+)" font-family="DejaVu Sans" font-size="([-\d.]+)"[^>]*>([^<]*)</text>)re");
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), group); it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        out.push_back({m[8], {std::stod(m[1]), std::stod(m[2])}, {std::stod(m[3]), std::stod(m[4])},
                       {std::stod(m[5]), std::stod(m[6])}, std::stod(m[7])});
    }
    return out;
}

} // namespace

// The issue's figure from the command line: halo-render --callouts Hippocampus_L,Hippocampus_R
// --svg. The SVG renders with rsvg-convert (exit 0, a PNG of the figure's size), holds the two
// names as <text>, and each leader ends on a pixel that shows its label (pickLabel with the
// scene the run saved, independent of how the anchor was chosen). Against the flat PNG the
// rendered SVG differs only where text is set (two renderers' glyphs): outside the names' boxes
// (grown by 2 px) the largest channel difference is at most 0.1 (the leaders and dots, drawn by
// two rasterisers) and the mean at most 1/255.
TEST(Callouts, HippocampusSvgFromTheCli) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data (../shared/data/nifti_ch2)";
    ASSERT_EQ(runCommand("command -v rsvg-convert"), 0) << "rsvg-convert is missing: apt-get install librsvg2-bin";
    const std::string dir = test::outputDir("callouts_cli"), data = test::sharedData("nifti_ch2");
    std::string log;
    const int rc = runCommand(std::string(HALO_RENDER_EXE) + " --volume " + data + "/ch2.nii.gz --labels " + data +
                                  "/aal.nii.gz --preset hippocampus-halo --callouts Hippocampus_L,Hippocampus_R --size 384x384 --svg " +
                                  dir + "/f.svg --out " + dir + "/f.png --save-scene " + dir + "/f.json --quiet", &log);
    ASSERT_EQ(rc, 0) << log;
    ASSERT_EQ(runCommand("rsvg-convert " + dir + "/f.svg -o " + dir + "/f-svg.png", &log), 0) << log;
    const Image svgPng = readImage(dir + "/f-svg.png"), flat = readImage(dir + "/f.png");
    EXPECT_EQ(svgPng.width, 384);
    EXPECT_EQ(svgPng.height, 384);
    const std::vector<SvgCallout> cs = svgCallouts(readTextFile(dir + "/f.svg"));
    ASSERT_EQ(cs.size(), 2u);
    std::vector<std::string> names{cs[0].text, cs[1].text};
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"Hippocampus_L", "Hippocampus_R"}));
    const Scene s = readSceneFile(dir + "/f.json");
    for (const SvgCallout& c : cs) {
        const int l = labelAtPixel(s, c.last);
        ASSERT_GT(l, 0) << c.text << " at " << c.last.x << ", " << c.last.y;
        EXPECT_EQ(mri().labels->entries[std::size_t(l)].name, c.text);
    }
    ASSERT_EQ(svgPng.width, flat.width);
    ASSERT_EQ(svgPng.height, flat.height);
    std::vector<TextExtent> extents;
    for (const SvgCallout& c : cs) extents.push_back(measureText(c.text, c.size));
    double largest = 0, sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < flat.height; ++y)
        for (int x = 0; x < flat.width; ++x) {
            const double top = flat.height - 1 - y;
            bool inText = false;
            for (std::size_t i = 0; i < cs.size(); ++i) {
                const SvgCallout& c = cs[i];
                const TextExtent& e = extents[i];
                if (x + 1 >= c.textPos.x - 2 && x <= c.textPos.x + e.width + 2 && top + 1 >= c.textPos.y - e.ascent - 2 &&
                    top <= c.textPos.y + e.descent + 2)
                    inText = true;
            }
            if (inText) continue;
            for (int k = 0; k < 3; ++k) {
                const double d = std::fabs(double(flat.at(x, y)[k]) - svgPng.at(x, y)[k]);
                largest = std::max(largest, d);
                sum += d;
                ++n;
            }
        }
    std::printf("SVG against the PNG outside the names: largest %.3f, mean %.2e\n", largest, sum / double(n));
    EXPECT_LE(largest, 0.1);
    EXPECT_LE(sum / double(n), 1.0 / 255);
}

// halo-render's checks: --callouts without labels and a bad --svg are usage errors (2), an
// unknown label name an input error (3) that suggests the closest names.
TEST(Callouts, CliErrors) {
    const std::string dir = test::outputDir("callouts_cli_errors"), exe = HALO_RENDER_EXE;
    std::string log;
    EXPECT_EQ(runCommand(exe + " --callouts Hippocampus_L --out " + dir + "/a.png", &log), 2) << log;
    EXPECT_NE(log.find("--callouts needs labels"), std::string::npos) << log;
    writeSceneFile(dir + "/demo.json", builtinScene("demo"));
    EXPECT_EQ(runCommand(exe + " --scene " + dir + "/demo.json --callouts visible --size 32x32 --out " + dir + "/a.png", &log), 2) << log;
    EXPECT_NE(log.find("has no label map"), std::string::npos) << log;
    EXPECT_EQ(runCommand(exe + " --svg " + dir + "/a.png --out " + dir + "/a.png", &log), 2) << log;
    EXPECT_NE(log.find("is not an .svg file"), std::string::npos) << log;
    EXPECT_EQ(runCommand(exe + " --svg " + dir + "/a.svg --layers --out " + dir + "/a.tif", &log), 2) << log;
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data (../shared/data/nifti_ch2)";
    const std::string data = test::sharedData("nifti_ch2");
    EXPECT_EQ(runCommand(exe + " --volume " + data + "/ch2.nii.gz --labels " + data + "/aal.nii.gz --callouts Hipocampus_L --out " +
                             dir + "/a.png", &log), 3) << log;
    EXPECT_NE(log.find("'Hipocampus_L' is not a label of the map; the closest names: Hippocampus_L"), std::string::npos) << log;
}

// Names are XML-escaped, and the SVG of any figure renders at its size (rsvg-convert, exit 0).
TEST(FigureSvg, EscapesNamesAndRendersAtItsSize) {
    ASSERT_EQ(runCommand("command -v rsvg-convert"), 0) << "rsvg-convert is missing: apt-get install librsvg2-bin";
    Image img(300, 80);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            float* p = img.at(x, y);
            p[0] = float(x) / img.width, p[1] = float(y) / img.height, p[2] = 0.5f, p[3] = 1;
        }
    AnnotationLayout L = syntheticLayout(300, 80, {150, 10}, {290, 70}, 10);
    layoutCalloutTargets(L, {{"A&B <x> \"q\" 'r'", {200, 40}}});
    ASSERT_EQ(L.callouts.size(), 1u);
    const std::string path = test::outputDir("figure_svg") + "/escape.svg";
    writeFigureSvg(path, img, L);
    const std::string svg = readTextFile(path);
    EXPECT_NE(svg.find(">A&amp;B &lt;x&gt; &quot;q&quot; &apos;r&apos;</text>"), std::string::npos);
    std::string log;
    ASSERT_EQ(runCommand("rsvg-convert " + path + " -o " + path + ".png", &log), 0) << log;
    const Image back = readImage(path + ".png");
    EXPECT_EQ(back.width, 300);
    EXPECT_EQ(back.height, 80);
    // The embedded figure comes back: a pixel far from the callout keeps its colour (within 2/255).
    EXPECT_NEAR(back.at(2, 2)[0], img.at(2, 2)[0], 2.0 / 255);
    EXPECT_NEAR(back.at(2, 2)[1], img.at(2, 2)[1], 2.0 / 255);
}

// Letters at the sides' middles narrow the room beside the content: the names are set smaller
// to stay beside it, not placed over it (the inferior view of the MRI at 85 mm put
// "Hippocampus_R" over the brain's edge, the column having moved inwards past the "R").
TEST(CalloutLayout, LettersAtTheSidesKeepNamesBesideTheContent) {
    AnnotationLayout L = syntheticLayout(1000, 1000, {290, 240}, {715, 770}, 31);
    L.margin = 25;
    const double px = 34.5;
    for (const auto& [text, x] : {std::pair{"R", 25.0}, std::pair{"L", 955.0}}) {
        PlacedText t;
        t.text = text;
        t.pos = {x, 515};
        t.sizePx = px;
        t.bold = true;
        t.extent = measureText(text, px, true);
        L.letters.push_back(t);
    }
    layoutCalloutTargets(L, {{"Hippocampus_R", {415, 530}}, {"Hippocampus_L", {590, 525}}});
    ASSERT_EQ(L.callouts.size(), 2u);
    for (const PlacedCallout& c : L.callouts) {
        const glm::dvec2 lo = c.label.boxLo(), hi = c.label.boxHi();
        EXPECT_TRUE(hi.x <= L.contentLo.x || lo.x >= L.contentHi.x) << c.name << " over the content: " << lo.x << ".." << hi.x;
        for (const PlacedText& t : L.letters)
            EXPECT_TRUE(hi.x <= t.boxLo().x || lo.x >= t.boxHi().x) << c.name << " over the letter " << t.text;
    }
    EXPECT_EQ(checkLayout(L), 0);
}
