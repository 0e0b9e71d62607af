// Depth-dependent halos (DepthFade, after Tao et al. 2013): a row of equal spheres at increasing
// depth gets halos that fade monotonically, narrower, fainter and towards the far colour, while
// the same row without the fade gets halos of about equal strength. GL against the CPU reference
// with fades is in test_halos.cpp (HaloGlVsCpu, "depthFade").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestUtil.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"

using namespace halo;

namespace {

constexpr int kSpheres = 4;
constexpr int kWidth = 400, kHeight = 130;

// Four spheres of radius 12 voxels, side by side along x and one behind the other along y (the
// depth of the anterior view), with soft edges.
std::shared_ptr<Volume> sphereRow() {
    static auto v = [] {
        auto vol = std::make_shared<Volume>(glm::ivec3(168, 168, 40), VoxelType::UInt8, glm::dvec3(1));
        for (int k = 0; k < 40; ++k)
            for (int j = 0; j < 168; ++j)
                for (int i = 0; i < 168; ++i) {
                    double val = 0;
                    for (int n = 0; n < kSpheres; ++n) {
                        const double c = 24 + 40 * n;
                        const double d = std::sqrt((i + 0.5 - c) * (i + 0.5 - c) + (j + 0.5 - c) * (j + 0.5 - c) +
                                                   (k + 0.5 - 20) * (k + 0.5 - 20));
                        val = std::max(val, std::clamp(12.0 - d + 0.5, 0.0, 1.0));
                    }
                    vol->setValue(i, j, k, 250 * val);
                }
        vol->updateStatistics();
        return vol;
    }();
    return v;
}

Scene rowScene(bool fade) {
    Scene s = test::sceneFor(*sphereRow(), kWidth, kHeight);
    s.render.background = {1, 1, 1, 1};
    s.transferFunction = ColorRamp({{0.0, {0.8, 0.8, 0.8, 0}}, {0.3, {0.8, 0.8, 0.8, 0}}, {0.5, {0.8, 0.8, 0.8, 1}}});
    applyPreset(s, builtinPreset("depth-fade"));
    s.haloSettings.referenceSize = 0;
    s.haloSettings.spreadingPasses = 3;  // reach 8 pixels: the halos stay apart
    if (!fade) s.halos[0].depthFade.enabled = false;
    return s;
}

struct HaloRing {
    double darkness = 0;  // mean of 1 - luminance over the ring
    double width = 0;     // pixels of the ring darkened by more than 0.05
    double blueness = 0;  // blue - red per darkening, summed over the ring: the halo's hue
};

// The ring between 1.5 and 12 pixels outside each sphere's silhouette.
std::vector<HaloRing> rings(const Scene& s, const Image& img) {
    const Volume& v = *sphereRow();
    std::vector<HaloRing> out;
    for (int n = 0; n < kSpheres; ++n) {
        const double c = 24 + 40 * n;
        const glm::dvec3 local = glm::dvec3(c, c, 20) - v.extent() * 0.5;
        const glm::dvec3 centre = projectToView(s, v, v.displayAxes() * local, kWidth, kHeight);
        const glm::dvec3 edge = projectToView(s, v, v.displayAxes() * (local + glm::dvec3(12, 0, 0)), kWidth, kHeight);
        const double r = std::hypot(edge.x - centre.x, edge.y - centre.y);
        HaloRing h;
        int count = 0, dark = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const double d = std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y) - r;
                if (d < 1.5 || d > 12) continue;
                const float* p = &img.pixels[(std::size_t(img.height - 1 - y) * img.width + x) * 4];
                const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
                h.darkness += 1 - lum;
                h.blueness += p[2] - p[0];
                ++count;
                if (1 - lum > 0.05) ++dark;
            }
        h.blueness /= std::max(1e-9, h.darkness);
        h.darkness /= std::max(1, count);
        h.width = dark / (2 * M_PI * (r + 6.75));
        out.push_back(h);
    }
    return out;
}

} // namespace

TEST(DepthFade, HalosFadeMonotonicallyWithDepth) {
    Renderer& r = test::renderer();
    r.setVolume(sphereRow());
    std::vector<HaloRing> with, without;
    for (bool fade : {true, false}) {
        const Scene s = rowScene(fade);
        r.render(s, kWidth, kHeight);
        const Image img = r.readImage();
        writeImage(test::outputDir("depth_fade") + (fade ? "/row_fade.png" : "/row_plain.png"), img);
        (fade ? with : without) = rings(s, img);
    }
    for (int n = 0; n < kSpheres; ++n)
        std::printf("[metric] depth_fade sphere %d: darkness %.4f (no fade %.4f), width %.2f px (%.2f), blueness %.4f (%.4f)\n",
                    n, with[n].darkness, without[n].darkness, with[n].width, without[n].width, with[n].blueness,
                    without[n].blueness);
    // The order of depth in the anterior view: sphere 0 in front.
    for (int n = 1; n < kSpheres; ++n) {
        EXPECT_LT(with[n].darkness, with[n - 1].darkness * 0.95) << "sphere " << n;
        EXPECT_LT(with[n].width, with[n - 1].width) << "sphere " << n;
        EXPECT_GT(with[n].blueness, with[n - 1].blueness) << "sphere " << n;
    }
    // The nearest halo is nearly the plain one (the fade begins at 0.2 of the depth); without
    // the fade the four are within 15% of each other, so the fade is what orders them.
    EXPECT_GT(with[0].darkness, 0.8 * without[0].darkness);
    EXPECT_LT(with[kSpheres - 1].darkness, 0.5 * without[kSpheres - 1].darkness);
    for (int n = 1; n < kSpheres; ++n) EXPECT_NEAR(without[n].darkness, without[0].darkness, 0.15 * without[0].darkness);
}

// A fade that is off changes nothing, and the shaders leave it out.
TEST(DepthFade, OffIsThePlainHalo) {
    Renderer& r = test::renderer();
    r.setVolume(sphereRow());
    Scene a = rowScene(false);
    Scene b = a;
    b.halos[0].depthFade = DepthFade{};
    r.render(a, kWidth, kHeight);
    const Image ia = r.readImage();
    r.render(b, kWidth, kHeight);
    EXPECT_EQ(compareImages(ia, r.readImage()).maxAbs, 0.0);
}
