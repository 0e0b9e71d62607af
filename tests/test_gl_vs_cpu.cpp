// The GL reference renderer against the double-precision CPU reference: three volumes, three
// views, both projections, shading on and off, gradients computed in the shader (raw values) and
// read from the precomputed gradient texture (values smoothed as the spacing asks, the default),
// and (shaded) with the cubic-slices reconstruction (Catmull-Rom along the slice axis, values and
// gradients; the anisotropic spheres and blob along their thick k axis). Metric: RMSE over all RGBA channels (at most 1/255) and the
// largest single channel difference (thresholds below).
#include "TestUtil.h"

#include <glm/gtc/quaternion.hpp>

using namespace halo;

namespace {

constexpr double kMaxRmse = 1.0 / 255.0;
constexpr double kMaxAbs = 0.08;
// The precomputed gradients are half floats.
constexpr double kMaxAbsPrecomputed = 0.08;

struct Case {
    std::string volume;
    int view;  // 0 anterior, 1 left, 2 oblique
    bool perspective;
    bool shading;
    bool precomputed;
    bool cubic = false;  // RenderSettings::reconstruction cubic-slices
};

std::shared_ptr<Volume> volumeNamed(const std::string& n) {
    static std::map<std::string, std::shared_ptr<Volume>> cache;
    auto& v = cache[n];
    if (!v) {
        if (n == "demo") v = std::make_shared<Volume>(makeDemoVolume(48));
        else if (n == "spheres") v = std::make_shared<Volume>(test::makeSpheres({40, 36, 20}, {1, 1, 2}));
        else {
            // Float data, anisotropic, stored sagittally (the index axes turned as in the MR
            // DICOM series: i -> P, j -> I, k -> R), so the direction matrix is exercised.
            v = std::make_shared<Volume>(test::makeBlobFloat({34, 30, 26}, {1.2, 1, 1.5}));
            v->setDirection(glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0)));
        }
    }
    return v;
}

class GlVsCpu : public ::testing::TestWithParam<Case> {};

TEST_P(GlVsCpu, MatchesReference) {
    const Case c = GetParam();
    auto v = volumeNamed(c.volume);
    Scene s = test::sceneFor(*v, 72, 64);
    if (c.view == 1) s.camera.setStandardView(StandardView::Left, v->extent());
    if (c.view == 2) {
        s.camera.orbit(35, 25);
        s.camera.orbit(0, -50);
    }
    s.camera.projection = c.perspective ? Projection::Perspective : Projection::Orthographic;
    s.camera.fitTight(v->extent(), 72.0 / 64.0);
    s.render.shading = c.shading;
    s.render.precomputedGradients = c.precomputed;
    s.render.reconstruction = c.cubic ? Reconstruction::CubicSlices : Reconstruction::Linear;
    // Smoothed gradients need the texture; the shader's own differences are of the raw values.
    s.render.gradientSmoothing = c.precomputed ? kAutoGradientSmoothing : 0.0;
    const double maxAbs = c.precomputed ? kMaxAbsPrecomputed : kMaxAbs;
    s.render.background = {0.2, 0.3, 0.4, 1};
    const std::string name = "gl_vs_cpu_" + c.volume + "_" + std::to_string(c.view) + (c.perspective ? "_persp" : "_ortho") +
                             (c.shading ? "_shaded" : "_flat") + (c.precomputed ? "_gradtex" : "") + (c.cubic ? "_cubic" : "");
    const auto r = test::compareGlCpu(v, s, name, kMaxRmse, maxAbs);
    RecordProperty("rmse", std::to_string(r.diff.rmse));
    RecordProperty("max", std::to_string(r.diff.maxAbs));
    std::printf("[metric] %s rmse=%.6f max=%.5f ssim=%.5f\n", name.c_str(), r.diff.rmse, r.diff.maxAbs, r.diff.ssim);
    EXPECT_LE(r.diff.rmse, kMaxRmse) << "images in " << r.where;
    EXPECT_LE(r.diff.maxAbs, maxAbs) << "at " << r.diff.maxX << "," << r.diff.maxY << "; images in " << r.where;
}

std::vector<Case> allCases() {
    std::vector<Case> cs;
    for (const char* v : {"demo", "spheres", "blob"})
        for (int view = 0; view < 3; ++view)
            for (bool p : {false, true})
                for (bool sh : {false, true})
                    for (bool pre : {false, true}) cs.push_back({v, view, p, sh, pre});
    for (const char* v : {"demo", "spheres", "blob"})
        for (int view = 0; view < 3; ++view)
            for (bool p : {false, true})
                for (bool pre : {false, true}) cs.push_back({v, view, p, true, pre, true});
    return cs;
}

INSTANTIATE_TEST_SUITE_P(Volumes, GlVsCpu, ::testing::ValuesIn(allCases()),
                         [](const auto& info) {
                             const Case& c = info.param;
                             return c.volume + "_v" + std::to_string(c.view) + (c.perspective ? "_persp" : "_ortho") +
                                    (c.shading ? "_shaded" : "_flat") + (c.precomputed ? "_gradtex" : "") +
                                    (c.cubic ? "_cubic" : "");
                         });

TEST(GlVsCpu, SomethingIsVisible) {
    // Guards the comparison against two empty images agreeing.
    auto v = volumeNamed("demo");
    Scene s = test::sceneFor(*v, 48, 48);
    s.render.transparentBackground = true;
    test::renderer().setVolume(v);
    test::renderer().render(s, 48, 48);
    const Image img = test::renderer().readImage();
    double cover = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) cover += img.at(x, y)[3];
    EXPECT_GT(cover / (48 * 48), 0.2);
}

} // namespace
