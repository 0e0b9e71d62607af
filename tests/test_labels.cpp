// Label maps: label influence h_l and label styles, GL against the CPU reference (RMSE over RGBA
// at most 1/255, largest channel difference at most 0.05, the halo suite's bounds), and the
// halo on the AAL atlas's hippocampi lying around them and nowhere else.
#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>

using namespace halo;

namespace {

constexpr double kMaxRmse = 1.0 / 255.0;
constexpr double kMaxAbs = 0.05;


HaloParams glow(HaloType type, glm::dvec3 rgb) {
    HaloParams h;
    h.name = type == HaloType::Emissive ? "glow" : "shadow";
    h.type = type;
    h.profile = ColorRamp({{0.0, {rgb, 0}}, {1.0, {rgb, 1}}});
    h.gradientScale = 4;
    h.spread = 0.9;
    return h;
}

struct LabelCase {
    std::string name;
    std::function<void(Scene&)> setup;
    bool perspective = false;
};

class LabelGlVsCpu : public ::testing::TestWithParam<LabelCase> {};

TEST_P(LabelGlVsCpu, MatchesReference) {
    static auto v = std::make_shared<Volume>(makeDemoVolume(48));
    static auto labels = test::ballAndTopLabels(*v);
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    r.setLabels(labels);
    const LabelCase& c = GetParam();
    Scene s = test::sceneFor(*v, 64, 56);
    s.camera.orbit(30, 20);
    s.camera.projection = c.perspective ? Projection::Perspective : Projection::Orthographic;
    s.camera.fitTight(v->extent(), 64.0 / 56.0);
    s.haloSettings.spreadingPasses = 3;
    s.labels.path = labels->path;
    c.setup(s);
    r.render(s, s.width, s.height);
    const Image gl = r.readImage();
    CpuRenderOptions o;
    o.labels = labels.get();
    const Image cpu = renderCpuReference(*v, s, s.width, s.height, o);
    const ImageDifference d = compareImages(gl, cpu);
    std::printf("[metric] labels_%s rmse=%.6f max=%.5f\n", c.name.c_str(), d.rmse, d.maxAbs);
    if (d.rmse > kMaxRmse || d.maxAbs > kMaxAbs) {
        const std::string dir = test::outputDir("labels_" + c.name);
        writeImage(dir + "/gl.png", gl, {8, true, ""});
        writeImage(dir + "/cpu.png", cpu, {8, true, ""});
    }
    EXPECT_LE(d.rmse, kMaxRmse) << c.name;
    EXPECT_LE(d.maxAbs, kMaxAbs) << c.name;
    // The labels change the picture: without the map the same scene renders differently.
    r.setLabels(nullptr);
    r.render(s, s.width, s.height);
    EXPECT_GT(compareImages(gl, r.readImage()).maxAbs, 0.05) << c.name << ": the labels have no effect";
    r.setLabels(labels);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LabelGlVsCpu, ::testing::Values(
    LabelCase{"emissive_on_ball", [](Scene& s) {
        HaloParams h = glow(HaloType::Emissive, {1, 0.6, 0});
        h.labelInfluence = {true, {{"Ball", -1, 1.0}}};
        s.halos = {h};
    }},
    LabelCase{"occlusive_by_value_with_weight", [](Scene& s) {
        HaloParams h = glow(HaloType::Occlusive, {0, 0, 0});
        h.labelInfluence = {true, {{"", 9, 0.5}, {"", 3, 1.0}}};
        s.halos = {h};
    }, true},
    LabelCase{"styles_hidden_recoloured_tinted", [](Scene& s) {
        s.labels.tint = 0.6;
        s.labels.styles = {{.name = "Top", .visible = false},
                           {.value = 3, .opacity = 0.5, .recolor = true, .color = {0.1, 0.9, 0.3}},
                           {.name = "*", .solid = 0.4}};
    }},
    // Surface sub-samples (test_surface_subsamples.cpp) read the labels like a slice sample.
    LabelCase{"surface_subsamples_with_styles", [](Scene& s) {
        s.halos = {glow(HaloType::Occlusive, {0, 0, 0})};
        s.render.surfaceSubsamples = 3;
        s.labels.styles = {{.value = 3, .recolor = true, .color = {0.9, 0.3, 0.2}}, {.name = "Ball", .solid = 0.8}};
    }},
    LabelCase{"two_halos_one_limited_with_substeps", [](Scene& s) {
        HaloParams a = glow(HaloType::Emissive, {0, 0.5, 1});
        HaloParams b = glow(HaloType::Occlusive, {0, 0, 0});
        b.labelInfluence = {true, {{"ball", -1, 1.0}}};  // names match ignoring case
        s.halos = {a, b};
        s.render.seedSubsteps = 3;
        s.labels.styles = {{.name = "(none)", .opacity = 0.3}, {.name = "Ball", .solid = 0.8}};
    }, true},
    // Label influence in the second and third groups of four (channels 5 and 9; the label
    // tables hold a row of h_l a group).
    LabelCase{"limited_halos_in_later_groups", [](Scene& s) {
        HaloParams a = glow(HaloType::Emissive, {0, 0.5, 1});
        HaloParams off = a;
        off.enabled = false;
        HaloParams b = glow(HaloType::Occlusive, {0, 0, 0});
        b.labelInfluence = {true, {{"ball", -1, 1.0}}};
        HaloParams c = glow(HaloType::Emissive, {1, 0.3, 0});
        c.labelInfluence = {true, {{"Ball", -1, 0.7}}};
        s.halos = {a, off, off, off, off, b, off, off, off, c};
    }, true}),
    [](const auto& info) { return info.param.name; });

TEST(Labels, PlanLeavesOutWhatTheSceneDoesNotUse) {
    const Volume v = makeDemoVolume(24);
    const auto labels = test::ballAndTopLabels(v);
    Scene s = test::sceneFor(v, 32, 32);
    s.labels.path = labels->path;
    HaloParams h = glow(HaloType::Emissive, {1, 1, 1});
    s.halos = {h};
    FramePlan p = makeFramePlan(s, v, 32, 32, -1, {}, labels.get());
    EXPECT_FALSE(p.usesLabels());
    EXPECT_TRUE(p.labelTable.empty());
    // A halo limited to labels seeds nowhere without a map, or when none of its labels is there.
    s.halos[0].labelInfluence = {true, {{"Ball", -1, 1.0}}};
    EXPECT_FALSE(makeFramePlan(s, v, 32, 32).anyHalo());
    s.halos[0].labelInfluence = {true, {{"Nowhere", 77, 1.0}}};
    EXPECT_FALSE(makeFramePlan(s, v, 32, 32, -1, {}, labels.get()).anyHalo());
    const auto warnings = labelWarnings(s, labels.get());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("Nowhere"), std::string::npos) << warnings[0];
    s.halos[0].labelInfluence = {true, {{"Nowhere", 9, 0.25}}};  // the name fails, the value holds
    p = makeFramePlan(s, v, 32, 32, -1, {}, labels.get());
    EXPECT_EQ(p.labelMask, 1);
    EXPECT_FALSE(p.labelDisplay);
    EXPECT_DOUBLE_EQ(p.labelTable[kLabelRowHalo * p.labelCount + 2].x, 0.25);
    EXPECT_DOUBLE_EQ(p.labelTable[kLabelRowHalo * p.labelCount + 1].x, 0.0);
}

