// Partitioned volumes (VolumeTextures.h, VolumePartition; shaders/bricks.glsl): a volume past the
// GL's 3D texture size on an axis, or past the memory budget of one texture, is held as several
// textures along one axis that every pass reads across. Forced with a small limit
// (Renderer::setTextureLimits), the GL frame must equal the same frame from one texture of each
// kind: no halos, halos (seeds, gradients), cubic slices, a label map with styles, the solid
// labels' field and label-limited halos, a colour volume, the demo and the CT head. Metric: the
// largest difference of a channel between the two images, at most kMaxAbs = 0.01/255, and RMSE at
// most 0.001/255. Not bit-identical: a trilinear read in a brick takes its weights from a
// coordinate computed in float for another texture size, so a weight may differ in its last
// bits (measured on llvmpipe: at most 0.0003/255); a seam, a brick read at the wrong offset or a
// missing shared or ghost voxel changes pixels by more than 1/255.
// The partitioned frame is also within the GL-vs-CPU bounds of test_gl_vs_cpu against the CPU
// reference (which needs no change) for the demo with halos.
#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/LabelMap.h"
#include "halo/SceneIO.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>

using namespace halo;

namespace {

constexpr double kMaxAbs = 0.01 / 255.0;
constexpr double kMaxRmse = 0.001 / 255.0;

struct Limits {
    int maxSize = 0, budgetMiB = 0;
};

struct Result {
    Image whole, split;
    FrameStats stats;
    int bricks = 0;
};

// Renders `s` from one texture of each kind, then with the volume (and labels) uploaded again
// under `limits`; the limits are lifted again after.
Result renderBoth(const std::shared_ptr<Volume>& v, const std::shared_ptr<LabelMap>& labels, const Scene& s, Limits limits) {
    Renderer& r = test::renderer();
    Result out;
    r.setTextureLimits(0, 0);
    r.setVolume(v);
    r.setLabels(labels);
    EXPECT_EQ(r.volumeBricks(), 1);
    r.render(s, s.width, s.height);
    out.whole = r.readImage();
    r.setTextureLimits(limits.maxSize, limits.budgetMiB);
    r.setVolume(v);
    r.setLabels(labels);
    out.bricks = r.volumeBricks();
    out.stats = r.render(s, s.width, s.height);
    out.split = r.readImage();
    r.setTextureLimits(0, 0);
    r.setLabels(nullptr);
    return out;
}

void expectSame(const Result& res, const std::string& name, int bricks) {
    const ImageDifference d = compareImages(res.whole, res.split);
    std::printf("[metric] partition_%s bricks=%d rmse=%.3g/255 max=%.3g/255\n", name.c_str(), res.bricks, d.rmse * 255,
                d.maxAbs * 255);
    EXPECT_EQ(res.bricks, bricks) << name;
    // Not an empty frame: the volume covers at least a tenth of it.
    std::size_t covered = 0;
    for (std::size_t i = 3; i < res.split.pixels.size(); i += 4) covered += res.split.pixels[i] > 0.1f ? 1 : 0;
    EXPECT_GT(double(covered), 0.1 * res.split.width * res.split.height) << name << ": an empty frame";
    const auto& f = res.stats.features;
    EXPECT_NE(std::find(f.begin(), f.end(), "VOLUME_BRICKS " + std::to_string(bricks)), f.end())
        << name << ": the slab program does not read bricks";
    if (d.maxAbs > kMaxAbs || d.rmse > kMaxRmse) {
        const std::string dir = test::outputDir("partition_" + name);
        writeImage(dir + "/whole.png", res.whole, {.bits = 8, .alpha = true});
        writeImage(dir + "/split.png", res.split, {.bits = 8, .alpha = true});
        writeImage(dir + "/diff.png", differenceImage(res.whole, res.split, 50.0f), {.bits = 8, .alpha = true});
    }
    EXPECT_LE(d.maxAbs, kMaxAbs) << name << " at " << d.maxX << "," << d.maxY;
    EXPECT_LE(d.rmse, kMaxRmse) << name;
}

std::shared_ptr<Volume> demo(int n) {
    static std::map<int, std::shared_ptr<Volume>> cache;
    auto& v = cache[n];
    if (!v) v = std::make_shared<Volume>(makeDemoVolume(n));
    return v;
}

// The demo at 96^3 in 3 bricks along z: its gradients (98^3 RGBA16F, 7.2 MiB) past a 3 MiB budget.
TEST(Partition, DemoWithoutHalosEqualsOneTexture) {
    auto v = demo(96);
    Scene s = test::sceneFor(*v, 160, 144);
    s.halos.clear();
    s.camera.orbit(35, 25);
    s.camera.fitTight(v->extent(), 160.0 / 144.0);
    expectSame(renderBoth(v, nullptr, s, {0, 3}), "demo_no_halos", 3);
    // Bricks of 33, 33 and 32 slices along z (two shared): values 96 x 96 x 98 x 2 bytes,
    // gradients 98 x 98 x (35 + 35 + 34) x 8 (their ghosts), against 96^3 x 2 + 98^3 x 8 whole.
    EXPECT_EQ(test::renderer().textureBytes(), std::size_t(96 * 96 * 98 * 2 + 98 * 98 * 104 * 8));
}

TEST(Partition, DemoWithItsHalosEqualsOneTextureAndTheCpuReference) {
    auto v = demo(96);
    Scene s = builtinScene("demo");  // its three halos, on the 96^3 phantom at 160 x 144
    ASSERT_EQ(s.halos.size(), 3u);
    s.width = 160;
    s.height = 144;
    s.haloSettings.referenceSize = 144;
    s.camera.orbit(-50, 30);
    s.camera.projection = Projection::Perspective;
    s.camera.fitTight(v->extent(), 160.0 / 144.0);
    const Result res = renderBoth(v, nullptr, s, {0, 3});
    expectSame(res, "demo_halos", 3);
    // Against the CPU reference, with test_gl_vs_cpu's bounds (RMSE 1/255, largest 0.05).
    const ImageDifference c = compareImages(res.split, renderCpuReference(*v, s, s.width, s.height));
    std::printf("[metric] partition_demo_halos_vs_cpu rmse=%.3g/255 max=%.3g\n", c.rmse * 255, c.maxAbs);
    EXPECT_LE(c.rmse, 1.0 / 255.0);
    EXPECT_LE(c.maxAbs, 0.05);
}

// Past the texture size on one axis (the GL's limit stands in at 64): 40 x 36 x 130 in 3 bricks
// along z, with halos and smoothed gradients, seen from the side (the bricks' joins face the
// viewer) and along the axis (every ray crosses them).
TEST(Partition, PastTheSizeLimitOnOneAxisEqualsOneTexture) {
    auto v = std::make_shared<Volume>(test::makeSpheres({40, 36, 130}));
    for (int view = 0; view < 2; ++view) {
        Scene s = test::sceneFor(*v, 96, 160);
        test::applyTemplate(s, "dark-depth-halo");
        s.render.gradientSmoothing = 1.0;
        s.camera.orbit(view ? 5 : 80, view ? 80 : 10);
        s.camera.fitTight(v->extent(), 96.0 / 160.0);
        expectSame(renderBoth(v, nullptr, s, {64, 0}), view ? "size_limit_along" : "size_limit_side", 3);
    }
}


// A label-limited halo, a recoloured and a solid label (the solid labels' field), 3 bricks.
TEST(Partition, LabelMapsEqualOneTexture) {
    auto v = demo(96);
    auto labels = test::ballAndTopLabels(*v);
    Scene s = test::sceneFor(*v, 144, 128);
    s.camera.orbit(30, 20);
    s.camera.fitTight(v->extent(), 144.0 / 128.0);
    s.labels.path = labels->path;
    HaloParams h;
    h.name = "glow";
    h.type = HaloType::Emissive;
    h.profile = ColorRamp({{0.0, {glm::dvec3(1, 0.6, 0), 0}}, {1.0, {glm::dvec3(1, 0.6, 0), 1}}});
    h.gradientScale = 4;
    h.spread = 0.9;
    h.labelInfluence = {true, {{"Ball", -1, 1.0}}};
    s.halos = {h};
    s.labels.tint = 0.6;
    s.labels.styles = {{.value = 3, .opacity = 0.5, .recolor = true, .color = {0.1, 0.9, 0.3}}, {.name = "Top", .solid = 0.4}};
    expectSame(renderBoth(v, labels, s, {0, 3}), "labels", 3);
}

// A colour volume (RGB, its own colours) with a halo, 150 x 40 x 36 in 3 bricks along x under a
// 64-texel limit.
TEST(Partition, ColourVolumeEqualsOneTexture) {
    const glm::ivec3 d(150, 40, 36);
    auto v = std::make_shared<Volume>(d, VoxelType::UInt8, glm::dvec3(1, 1, 1.5));
    std::vector<std::uint8_t> rgb(3 * v->voxelCount());
    std::size_t n = 0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i, ++n) {
                const double r = glm::length(glm::dvec3((i - 75) * 0.4, j - 20, (k - 18) * 1.5));
                const double w = std::clamp(17 - r, 0.0, 2.0) / 2.0;
                rgb[3 * n] = std::uint8_t(w * (100 + i));
                rgb[3 * n + 1] = std::uint8_t(w * (60 + 5 * j));
                rgb[3 * n + 2] = std::uint8_t(w * (200 - 3 * k));
            }
    v->setColors(std::move(rgb));
    v->deriveScalarFromColor(ColorScalar::Luminance);
    Scene s = test::sceneFor(*v, 128, 112);
    s.camera.orbit(20, 15);
    s.camera.fitTight(v->extent(), 128.0 / 112.0);
    s.transferFunction = ColorRamp({{0.0, {glm::dvec3(1), 0}}, {0.1, {glm::dvec3(1), 0}}, {0.3, {glm::dvec3(1), 0.7}}, {1.0, {glm::dvec3(1), 0.9}}});
    test::applyTemplate(s, "dark-depth-halo");
    expectSame(renderBoth(v, nullptr, s, {64, 0}), "colour_volume", 3);
}

