// Surface sub-samples (RenderSettings::surfaceSubsamples, docs/halo-pipeline.md "Smoothed
// gradients"): where a slice sample's segment weighs at least kSurfaceSubsampleWeight in the
// pixel, the segment before it is composited as n sub-samples, each classified and shaded at its own point.
// Metrics: GL against the CPU reference with it on (RMSE over all channels, at most 1/255, and
// the largest channel difference, at most 0.08, the bounds of test_gl_vs_cpu.cpp), with halos
// (labels: test_labels.cpp, LabelGlVsCpu/surface_subsamples_with_styles); and the stripe measure (halo/Image.h) of the default sample distance against a
// converged one (Δs 1/8, the same sub-samples) on the CT head's frontal bone, which faces the
// viewer and which the slices cut in rings: with 4 sub-samples at most a quarter of the measure
// without, which must itself show rings (above 4/255), so that the test cannot pass on a
// picture without them.
#include "TestUtil.h"

#include "halo/VolumeIO.h"

#include <filesystem>

using namespace halo;

namespace {

constexpr double kMaxRmse = 1.0 / 255.0;
constexpr double kMaxAbs = 0.08;

Image renderGl(const std::shared_ptr<Volume>& v, const Scene& s) {
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    r.render(s, s.width, s.height);
    return r.readImage();
}

TEST(SurfaceSubsamples, GlMatchesCpu) {
    auto demo = std::make_shared<Volume>(makeDemoVolume(48));
    auto spheres = std::make_shared<Volume>(test::makeSpheres({40, 36, 20}, {1, 1, 2}));
    for (const auto& [name, v] : {std::pair{std::string("demo"), demo}, std::pair{std::string("spheres"), spheres}})
        for (const char* preset : {"", "dark-depth-halo", "depth-and-contour"})
            for (bool perspective : {false, true}) {
                Scene s = test::sceneFor(*v, 72, 64);
                s.camera.orbit(35, 25);
                s.camera.projection = perspective ? Projection::Perspective : Projection::Orthographic;
                s.camera.fitTight(v->extent(), 72.0 / 64.0);
                s.halos.clear();
                if (*preset) test::applyTemplate(s, preset);
                s.render.surfaceSubsamples = 4;
                const std::string n = "surface_subsamples_" + name + "_" + (*preset ? preset : "none") + (perspective ? "_persp" : "_ortho");
                const auto r = test::compareGlCpu(v, s, n, kMaxRmse, kMaxAbs);
                std::printf("[metric] %s rmse=%.6f max=%.5f\n", n.c_str(), r.diff.rmse, r.diff.maxAbs);
                EXPECT_LE(r.diff.rmse, kMaxRmse) << "images in " << r.where;
                EXPECT_LE(r.diff.maxAbs, kMaxAbs) << "images in " << r.where;
            }
}

// The CT head seen from the front: its slices cut the frontal bone, which faces the viewer, in
// rings (docs/halo-pipeline.md, "Still open: shading rings"). Measured on the glabella, a
// quarter of the frame wide.
TEST(SurfaceSubsamples, NoRingsWhereASurfaceFacesTheViewer) {
    const std::string path = test::sharedData("cthead_unc/CThead.nhdr");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (../shared/data absent)";
    auto v = std::make_shared<Volume>(loadVolume(path));
    constexpr int kSize = 384, kCrop = kSize / 4;
    Scene s = test::sceneFor(*v, kSize, kSize);
    s.volume.orientation = "LPI";
    s.camera.setStandardView(StandardView::Anterior, v->extent(), sceneAxes(s, *v));
    s.camera.fitTight(v->extent(), 1.0, sceneAxes(s, *v));
    s.halos.clear();
    auto at = [&](int n, double ds) {
        Scene t = s;
        t.render.surfaceSubsamples = n;
        t.render.sampleDistance = ds;
        const Image full = renderGl(v, t);
        Image crop(kCrop, kCrop);  // rows bottom-up: the glabella lies above the middle
        const int x0 = kSize * 3 / 8, y0 = kSize - kSize * 11 / 32 - kCrop;
        for (int y = 0; y < kCrop; ++y)
            for (int x = 0; x < kCrop; ++x)
                for (int c = 0; c < 4; ++c) crop.at(x, y)[c] = full.at(x0 + x, y0 + y)[c];
        writeImage(test::outputDir("surface_subsamples") + "/glabella_n" + std::to_string(n) + "_ds" +
                       std::to_string(ds).substr(0, 5) + ".png", crop);
        return crop;
    };
    const double without = stripeMeasure(at(1, 0.5), at(1, 0.125)), with = stripeMeasure(at(4, 0.5), at(4, 0.125));
    std::printf("[metric] CT head glabella: stripe %.2f/255 without sub-samples, %.2f/255 with 4 (against Δs 0.125)\n",
                without, with);
    EXPECT_GT(without, 4.0) << "no rings to remove: the test shows nothing";
    EXPECT_LE(with, 0.25 * without);  // measured 1.07 against 10.13 (kSurfaceSubsampleWeight)
}

} // namespace