// The figure the issue asks for: AAL's left and right hippocampus carry a halo, the rest of the
// brain none. Metric: of the halo's contribution (|with - without halo| summed over RGB), at
// least 97% lies within the hippocampi's screen footprint grown by the halo's reach, and the
// halo shows (its largest change > 0.2).
TEST(Labels, HippocampusHaloLiesAroundTheHippocampi) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data";
    const std::string dir = test::sharedData("nifti_ch2");
    VolumeInfo info;
    auto v = std::make_shared<Volume>(loadVolume(dir + "/ch2.nii.gz", {}, &info));
    auto labels = std::make_shared<LabelMap>(loadLabelMap(dir + "/aal.nii.gz"));
    checkLabelGrid(*labels, *v);
    ASSERT_GE(labels->indexOfName("Hippocampus_L"), 1);
    const int size = 192;
    Scene s = test::sceneFor(*v, size, size);
    s.labels.path = labels->path;
    s.camera.setStandardView(StandardView::Inferior, v->extent());
    test::applyTemplate(s, "hippocampus-halo");
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.setLabels(labels);
    r.render(s, size, size);
    const Image with = r.readImage();
    Scene plain = s;
    plain.halos.clear();
    r.render(plain, size, size);
    const Image without = r.readImage();
    r.setLabels(nullptr);
    writeImage(test::outputDir("labels_hippocampus") + "/with.png", with, {8, true, ""});

    // The hippocampi's footprint: every voxel of either label projected into the image.
    const FramePlan plan = makeFramePlan(s, *v, size, size);
    const FrameSetup& fs = plan.setup;
    std::vector<char> foot(std::size_t(size) * size, 0);
    const int hl = labels->indexOfName("Hippocampus_L"), hr = labels->indexOfName("Hippocampus_R");
    const glm::dvec3 dims(v->dims());
    for (int k = 0; k < v->dims().z; ++k)
        for (int j = 0; j < v->dims().y; ++j)
            for (int i = 0; i < v->dims().x; ++i) {
                const int l = labels->at(i, j, k);
                if (l != hl && l != hr) continue;
                const glm::dvec3 world = fs.axes * (((glm::dvec3(i, j, k) + 0.5) / dims - 0.5) * fs.extent);
                const glm::dvec3 eye(fs.view * glm::dvec4(world, 1));
                double x, y;
                if (fs.perspective) {
                    x = (eye.x / (-eye.z * fs.tanHalfFovY * fs.aspect) * 0.5 + 0.5) * size;
                    y = (eye.y / (-eye.z * fs.tanHalfFovY) * 0.5 + 0.5) * size;
                } else {
                    x = (eye.x / (fs.orthoHalfHeight * fs.aspect) * 0.5 + 0.5) * size;
                    y = (eye.y / fs.orthoHalfHeight * 0.5 + 0.5) * size;
                }
                const int px = int(x), py = int(y);
                if (px >= 0 && py >= 0 && px < size && py < size) foot[std::size_t(py) * size + px] = 1;
            }
    const int reach = int(std::ceil((1 << plan.field.passes) * plan.field.scale())) + 2;
    std::vector<char> grown(foot.size(), 0);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!foot[std::size_t(y) * size + x]) continue;
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < size && yy < size && dx * dx + dy * dy <= reach * reach)
                        grown[std::size_t(yy) * size + xx] = 1;
                }
        }
    double inside = 0, total = 0, peak = 0;
    std::size_t footPixels = 0;
    for (std::size_t p = 0; p < foot.size(); ++p) {
        double d = 0;
        for (int c = 0; c < 3; ++c) d += std::fabs(with.pixels[p * 4 + c] - without.pixels[p * 4 + c]);
        total += d;
        if (grown[p]) inside += d;
        peak = std::max(peak, d / 3);
        footPixels += foot[p];
    }
    std::printf("[metric] hippocampus footprint=%zu px reach=%d px halo inside=%.4f of %.2f peak=%.3f\n", footPixels,
                reach, total > 0 ? inside / total : 0.0, total, peak);
    ASSERT_GT(footPixels, 50u) << "the view does not see the hippocampi";
    EXPECT_GT(peak, 0.2) << "no halo around the hippocampi";
    EXPECT_GE(inside, 0.97 * total) << "the halo shows away from the hippocampi";
}

} // namespace