// The CT head (half resolution, 128 x 128 x 57 at 2 x 2 x 4 mm: cubic slices along z, then
// smooth) with dark depth halos, left view, in 3 bricks along y.
TEST(Partition, CtHeadWithHalosEqualsOneTexture) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr", 2);
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    Scene s = test::sceneFor(*v, 192, 192);
    s.volume.orientation = "LPI";
    test::applyTemplate(s, "dark-depth-halo");
    s.camera.setStandardView(StandardView::Left, v->extent(), sceneAxes(s, *v));
    s.camera.fitTight(v->extent(), 1.0, sceneAxes(s, *v));
    s.render.reconstruction = Reconstruction::CubicSlices;
    // Gradients 130 x 130 x 59 x 8 bytes = 7.6 MiB: 3 MiB a texture gives 3 bricks along y (the
    // longest axis, y on the tie with x).
    expectSame(renderBoth(v, nullptr, s, {0, 3}), "cthead", 3);
    // Smooth's B-spline reads reach up to two voxels from the point, across the bricks' joins.
    s.render.reconstruction = Reconstruction::Smooth;
    expectSame(renderBoth(v, nullptr, s, {0, 3}), "cthead_smooth", 3);
}

// What no split along one axis fits is refused, saying why, and the previous volume stays.
TEST(Partition, WhatNoSplitFitsIsRefusedClearly) {
    Renderer& r = test::renderer();
    auto small = std::make_shared<Volume>(test::makeSpheres({8, 8, 8}));
    r.setTextureLimits(0, 0);
    r.setVolume(small);
    auto refusal = [&](glm::ivec3 d, Limits l) {
        auto v = std::make_shared<Volume>(test::makeSpheres(d));
        r.setTextureLimits(l.maxSize, l.budgetMiB);
        std::string msg;
        try {
            r.setVolume(v);
        } catch (const RenderError& e) {
            msg = e.what();
        }
        r.setTextureLimits(0, 0);
        EXPECT_EQ(r.volume(), small.get()) << msg;
        EXPECT_NE(msg.find("downsampled"), std::string::npos) << msg;
        return msg;
    };
    EXPECT_NE(refusal({120, 120, 20}, {100, 0}).find("limit on two axes (100 texels per axis"), std::string::npos);
    EXPECT_NE(refusal({20, 20, 2000}, {64, 0}).find("needs 33 textures"), std::string::npos);
    const std::string budget = refusal({200, 200, 200}, {0, 1});
    EXPECT_NE(budget.find("does not fit the textures ("), std::string::npos) << budget;
    EXPECT_NE(budget.find("1 MiB per texture"), std::string::npos) << budget;
}

} // namespace
