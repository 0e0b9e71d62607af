// Smooth reconstruction of thick slices (RenderSettings::reconstruction, cubic-slices: Catmull-Rom
// along the slice axis, shaders/reconstruction.glsl): the terraces trilinear draws on the CT
// head's vault at the slice frequency, and the GL renderer against the CPU reference with it on
// halos (the halo-free cases are in test_gl_vs_cpu).
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/FrameSetup.h"

#include <cmath>
#include <complex>
#include <cstdio>

using namespace halo;

namespace {

// Luminance (Rec. 709) of a pixel composited over white.
double luminance(const Image& im, int x, int y) {
    const float* p = &im.pixels[(std::size_t(y) * im.width + x) * 4];
    const double w = 1.0 - p[3];
    return 0.2126 * (p[0] + w) + 0.7152 * (p[1] + w) + 0.0722 * (p[2] + w);
}

// Power of the vertical profiles of the window [x0, x1) x [y0, y1) at `f` cycles per pixel,
// summed over its columns: each profile detrended (its least-squares line removed) and
// Hann-windowed, its DFT evaluated at f.
double profilePower(const Image& im, int x0, int x1, int y0, int y1, double f) {
    const int n = y1 - y0;
    double total = 0;
    for (int x = x0; x < x1; ++x) {
        std::vector<double> v(static_cast<std::size_t>(n));
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int i = 0; i < n; ++i) {
            v[std::size_t(i)] = luminance(im, x, y0 + i);
            sx += i; sy += v[std::size_t(i)]; sxx += double(i) * i; sxy += i * v[std::size_t(i)];
        }
        const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
        std::complex<double> c(0, 0);
        for (int i = 0; i < n; ++i) {
            const double hann = 0.5 - 0.5 * std::cos(2 * M_PI * i / (n - 1));
            c += hann * (v[std::size_t(i)] - a - b * i) * std::polar(1.0, -2 * M_PI * f * i);
        }
        total += std::norm(c);
    }
    return total;
}

struct Terraces {
    double peak = 0;       // power at the slice frequency
    double neighbours = 0; // mean power at f0 +- 3, 4, 5 bins (outside the Hann window's main lobe)
    double energy() const { return peak - neighbours; }
};

Terraces terraces(const Image& im, int x0, int x1, int y0, int y1, double periodPx) {
    Terraces t;
    const double f0 = 1.0 / periodPx, bin = 1.0 / (y1 - y0);
    t.peak = profilePower(im, x0, x1, y0, y1, f0);
    for (int k : {-5, -4, -3, 3, 4, 5}) t.neighbours += profilePower(im, x0, x1, y0, y1, f0 + k * bin) / 6.0;
    return t;
}

// The done-when of issue 35's smooth reconstruction: on the CT head (1 x 1 x 2 mm), left view,
// 1024^2, no halos, the energy of the terraces at least halved by cubic-slices against linear.
// Measure: the vertical luminance profiles (over white) of a window on the vault's side, where
// the axial slices cut the skull surface in horizontal lines; each detrended and Hann-windowed;
// the power at the slice frequency (1 / (2 mm in pixels), from the camera) summed over the
// columns, minus the mean power at its neighbouring frequencies (3 to 5 bins either side). At
// 1024^2 the slice period is about 5 pixels, well above the 2-pixel Nyquist limit (512^2 would
// leave it at 2.6). The window (fractions of the image) was placed on the rendered figure.
TEST(Reconstruction, CubicSlicesHalveTheTerracesOnTheCtHeadVault) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr", 1);
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    const int size = 1024;
    Scene s = test::sceneFor(*v, size, size);
    s.volume.orientation = "LPI";
    s.camera.setStandardView(StandardView::Left, v->extent(), sceneAxes(s, *v));
    s.render.reconstruction = Reconstruction::Linear;
    const FrameSetup fs = makeFrameSetup(s, *v, size, size);
    ASSERT_FALSE(fs.perspective);
    const double periodPx = v->spacing().z * fs.fullHeight / (2.0 * fs.orthoHalfHeight);
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    auto render = [&](Reconstruction rec) {
        Scene t = s;
        t.render.reconstruction = rec;
        r.render(t, size, size);
        return r.readImage();
    };
    const Image lin = render(Reconstruction::Linear), cub = render(Reconstruction::CubicSlices);
    const std::string dir = test::outputDir("reconstruction");
    writeImage(dir + "/ct_left_linear.png", lin);
    writeImage(dir + "/ct_left_cubic.png", cub);
    // bottom-up rows: the vault's side, above the ear, behind the orbit
    const int x0 = int(0.46 * size), x1 = int(0.70 * size), y0 = int(0.52 * size), y1 = int(0.74 * size);
    const Terraces tl = terraces(lin, x0, x1, y0, y1, periodPx), tc = terraces(cub, x0, x1, y0, y1, periodPx);
    std::printf("[metric] CT head left %d^2, slice period %.2f px, window x %d..%d y %d..%d (bottom-up): "
                "linear peak %.4g neighbours %.4g (%.1fx), cubic-slices peak %.4g neighbours %.4g (%.1fx); "
                "terrace energy cubic/linear %.3f\n",
                size, periodPx, x0, x1, y0, y1, tl.peak, tl.neighbours, tl.peak / tl.neighbours, tc.peak, tc.neighbours,
                tc.peak / tc.neighbours, tc.energy() / tl.energy());
    EXPECT_GT(tl.peak, 3.0 * tl.neighbours) << "trilinear shows the terraces at all: " << dir;
    EXPECT_LE(tc.energy(), 0.5 * tl.energy()) << dir;
}