// ---- label files --------------------------------------------------------------------------

namespace {

namespace fs = std::filesystem;

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("halo_labels_" + std::to_string(::getpid()) + "_" +
                                            std::to_string(std::rand()));
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string file(const std::string& name, const std::string& bytes) const {
        const fs::path p = path / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p.string();
    }
};

// A 4x3x2 NRRD label map with the given header lines and raw samples.
std::string nrrd(const std::string& type, const std::string& extra, const std::string& data,
                 const std::string& spacing = "1 1 1") {
    return "NRRD0004\ntype: " + type + "\ndimension: 3\nsizes: 4 3 2\nspacings: " + spacing +
           "\nencoding: raw\nendian: little\n" + extra + "\n" + data;
}

std::string bytesOf(std::initializer_list<int> v) {
    std::string s;
    for (int x : v) s.push_back(char(x));
    return s;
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

} // namespace

TEST(LabelFiles, SegNrrdNamesAndColoursAndTableFormats) {
    TempDir t;
    const std::string data = bytesOf({0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 5, 5, 0, 0, 0, 0, 5, 5, 5, 5, 0, 0, 0, 0});
    const std::string seg = t.file("case.seg.nrrd", nrrd("uint8",
        "Segment0_Name:=Tumour\nSegment0_Color:=1 0 0\nSegment0_LabelValue:=1\nSegment0_Layer:=0\n"
        "Segment1_Name:=Nerve\nSegment1_Color:=0 0.5 1\nSegment1_LabelValue:=5\n", data));
    const LabelMap m = loadLabelMap(seg);
    ASSERT_EQ(m.entries.size(), 3u);
    EXPECT_EQ(m.entries[1].value, 1);
    EXPECT_EQ(m.entries[1].name, "Tumour");
    EXPECT_EQ(m.entries[2].name, "Nerve");
    EXPECT_NEAR(m.entries[2].color.b, 1.0, 1e-9);
    EXPECT_EQ(m.voxelCounts[2], 6u);
    EXPECT_EQ(m.at(2, 2, 0), 2);
    EXPECT_EQ(m.indexOfName("nerve"), 2);

    // A plain label map with an ITK-SNAP description, a FreeSurfer table and a name list.
    const std::string map = t.file("plain.nrrd", nrrd("uint16", "", std::string(48, '\0')));
    const std::string itk = t.file("snap.txt", "# ITK-SNAP Label Description File\n"
                                               "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                                               "    7   255  128    0        1  1  1    \"Left hippocampus\"\n");
    const std::string fsl = t.file("fs.ctbl", "#$Id$\n0 Unknown 0 0 0 0\n17 Left-Hippocampus 220 216 20 0\n");
    const std::string names = t.file("names.txt", "1 Precentral_L 2001\n2 Precentral_R 2002\n");
    const auto a = readLabelTable(itk);
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[1].name, "Left hippocampus");
    EXPECT_NEAR(a[1].color.g, 128 / 255.0, 1e-9);
    const auto b = readLabelTable(fsl);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b[1].value, 17);
    EXPECT_NEAR(b[1].color.r, 220 / 255.0, 1e-9);
    const auto c = readLabelTable(names);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[1].name, "Precentral_R");
    EXPECT_LT(c[1].color.r, 0);  // no colour in a name list
    (void)map;
}

