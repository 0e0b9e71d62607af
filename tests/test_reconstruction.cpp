// Smooth reconstruction of thick slices (RenderSettings::reconstruction, cubic-slices: Catmull-Rom
// along the slice axis, shaders/reconstruction.glsl): the terraces trilinear draws on the CT
// head's vault at the slice frequency, and the GL renderer against the CPU reference with it on
// halos (the halo-free cases are in test_gl_vs_cpu).
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/FrameSetup.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/VolumeIO.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>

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
    const Image lin = render(Reconstruction::Linear), cub = render(Reconstruction::CubicSlices),
                smo = render(Reconstruction::Smooth);  // what auto exports it with since scene version 18
    const std::string dir = test::outputDir("reconstruction");
    writeImage(dir + "/ct_left_linear.png", lin);
    writeImage(dir + "/ct_left_cubic.png", cub);
    writeImage(dir + "/ct_left_smooth.png", smo);
    // bottom-up rows: the vault's side, above the ear, behind the orbit
    const int x0 = int(0.46 * size), x1 = int(0.70 * size), y0 = int(0.52 * size), y1 = int(0.74 * size);
    const Terraces tl = terraces(lin, x0, x1, y0, y1, periodPx), tc = terraces(cub, x0, x1, y0, y1, periodPx),
                   ts = terraces(smo, x0, x1, y0, y1, periodPx);
    std::printf("[metric] CT head left %d^2, slice period %.2f px, window x %d..%d y %d..%d (bottom-up): "
                "linear peak %.4g neighbours %.4g (%.1fx), cubic-slices peak %.4g neighbours %.4g (%.1fx); "
                "terrace energy cubic/linear %.3f, smooth/linear %.3f\n",
                size, periodPx, x0, x1, y0, y1, tl.peak, tl.neighbours, tl.peak / tl.neighbours, tc.peak, tc.neighbours,
                tc.peak / tc.neighbours, tc.energy() / tl.energy(), ts.energy() / tl.energy());
    EXPECT_GT(tl.peak, 3.0 * tl.neighbours) << "trilinear shows the terraces at all: " << dir;
    EXPECT_LE(tc.energy(), 0.5 * tl.energy()) << dir;
    EXPECT_LE(ts.energy(), 0.5 * tl.energy()) << dir;
}

// The RMS, in 1/255, of luminance minus its 5 x 5 box mean over the window [x0, x1) x [y0, y1):
// the fine detail there, rings included.
double highPassRms(const Image& im, int x0, int x1, int y0, int y1) {
    double s2 = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            double mean = 0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) mean += luminance(im, x + dx, y + dy) / 25.0;
            s2 += std::pow(luminance(im, x, y) - mean, 2);
        }
    return 255.0 * std::sqrt(s2 / ((x1 - x0) * (y1 - y0)));
}

// A 512^2 window of a 2048^2 export, anterior view: the camera of `halo-render --volume FILE`
// (orthoHeight `ortho` at 2048^2, the rotation of the anterior view) zoomed 4x onto `target`,
// with halo widths as the 2048^2 figure has them (reference size 512 / 4).
Scene exportWindow(const Volume& v, const char* orientation, glm::dvec3 target, double ortho, const char* tpl) {
    Scene s = test::sceneFor(v, 512, 512);
    s.volume.orientation = orientation;
    s.camera.projection = Projection::Orthographic;
    s.camera.rotation = glm::dquat(std::sqrt(0.5), std::sqrt(0.5), 0, 0);
    s.camera.target = target;
    s.camera.orthoHeight = ortho / 4.0;
    test::applyTemplate(s, tpl);
    s.haloSettings.referenceSize = 128;
    return s;
}