// GL against the CPU reference with cubic-slices and halos (seeds from the cubic values and
// gradients, the crossings between slices), on the anisotropic spheres (1 x 1 x 2: along k) with
// three templates, orthographic and perspective. Metric and bounds of test_halos' HaloGlVsCpu:
// RMSE over RGBA at most 1/255, the largest channel difference at most 0.05. So that agreement
// cannot come from both ignoring the setting, the CPU reference's cubic frame must differ from
// its linear one by more than the bound (RMSE above 1/255; measured 0.0077 to 0.016, where GL
// and CPU differ by 1e-5).
TEST(Reconstruction, CubicSlicesWithHalosMatchTheCpuReference) {
    auto v = std::make_shared<Volume>(test::makeSpheres({40, 36, 20}, {1, 1, 2}));
    for (const char* tpl : {"dark-depth-halo", "white-contour", "depth-and-contour"})
        for (bool persp : {false, true}) {
            Scene s = test::sceneFor(*v, 72, 60);
            s.camera.orbit(20, 15);
            s.camera.projection = persp ? Projection::Perspective : Projection::Orthographic;
            s.camera.fitTight(v->extent(), 72.0 / 60.0);
            test::applyTemplate(s, tpl);
            s.render.reconstruction = Reconstruction::CubicSlices;
            const std::string name = std::string("reconstruction_") + tpl + (persp ? "_persp" : "_ortho");
            const auto r = test::compareGlCpu(v, s, name, 1.0 / 255.0, 0.05);
            Scene lin = s;
            lin.render.reconstruction = Reconstruction::Linear;
            const ImageDifference cl = compareImages(renderCpuReference(*v, s, s.width, s.height),
                                                     renderCpuReference(*v, lin, s.width, s.height));
            std::printf("[metric] %s GL vs CPU rmse=%.6f max=%.5f; CPU cubic vs linear rmse=%.5f\n", name.c_str(),
                        r.diff.rmse, r.diff.maxAbs, cl.rmse);
            EXPECT_LE(r.diff.rmse, 1.0 / 255.0) << name << " images in " << r.where;
            EXPECT_LE(r.diff.maxAbs, 0.05) << name << " images in " << r.where;
            EXPECT_GT(cl.rmse, 1.0 / 255.0) << name << ": the setting changes the frame";
        }
}

// Auto resolves per volume for exports: cubic-slices where the slice axis's spacing is at least
// kCubicSlicesAnisotropy (1.3) times both others, linear below and where two axes are the
// coarse ones (the quarter head's 3.2 x 3.2 x 1.5); an explicit choice stays; frames of auto
// are linear (the view).
TEST(Reconstruction, AutoIsCubicForExportsOfThickSlices) {
    const Volume iso = test::makeSpheres({8, 8, 8}, {1, 1, 1}), thick = test::makeSpheres({8, 8, 8}, {0.96, 0.96, 1.5}),
                 near = test::makeSpheres({8, 8, 8}, {1, 1, 1.25}), sideways = test::makeSpheres({8, 8, 8}, {2, 1, 1}),
                 quarter = test::makeSpheres({8, 8, 8}, {3.2, 3.2, 1.5});
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, quarter), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, sideways), Reconstruction::CubicSlices);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, iso), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, near), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, thick), Reconstruction::CubicSlices);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Linear, thick), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::CubicSlices, iso), Reconstruction::CubicSlices);
    EXPECT_EQ(cubicSliceAxis(thick), 2);
    EXPECT_EQ(cubicSliceAxis(sideways), 0);
    Scene s = test::sceneFor(thick, 16, 16);
    EXPECT_EQ(makeFramePlan(s, thick, 16, 16).cubicAxis, -1) << "auto is linear in a frame";
    s.render.reconstruction = Reconstruction::CubicSlices;
    EXPECT_EQ(makeFramePlan(s, thick, 16, 16).cubicAxis, 2);
}

} // namespace
