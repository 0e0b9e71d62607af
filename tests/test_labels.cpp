// Label maps: label influence h_l and label styles, GL against the CPU reference (RMSE over RGBA
// at most 1/255, largest channel difference at most 0.05, the halo suite's bounds), and the
// halo on the AAL atlas's hippocampi lying around them and nowhere else.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/LabelMap.h"
#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace halo;

namespace {

constexpr double kMaxRmse = 1.0 / 255.0;
constexpr double kMaxAbs = 0.05;

// Labels on the demo's grid: 3 in a ball left of centre, 9 in the top third outside it, 0 else.
std::shared_ptr<LabelMap> geometricLabels(const Volume& v) {
    auto m = std::make_shared<LabelMap>();
    m->dims = v.dims();
    m->path = "synthetic";
    m->entries = {{0, "(none)", {0, 0, 0}}, {3, "Ball", {1, 0.8, 0}}, {9, "Top", {0.2, 0.4, 1}}};
    m->voxelCounts = {0, 0, 0};
    m->voxels.resize(std::size_t(m->dims.x) * m->dims.y * m->dims.z);
    const glm::dvec3 d(m->dims);
    for (int k = 0; k < m->dims.z; ++k)
        for (int j = 0; j < m->dims.y; ++j)
            for (int i = 0; i < m->dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / d;
                int l = 0;
                if (glm::length(p - glm::dvec3(0.36, 0.5, 0.5)) < 0.22) l = 1;
                else if (p.z > 0.66) l = 2;
                m->voxels[m->index(i, j, k)] = std::uint16_t(l);
                ++m->voxelCounts[std::size_t(l)];
            }
    return m;
}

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
    static auto labels = geometricLabels(*v);
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    r.setLabels(labels);
    const LabelCase& c = GetParam();
    Scene s = test::sceneFor(*v, 64, 56);
    s.camera.orbit(30, 20);
    s.camera.projection = c.perspective ? Projection::Perspective : Projection::Orthographic;
    s.camera.fitTight(v->extent(), 64.0 / 56.0);
    s.haloSettings.spreadingPasses = 3;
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
    LabelCase{"two_halos_one_limited_with_substeps", [](Scene& s) {
        HaloParams a = glow(HaloType::Emissive, {0, 0.5, 1});
        HaloParams b = glow(HaloType::Occlusive, {0, 0, 0});
        b.labelInfluence = {true, {{"ball", -1, 1.0}}};  // names match ignoring case
        s.halos = {a, b};
        s.render.seedSubsteps = 3;
        s.labels.styles = {{.name = "(none)", .opacity = 0.3}, {.name = "Ball", .solid = 0.8}};
    }, true}),
    [](const auto& info) { return info.param.name; });

TEST(Labels, PlanLeavesOutWhatTheSceneDoesNotUse) {
    const Volume v = makeDemoVolume(24);
    const auto labels = geometricLabels(v);
    Scene s = test::sceneFor(v, 32, 32);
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