// Issue 35: thin horizontal lines and fine rings on the forehead of 2048^2 exports
// (dark-depth-halo on the CT head, cyan-glow on the MRI). They are no sampling artefact: the CPU
// reference shows them, and so does a sample distance of 1/8 (docs/halo-pipeline.md, "Smooth
// reconstruction"). The lines are the axial slices (period 2 mm: 10 pixels there) that
// Catmull-Rom interpolates and so keeps; the rings are trilinear's creases at the voxel planes
// facing the viewer. Measures, on 512^2 windows of the 2048^2 figures (exportWindow), GL:
// the lines' energy at the slice frequency in the forehead's vertical profiles (terraces(), as
// on the vault above) and the high-pass RMS over the glabella (CT) and the forehead (MRI).
// Bounds: the export's reconstruction (auto, resolved) at most 1/4 of linear's line energy and
// 0.8 of cubic-slices' (the old auto's) high-pass on the CT head, 0.5 of linear's (the MRI's
// old auto) on the MRI; cubic-slices itself must miss the first bound, so the test can fail.
TEST(Reconstruction, ExportsShowNoLinesOrRingsOnTheForehead) {
    auto ct = test::sharedScan("cthead_unc/CThead.nhdr", 1);
    if (!ct) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    Renderer& r = test::renderer();
    const std::string dir = test::outputDir("reconstruction");
    auto render = [&](const std::shared_ptr<Volume>& v, Scene s, Reconstruction rec, const std::string& name) {
        if (rec == Reconstruction::Auto) rec = resolveExportReconstruction(rec, *v, voxelPixels(s.camera, *v, s.width, s.height));
        s.render.reconstruction = rec;
        if (r.volume() != v.get()) r.setVolume(v);
        r.render(s, s.width, s.height);
        Image im = r.readImage();
        writeImage(dir + "/forehead_" + name + "_" + reconstructionName(rec) + ".png", im);
        return im;
    };
    const double ctOrtho = 410.569;
    const Scene s = exportWindow(*ct, "LPI", {-18.651, -1.5, 57.736}, ctOrtho, "dark-depth-halo");
    const Image lin = render(ct, s, Reconstruction::Linear, "ct"), cub = render(ct, s, Reconstruction::CubicSlices, "ct"),
                exp = render(ct, s, Reconstruction::Auto, "ct");
    const double period = ct->spacing().z * 512 / s.camera.orthoHeight;  // 2 mm in pixels: about 10
    // bottom-up rows: the forehead above the glabella, and the glabella between the brows
    const int fx0 = 230, fx1 = 290, fy0 = 344, fy1 = 472, gx0 = 180, gx1 = 308, gy0 = 154, gy1 = 282;
    const Terraces tl = terraces(lin, fx0, fx1, fy0, fy1, period), tc = terraces(cub, fx0, fx1, fy0, fy1, period),
                   te = terraces(exp, fx0, fx1, fy0, fy1, period);
    const double hc = highPassRms(cub, gx0, gx1, gy0, gy1), he = highPassRms(exp, gx0, gx1, gy0, gy1);
    std::printf("[metric] CT head forehead at 2048^2 (dark-depth-halo), lines at %.2f px: energy linear %.4g, "
                "cubic-slices %.4g (%.3f of linear), export %.4g (%.3f); glabella high-pass cubic-slices %.3f/255, "
                "export %.3f/255 (%.3f)\n",
                period, tl.energy(), tc.energy(), tc.energy() / tl.energy(), te.energy(), te.energy() / tl.energy(), hc, he,
                he / hc);
    EXPECT_GT(tl.peak, 3.0 * tl.neighbours) << "linear shows no lines: the test shows nothing; " << dir;
    EXPECT_GT(tc.energy(), 0.25 * tl.energy()) << "cubic-slices passes: the bound cannot fail; " << dir;
    EXPECT_LE(te.energy(), 0.25 * tl.energy()) << dir;
    EXPECT_LE(he, 0.8 * hc) << dir;
    const std::string ch2 = test::sharedData("nifti_ch2/ch2.nii.gz");
    if (!std::filesystem::exists(ch2)) GTEST_SKIP() << "no " << ch2 << " (../shared/data absent): the MRI's half skipped";
    auto mri = std::make_shared<Volume>(loadVolume(ch2));
    const Scene m = exportWindow(*mri, "", {-1.311, -2.5, 31.096}, 335.718, "cyan-glow");
    const Image mlin = render(mri, m, Reconstruction::Linear, "mri"), mexp = render(mri, m, Reconstruction::Auto, "mri");
    const double ml = highPassRms(mlin, 120, 400, 192, 322), me = highPassRms(mexp, 120, 400, 192, 322);
    std::printf("[metric] MRI forehead at 2048^2 (cyan-glow): high-pass linear %.3f/255, export %.3f/255 (%.3f)\n", ml, me,
                me / ml);
    EXPECT_LE(me, 0.5 * ml) << dir;
}

// GL against the CPU reference with cubic-slices and smooth, and halos (seeds from the cubic values and
// gradients, the crossings between slices), on the anisotropic spheres (1 x 1 x 2: along k) with
// three templates, orthographic and perspective. Metric and bounds of test_halos' HaloGlVsCpu:
// RMSE over RGBA at most 1/255, the largest channel difference at most 0.05. So that agreement
// cannot come from both ignoring the setting, the CPU reference's cubic or smooth frame must differ from
// its linear one by more than the bound (RMSE above 1/255; measured 0.0077 to 0.016, where GL
// and CPU differ by 1e-5).
TEST(Reconstruction, CubicSlicesAndSmoothWithHalosMatchTheCpuReference) {
    auto v = std::make_shared<Volume>(test::makeSpheres({40, 36, 20}, {1, 1, 2}));
    for (Reconstruction rec : {Reconstruction::CubicSlices, Reconstruction::Smooth})
        for (const char* tpl : {"dark-depth-halo", "white-contour", "depth-and-contour"})
            for (bool persp : {false, true}) {
                Scene s = test::sceneFor(*v, 72, 60);
                s.camera.orbit(20, 15);
                s.camera.projection = persp ? Projection::Perspective : Projection::Orthographic;
                s.camera.fitTight(v->extent(), 72.0 / 60.0);
                test::applyTemplate(s, tpl);
                s.render.reconstruction = rec;
                const std::string name = std::string("reconstruction_") + reconstructionName(rec) + "_" + tpl + (persp ? "_persp" : "_ortho");
                const auto r = test::compareGlCpu(v, s, name, 1.0 / 255.0, 0.05);
                Scene lin = s;
                lin.render.reconstruction = Reconstruction::Linear;
                const ImageDifference cl = compareImages(renderCpuReference(*v, s, s.width, s.height),
                                                         renderCpuReference(*v, lin, s.width, s.height));
                std::printf("[metric] %s GL vs CPU rmse=%.6f max=%.5f; CPU against linear rmse=%.5f\n", name.c_str(),
                            r.diff.rmse, r.diff.maxAbs, cl.rmse);
                EXPECT_LE(r.diff.rmse, 1.0 / 255.0) << name << " images in " << r.where;
                EXPECT_LE(r.diff.maxAbs, 0.05) << name << " images in " << r.where;
                EXPECT_GT(cl.rmse, 1.0 / 255.0) << name << ": the setting changes the frame";
            }
}