TEST(LabelFiles, AalTablesBesideTheAtlas) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "no shared data";
    const LabelMap m = loadLabelMap(test::sharedData("nifti_ch2/aal.nii.gz"));
    EXPECT_EQ(m.entries.size(), 117u);
    EXPECT_EQ(m.entries[37].name, "Hippocampus_L");
    EXPECT_EQ(m.entries[38].name, "Hippocampus_R");
    EXPECT_EQ(m.notes.size(), 2u);  // the .txt names and the .lut colours
    const auto lut = readLabelTable(test::sharedData("nifti_ch2/aal.nii.lut"));
    ASSERT_EQ(lut.size(), 256u);
    EXPECT_EQ(m.entries[37].color, lut[37].color);
}

TEST(LabelFiles, BadLabelMapsAndTablesAreRefusedWithTheFileAndTheProblem) {
    TempDir t;
    auto err = [&](const std::string& path, const std::string& what) {
        const std::string msg = expectInputError([&] { loadLabelMap(path); });
        EXPECT_NE(msg.find(path), std::string::npos) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << msg;
    };
    err(t.file("trunc.nrrd", nrrd("uint8", "", std::string(10, '\1'))), "");
    std::string floats;
    for (int i = 0; i < 24; ++i) {
        const float f = i == 5 ? 2.5f : 1.0f;
        floats.append(reinterpret_cast<const char*>(&f), 4);
    }
    err(t.file("frac.nrrd", nrrd("float", "", floats)), "holds 2.5");
    std::string shorts;
    for (int i = 0; i < 24; ++i) {
        const std::int16_t v = i == 3 ? -4 : 2;
        shorts.append(reinterpret_cast<const char*>(&v), 2);
    }
    err(t.file("neg.nrrd", nrrd("short", "", shorts)), "holds -4");
    err(t.file("layers.seg.nrrd", nrrd("uint8", "Segment0_Layer:=1\n", std::string(24, '\0'))), "layers");
    auto tableErr = [&](const std::string& name, const std::string& text, const std::string& what) {
        const std::string p = t.file(name, text);
        const std::string msg = expectInputError([&] { readLabelTable(p); });
        EXPECT_NE(msg.find(p), std::string::npos) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << msg;
    };
    tableErr("bad1.txt", "1 A\nx B\n", ":2: 'x' is not a label value");
    tableErr("bad2.txt", "1 A\n1 B\n", "listed twice");
    tableErr("bad3.txt", "3 \"unterminated 1 2 3\n", "closing quote");
    tableErr("bad4.txt", "4 Name 300 0 0 0\n", "'300' is not a colour component");
    tableErr("bad5.txt", "4 a b c\n", "expected 'value name [code]'");
    tableErr("bad6.txt", "# only a comment\n", "holds no labels");
    tableErr("bad.lut", std::string(700, '\0'), "not an MRIcron colour table");
    // A good map with a bad table named for it fails as a whole.
    const std::string good = t.file("good.nrrd", nrrd("uint8", "", std::string(24, '\1')));
    const std::string bad = t.file("good.nrrd.txt", "1 A\n1 B\n");
    const std::string msg = expectInputError([&] { loadLabelMap(good); });
    EXPECT_NE(msg.find(bad), std::string::npos) << msg;
}

