// Smoothed gradients (RenderSettings::gradientSmoothing): the separable Gaussian against a direct
// 3D convolution in double precision, the automatic sigma from the spacing, GL against the CPU
// reference with smoothing on, and what it is for: a ball sampled in thick slices shades
// like the same ball sampled finely (stripe measure inside the ball against the fine render).
#include "TestUtil.h"

#include "halo/Smoothing.h"

#include <cmath>
#include <random>

using namespace halo;

namespace {

// sum over the kernel's support of w(dx) w(dy) w(dz) f(clamped index), one voxel at a time.
double directConvolution(const std::vector<double>& f, glm::ivec3 d, glm::dvec3 sigma, int i, int j, int k) {
    const std::vector<double> wx = gaussianTaps(sigma.x), wy = gaussianTaps(sigma.y), wz = gaussianTaps(sigma.z);
    const int rx = int(wx.size()) - 1, ry = int(wy.size()) - 1, rz = int(wz.size()) - 1;
    double s = 0;
    for (int c = -rz; c <= rz; ++c)
        for (int b = -ry; b <= ry; ++b)
            for (int a = -rx; a <= rx; ++a) {
                const int x = std::clamp(i + a, 0, d.x - 1), y = std::clamp(j + b, 0, d.y - 1), z = std::clamp(k + c, 0, d.z - 1);
                s += wx[std::size_t(std::abs(a))] * wy[std::size_t(std::abs(b))] * wz[std::size_t(std::abs(c))] *
                     f[std::size_t(x) + std::size_t(d.x) * (std::size_t(y) + std::size_t(d.y) * z)];
            }
    return s;
}

TEST(Smoothing, TapsAreANormalisedGaussian) {
    EXPECT_EQ(gaussianRadius(0.0), 0);
    EXPECT_EQ(gaussianRadius(0.04), 0);
    EXPECT_EQ(gaussianRadius(1.0), 3);
    EXPECT_EQ(gaussianRadius(1.5), 5);
    const std::vector<double> w = gaussianTaps(1.3);
    double sum = w[0];
    for (std::size_t x = 1; x < w.size(); ++x) {
        sum += 2 * w[x];
        EXPECT_NEAR(w[x] / w[0], std::exp(-0.5 * double(x * x) / (1.3 * 1.3)), 1e-12);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(Smoothing, SeparableEqualsDirectConvolution) {
    // Anisotropic sigmas, one axis left alone, a kernel wider than the field along z (the edges
    // repeat), random values: the separable passes must equal the 3D sum to rounding.
    const glm::ivec3 d(11, 8, 5);
    const glm::dvec3 sigma(0.8, 0.0, 1.7);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> f(std::size_t(d.x) * d.y * d.z);
    for (double& x : f) x = u(rng);
    std::vector<double> g = f;
    gaussianSmooth(g, d, sigma);
    std::vector<float> gf(f.begin(), f.end());
    gaussianSmooth(gf, d, sigma);
    double maxErr = 0, maxErrF = 0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const std::size_t n = std::size_t(i) + std::size_t(d.x) * (std::size_t(j) + std::size_t(d.y) * k);
                const double ref = directConvolution(f, d, sigma, i, j, k);
                maxErr = std::max(maxErr, std::abs(g[n] - ref));
                maxErrF = std::max(maxErrF, std::abs(double(gf[n]) - ref));
            }
    std::printf("[metric] separable vs direct: max %.3g (double), %.3g (float)\n", maxErr, maxErrF);
    EXPECT_LT(maxErr, 1e-12);
    EXPECT_LT(maxErrF, 1e-6);
    // It did smooth: the values moved.
    double moved = 0;
    for (std::size_t n = 0; n < f.size(); ++n) moved = std::max(moved, std::abs(g[n] - f[n]));
    EXPECT_GT(moved, 0.05);
}

TEST(Smoothing, ConstantFieldStaysConstant) {
    const glm::ivec3 d(6, 5, 4);
    std::vector<double> f(std::size_t(d.x) * d.y * d.z, 0.375);
    gaussianSmooth(f, d, glm::dvec3(2.5, 1.0, 3.0));
    for (double x : f) EXPECT_NEAR(x, 0.375, 1e-14);
}

TEST(Smoothing, AutomaticSigmaFollowsTheSpacing) {
    auto sigmaFor = [](glm::dvec3 spacing, double setting) {
        Volume v({8, 8, 8}, VoxelType::UInt8, spacing);
        RenderSettings rs;
        rs.gradientSmoothing = setting;
        return gradientSmoothingSigma(rs, v);
    };
    // Isotropic 1 mm: 0.75 mm. 1 x 1 x 2 mm (the CT head): 1.5 mm, 0.75 of a slice.
    // 1 x 1 x 4.8 mm (the MR series): capped at twice the finest spacing, 2 mm.
    const glm::dvec3 iso = sigmaFor({1, 1, 1}, kAutoGradientSmoothing);
    const glm::dvec3 ct = sigmaFor({1, 1, 2}, kAutoGradientSmoothing);
    const glm::dvec3 mr = sigmaFor({1, 1, 4.8}, kAutoGradientSmoothing);
    EXPECT_NEAR(iso.x, 0.75, 1e-12);
    EXPECT_NEAR(iso.z, 0.75, 1e-12);
    EXPECT_NEAR(ct.x, 1.5, 1e-12);
    EXPECT_NEAR(ct.z, 0.75, 1e-12);
    EXPECT_NEAR(mr.x, 2.0, 1e-12);
    EXPECT_NEAR(mr.z, 2.0 / 4.8, 1e-12);
    // An explicit sigma is in mm along every axis; 0 is none.
    const glm::dvec3 two = sigmaFor({0.5, 0.5, 2}, 2.0);
    EXPECT_NEAR(two.x, 4.0, 1e-12);
    EXPECT_NEAR(two.z, 1.0, 1e-12);
    EXPECT_EQ(sigmaFor({1, 1, 2}, 0.0), glm::dvec3(0));
}

// GL against the CPU reference with smoothing on: the thick-slice spheres and the sagittal float
// blob, shaded, with and without a halo. Thresholds as for the halo scenes of test_halos.cpp.
TEST(Smoothing, GlMatchesCpuReference) {
    struct Vol { std::string name; std::shared_ptr<Volume> v; };
    auto blob = std::make_shared<Volume>(test::makeBlobFloat({34, 30, 26}, {1.2, 1, 1.5}));
    blob->setDirection(glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1), glm::dvec3(-1, 0, 0)));
    const std::vector<Vol> vols = {{"spheres", std::make_shared<Volume>(test::makeSpheres({40, 36, 20}, {1, 1, 2}))},
                                   {"blob", blob}};
    for (const Vol& vol : vols)
        for (const double sigma : {kAutoGradientSmoothing, 2.5})
            for (const bool halo : {false, true}) {
                Scene s = test::sceneFor(*vol.v, 72, 64);
                s.camera.orbit(30, 20);
                s.camera.fitTight(vol.v->extent(), 72.0 / 64.0);
                s.render.gradientSmoothing = sigma;
                s.render.background = {0.2, 0.3, 0.4, 1};
                if (halo) test::applyTemplate(s, "dark-depth-halo");
                const std::string name = "smoothing_" + vol.name + (sigma < 0 ? "_auto" : "_2.5mm") + (halo ? "_halo" : "");
                const auto r = test::compareGlCpu(vol.v, s, name, 1.5 / 255.0, 0.1);
                std::printf("[metric] %s rmse=%.6f max=%.5f\n", name.c_str(), r.diff.rmse, r.diff.maxAbs);
                EXPECT_LE(r.diff.rmse, 1.5 / 255.0) << "images in " << r.where;
                EXPECT_LE(r.diff.maxAbs, 0.1) << "images in " << r.where;
            }
}