// Auto resolves per volume for exports: smooth where the slice axis's spacing is at least
// kCubicSlicesAnisotropy (1.3) times both others or where a voxel spans kSmoothVoxelPixels (3)
// pixels of the figure, linear below and where two axes are the coarse ones (the quarter head's
// 3.2 x 3.2 x 1.5); an explicit choice stays; frames of auto are linear (the view).
TEST(Reconstruction, AutoIsSmoothForExportsOfThickSlicesAndLargeFigures) {
    const Volume iso = test::makeSpheres({8, 8, 8}, {1, 1, 1}), thick = test::makeSpheres({8, 8, 8}, {0.96, 0.96, 1.5}),
                 near = test::makeSpheres({8, 8, 8}, {1, 1, 1.25}), sideways = test::makeSpheres({8, 8, 8}, {2, 1, 1}),
                 quarter = test::makeSpheres({8, 8, 8}, {3.2, 3.2, 1.5});
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, quarter), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, sideways), Reconstruction::Smooth);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, iso), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, near), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, thick), Reconstruction::Smooth);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, iso, 2.9), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Auto, iso, 3.0), Reconstruction::Smooth);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::CubicSlices, iso, 8.0), Reconstruction::CubicSlices);
    Camera c;
    c.orthoHeight = 256;  // 1 mm voxels, 2048 pixels on the shorter side: 8 pixels a voxel
    EXPECT_NEAR(voxelPixels(c, iso, 3000, 2048), 8.0, 1e-12);
    c.projection = Projection::Perspective;
    c.fovYDeg = 90;
    c.distance = 128;  // 256 mm across the shorter side at the target
    EXPECT_NEAR(voxelPixels(c, iso, 2048, 4096), 8.0, 1e-9);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::Linear, thick), Reconstruction::Linear);
    EXPECT_EQ(resolveExportReconstruction(Reconstruction::CubicSlices, iso), Reconstruction::CubicSlices);
    EXPECT_EQ(cubicSliceAxis(thick), 2);
    EXPECT_EQ(cubicSliceAxis(sideways), 0);
    Scene s = test::sceneFor(thick, 16, 16);
    EXPECT_EQ(makeFramePlan(s, thick, 16, 16).cubicAxis, -1) << "auto is linear in a frame";
    s.render.reconstruction = Reconstruction::CubicSlices;
    EXPECT_EQ(makeFramePlan(s, thick, 16, 16).cubicAxis, 2);
    EXPECT_FALSE(makeFramePlan(s, thick, 16, 16).smooth);
    s.render.reconstruction = Reconstruction::Smooth;
    EXPECT_TRUE(makeFramePlan(s, thick, 16, 16).smooth);
    EXPECT_EQ(makeFramePlan(s, thick, 16, 16).cubicAxis, -1);
}

// The README's figure: the demo phantom (render/core DemoVolume.cpp) at 512^2, default scene
// without halos. Its skull facing the viewer showed fine concentric rings, at Δs 1/8 as at 0.5
// and strongest without gradient smoothing: the shading normals, not the slicing. The cause was
// the phantom's partial volume, a linear ramp two voxels wide whose kinks at 0 and 1 make the
// smoothed gradient depend on where the surface falls between voxel planes; the phantom's edges
// are now a Gaussian point spread's (erfc, 10-90% over about two voxels, as a CT's). Measure:
// high-pass RMS of the luminance (highPassRms) over a window of the skull below the eye socket,
// rings and the phantom's noise texture; measured 2.61/255 with the ramp, 1.99 with erfc (with no
// gradient smoothing: 6.9, with sigma 2 mm: 1.4, the noise texture); bound 2.3.
TEST(Reconstruction, DemoSkullShowsNoVoxelRings) {
    ReadReport report;
    Scene s = builtinScene("demo", &report);
    auto v = loadSceneVolume(s.volume);
    completeScene(s, report, *v);
    s.halos.clear();
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.render(s, 512, 512);
    const Image im = r.readImage();
    writeImage(test::outputDir("reconstruction") + "/demo_skull_no_halos.png", im);
    const double hp = highPassRms(im, 267, 333, 219, 285);  // bottom-up rows
    std::printf("[metric] demo skull at 512^2 without halos: high-pass RMS %.3f/255 (bound 2.3)\n", hp);
    EXPECT_LE(hp, 2.3);
}

} // namespace