TEST(LabelFiles, AGridThatIsNotTheScansIsRefused) {
    TempDir t;
    const std::string p = t.file("labels.nrrd", nrrd("uint8", "", std::string(24, '\1')));
    const LabelMap m = loadLabelMap(p);
    Volume scan({4, 3, 2}, VoxelType::UInt8);
    EXPECT_NO_THROW(checkLabelGrid(m, scan));
    Volume other({4, 3, 3}, VoxelType::UInt8);
    EXPECT_NE(expectInputError([&] { checkLabelGrid(m, other); }).find("voxels"), std::string::npos);
    scan.setSpacing({1, 1, 2});
    EXPECT_NE(expectInputError([&] { checkLabelGrid(m, scan); }).find("spacing"), std::string::npos);
    scan.setSpacing({1, 1, 1});
    scan.setDirection(glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)));
    EXPECT_NE(expectInputError([&] { checkLabelGrid(m, scan); }).find("direction"), std::string::npos);
    scan.setDirection(glm::dmat3(1.0));
    scan.origin = {0, 0, 5};
    EXPECT_NE(expectInputError([&] { checkLabelGrid(m, scan); }).find("origin"), std::string::npos);
    EXPECT_NE(expectInputError([&] { conformLabelGrid(m, scan); }).find("origin"), std::string::npos);
}

// A map stored with its i axis flipped and j, k swapped (the same points in space) is reindexed
// exactly onto the scan's grid.
TEST(LabelFiles, AFlippedAndPermutedGridIsReindexedExactly) {
    Volume scan({4, 3, 2}, VoxelType::UInt8, {1, 2, 3});
    scan.origin = {10, 20, 30};
    LabelMap m;
    m.path = "flipped";
    m.dims = {4, 2, 3};  // label axes: -x, z, y
    m.spacing = {1, 3, 2};
    m.direction = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0));
    m.origin = scan.origin + glm::dvec3(3 * 1, 0, 0);  // label voxel 0 is scan voxel i = 3
    m.entries = {{0, "(none)", {}}, {1, "A", {}}};
    m.voxels.assign(24, 0);
    m.voxels[m.index(0, 1, 2)] = 1;  // x = 3, z index 1, y index 2
    const LabelMap c = conformLabelGrid(m, scan);
    EXPECT_EQ(c.dims, scan.dims());
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) EXPECT_EQ(c.at(i, j, k), (i == 3 && j == 2 && k == 1) ? 1 : 0) << i << j << k;
    EXPECT_NO_THROW(checkLabelGrid(c, scan));
}

TEST(LabelFiles, ScenesAndPresetsKeepLabelsAndInfluences) {
    Scene s = defaultScene(makeDemoVolume(16));
    s.labels.path = "/data/case/labels.nii.gz";
    s.labels.tables = {"/data/case/labels.txt"};
    s.labels.tint = 0.3;
    s.labels.styles = {{.name = "*", .opacity = 0.1},
                       {.name = "Tumour", .value = 4, .solid = 0.8, .recolor = true, .color = {1, 0, 0}},
                       {.value = 9, .visible = false}};
    HaloParams h;
    h.labelInfluence = {true, {{"Tumour", -1, 1.0}, {"", 12, 0.5}}};
    s.halos = {h};
    const Scene back = sceneFromJson(sceneToJson(s), "roundtrip");
    EXPECT_EQ(back.labels, s.labels);
    EXPECT_EQ(back.halos[0].labelInfluence, s.halos[0].labelInfluence);
    // Relative to the scene file's folder.
    const std::string rel = sceneToJson(s, "/data");
    EXPECT_NE(rel.find("\"case/labels.nii.gz\""), std::string::npos);
    EXPECT_EQ(sceneFromJson(rel, "rel", "/data").labels.path, s.labels.path);
    // Bad fields name their JSON path.
    std::string bad = sceneToJson(s);
    bad.replace(bad.find("\"weight\": 0.5"), 13, "\"weight\": 2");
    EXPECT_NE(expectInputError([&] { sceneFromJson(bad, "bad.json"); }).find("labelInfluence.labels[1].weight"),
              std::string::npos);
    // The preset names its labels and keeps its styles (no files).
    const HaloPreset p = builtinPreset("hippocampus-halo");
    ASSERT_TRUE(p.hasLabelStyles);
    EXPECT_EQ(p.halos[0].labelInfluence.labels[0].name, "Hippocampus_L");
    EXPECT_TRUE(p.labelStyles.path.empty());
    Scene withPreset = s;
    applyPreset(withPreset, p);
    EXPECT_EQ(withPreset.labels.path, s.labels.path);
    EXPECT_EQ(withPreset.labels.styles, p.labelStyles.styles);
}