// A ball with a 1.5 mm soft edge, its values taken at the voxel centres of a grid of `spacing`
// over the same 64 x 64 x 65 mm box.
std::shared_ptr<Volume> ballVolume(glm::dvec3 spacing) {
    const glm::dvec3 ext(64, 64, 65);
    const glm::ivec3 d = glm::ivec3(glm::round(ext / spacing));
    auto v = std::make_shared<Volume>(d, VoxelType::UInt8, spacing);
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * spacing - ext * 0.5;
                // An ellipsoid tilted in the y-z plane, so that its surface meets the slices at
                // every angle.
                const glm::dvec3 q(p.x, 0.8 * p.y + 0.6 * p.z, -0.6 * p.y + 0.8 * p.z);
                const double r = glm::length(q / glm::dvec3(24, 27, 20)) * 22.0;
                v->setValue(i, j, k, 20 + 200 * std::clamp((22.0 - r) / 1.5 + 0.5, 0.0, 1.0));
            }
    v->updateStatistics();
    return v;
}

// The middle of an image (x and y from 30% to 70%): inside the ball, away from its silhouette,
// whose outline the coarser grid moves.
Image interior(const Image& img) {
    const int x0 = img.width * 3 / 10, y0 = img.height * 3 / 10, w = img.width * 4 / 10, h = img.height * 4 / 10;
    Image out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) std::copy_n(img.at(x0 + x, y0 + y), 4, out.at(x, y));
    return out;
}

TEST(Smoothing, ThickSlicesShadeLikeFineOnes) {
    const auto fine = ballVolume({0.5, 0.5, 0.5}), thick = ballVolume({1, 1, 2.5});
    Scene base = test::sceneFor(*fine, 160, 160);
    base.camera.orbit(0, 15);
    base.camera.fitTight(fine->extent(), 1.0);
    // Fine sampling along the rays, so that only the grids differ (not the slices' rings).
    base.render.sampleDistance = 0.125;
    auto render = [](const std::shared_ptr<Volume>& v, Scene s, double smoothing) {
        s.render.gradientSmoothing = smoothing;
        test::renderer().setVolume(v);
        test::renderer().render(s, s.width, s.height);
        return test::renderer().readImage();
    };
    // Shading only: the ball's interior faces the viewer and seeds no halo.
    const Image truth = render(fine, base, 0.0);  // the fine grid's raw gradients: the ball as it is
    const Image raw = render(thick, base, 0.0), smoothed = render(thick, base, kAutoGradientSmoothing);
    const double before = stripeMeasure(interior(raw), interior(truth)), after = stripeMeasure(interior(smoothed), interior(truth));
    std::printf("[metric] 2.5 mm slices vs 0.5 mm voxels, inside the ball: stripe %.2f/255 raw gradients, %.2f/255 smoothed\n",
                before, after);
    const std::string dir = test::outputDir("smoothing_thick");
    writeImage(dir + "/fine.png", truth);
    writeImage(dir + "/thick_raw.png", raw);
    writeImage(dir + "/thick_smoothed.png", smoothed);
    EXPECT_LT(after, 0.4 * before) << "images in " << dir;
}

} // namespace
