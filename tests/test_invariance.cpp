// The halo's appearance must not depend on M or the sample distance beyond the depth accuracy M
// trades (docs/halo-pipeline.md, "Decisions"). Metric: RMSE over RGBA between the two settings, and
// SSIM of the luminance; bounds below. Checked on the demo and on the UNC CT head.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/SceneIO.h"

using namespace halo;

namespace {

// The volume rendering itself changes with the sample distance (measured: RMSE 0.008 to 0.011
// without halos between 0.25 and 1 on these scenes); the bound for halos is that plus what the
// halos may add. M changes only the depth at which halos take effect.
constexpr double kMaxRmseM = 0.04;          // M = 1 vs M = 8
constexpr double kMaxHaloRmseStep = 0.04;   // added to the no-halo difference, 0.25 vs 1
constexpr double kMinSsimM = 0.97;
constexpr double kMinSsimStep = 0.92;

Image renderWith(const std::shared_ptr<Volume>& v, Scene s, int m, double ds) {
    s.haloSettings.slicesPerGeneration = m;
    s.haloSettings.generations = 0;  // M as given, not paced by depth
    s.render.sampleDistance = ds;
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    r.render(s, s.width, s.height);
    return r.readImage();
}

void checkInvariance(const std::shared_ptr<Volume>& v, const std::string& name, const std::string& preset) {
    Scene s = test::sceneFor(*v, 112, 112);
    s.camera.orbit(25, 10);
    s.camera.fitTight(v->extent(), 1.0);
    test::applyTemplate(s, preset);
    const Image m1 = renderWith(v, s, 1, 0.5), m8 = renderWith(v, s, 8, 0.5);
    const Image fine = renderWith(v, s, 4, 0.25), coarse = renderWith(v, s, 4, 1.0);
    const auto dm = compareImages(m1, m8), ds = compareImages(fine, coarse);
    Scene plain = s;
    plain.halos.clear();
    const auto base = compareImages(renderWith(v, plain, 4, 0.25), renderWith(v, plain, 4, 1.0));
    std::printf("[metric] %s without halos: ds0.25 vs ds1 rmse=%.4f ssim=%.4f\n", name.c_str(), base.rmse, base.ssim);
    std::printf("[metric] %s %s: M1 vs M8 rmse=%.4f max=%.3f ssim=%.4f; ds0.25 vs ds1 rmse=%.4f max=%.3f ssim=%.4f\n",
                name.c_str(), preset.c_str(), dm.rmse, dm.maxAbs, dm.ssim, ds.rmse, ds.maxAbs, ds.ssim);
    const std::string dir = test::outputDir("invariance_" + name + "_" + preset);
    {  // always written: the test's note lists them for a look
        writeImage(dir + "/m1.png", m1);
        writeImage(dir + "/m8.png", m8);
        writeImage(dir + "/ds025.png", fine);
        writeImage(dir + "/ds1.png", coarse);
    }
    EXPECT_LE(dm.rmse, kMaxRmseM) << dir;
    EXPECT_LE(ds.rmse, base.rmse + kMaxHaloRmseStep) << dir;
    EXPECT_GE(dm.ssim, kMinSsimM) << dir;
    EXPECT_GE(ds.ssim, kMinSsimStep) << dir;
    // The scenes' default cadence, generations paced by depth (FramePlan.cpp,
    // slicesPerGeneration: M 2 on the 96^3 demo, 4 to 5 on the CT head), against the M = 4 of
    // files before version 17, within the bounds of M = 1 against M = 8.
    Scene paced = s;
    paced.haloSettings.generations = HaloSharedSettings{}.generations;
    Renderer& r = test::renderer();
    const FrameStats ps = r.render(paced, paced.width, paced.height);
    const Image pacedImage = r.readImage();  // before the M = 4 frame replaces it
    const Image m4 = renderWith(v, s, 4, 0.5);
    const auto dp = compareImages(pacedImage, m4);
    std::printf("[metric] %s %s: paced by depth (M %d, %d generations) vs M4 rmse=%.4f max=%.3f ssim=%.4f\n",
                name.c_str(), preset.c_str(), slicesPerGeneration(paced.haloSettings, ps.slices), ps.chunks, dp.rmse, dp.maxAbs, dp.ssim);
    EXPECT_LE(dp.rmse, kMaxRmseM) << dir;
    EXPECT_GE(dp.ssim, kMinSsimM) << dir;
    // The halos are there at all: without them the image differs clearly (contour halos cover
    // few pixels: measured 0.0077 for directional-shadow on the demo, more for the others).
    EXPECT_GT(compareImages(renderWith(v, plain, 4, 0.5), renderWith(v, s, 4, 0.5)).rmse, 0.005);
}

TEST(Invariance, Demo) {
    auto v = std::make_shared<Volume>(makeDemoVolume(96));
    for (const char* p : {"dark-depth-halo", "directional-shadow", "cyan-glow"}) checkInvariance(v, "demo", p);
}

TEST(Invariance, CtHead) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr");
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    for (const char* p : {"dark-depth-halo", "directional-shadow"}) checkInvariance(v, "cthead", p);
}

} // namespace

// Stripes: the default settings (sample distance 0.5, the template's M, one seed sample a slice
// and the seed crossings between slices) against the converged render (0.125, M = 1), on the
// stripe measure (halo/Image.h), which thin lines cannot hide from, relative to the same pair
// without halos. The goal is 1.5 times the no-halo pair, and every template meets it on the CT
// head and the MRI, and all but cartoon on the demo (128^2, volumes at half resolution; measured
// 2026-12-20, factors demo / CT head / MRI):
//   dark-depth-halo 1.09 / 1.02 / 0.99, white-contour 1.16 / 1.28 / 1.08,
//   cyan-glow 1.21 / 0.96 / 1.00, directional-shadow 1.03 / 1.00 / 0.99,
//   depth-and-contour 1.19 / 1.15 / 1.05, cartoon 4.10 / 0.90 / 0.47.
// 2026-12-24, templates tuned to their promises (tests/test_template_promises.cpp): cartoon
// (contour step 0.22 to 0.34, white halo 0.4) 1.93 / 1.42 / 0.65; directional-shadow, now
// emissive, 1.02 / 1.00 / 0.99.
// Cartoon on the demo (3.07 with alpha 0.125): the black contour is a threshold (0.40 to 0.46) on
// the field, and at the phantom's smooth silhouettes the seed grows with the gradient a grazing
// ray crosses instead of saturating at once, so where the line falls follows the depth steps at
// which the generations (chunks of M 2 x 0.5 voxel) take effect: the difference is the outlines
// of the sphere and the eyes shifted by a pixel. Its bound is a regression bound, 4.10 plus 10%.
// Since 2026-12-20 the templates take alpha = 1 on the gradient magnitude (was 0.125, with which
// the CT's noise seeded a contour wherever the gradient along the ray changed sign: CT head
// white-contour 2.71 and cartoon 2.59) and the depth window's mix counts the due field whole (was
// a linear mix of it with the next: white-contour 2.86, cartoon 2.91 on the CT head).
// Earlier history (docs/halo-pipeline.md, "Seed crossings" and after): with three seed samples a
// slice and no crossings (the defaults before) the largest factors were 2.92, 7.72, 2.31, 2.08,
// 3.55 and 9.13; smoothed gradients (the default since scene version 5) lowered every measure on
// the CT head, the no-halo pair most (9.92 -> 4.56/255).
namespace {

double stripeFactor(const std::string& scan, const std::string& preset) {
    if (scan == "demo" && preset == "cartoon") return 4.5;
    return 1.5;
}
constexpr double kStripeSlack = 1.0;  // 1/255 for quantisation at these sizes

void checkStripes(const std::shared_ptr<Volume>& v, const std::string& name, const std::string& orient,
                  const std::vector<std::string>& presets) {
    Scene s = test::sceneFor(*v, 128, 128);
    // Without surface sub-samples (on by default since scene version 11): they take the rings
    // out of the no-halo pair, the yardstick (CT head 5.21 -> 0.96/255), and not the halos'
    // sampling, whose seeds stay at the slice samples; the bounds below were set against the
    // colour sampled once a slice. With them every template's own measure fell or stayed
    // (CT head, 2026-12-20: dark-depth-halo 7.41 -> 4.83, white-contour 14.09 -> 12.52,
    // cyan-glow 7.36 -> 5.53, directional-shadow 6.21 -> 3.16, depth-and-contour 8.71 -> 6.91,
    // cartoon 21.86 -> 22.55).
    s.render.surfaceSubsamples = 1;
    s.volume.orientation = orient;
    s.camera.setStandardView(StandardView::Anterior, v->extent(), sceneAxes(s, *v));
    s.camera.orbit(20, 10);
    s.camera.fitTight(v->extent(), 1.0, sceneAxes(s, *v));
    Scene plain = s;
    const double base = stripeMeasure(renderWith(v, plain, 4, 0.5), renderWith(v, plain, 1, 0.125));
    std::printf("[metric] %s without halos: stripe %.2f/255 (default vs converged)\n", name.c_str(), base);
    for (const auto& p : presets) {
        Scene h = s;
        test::applyTemplate(h, p);
        const int m = h.haloSettings.slicesPerGeneration;
        const Image def = renderWith(v, h, m, 0.5), conv = renderWith(v, h, 1, 0.125);
        const double st = stripeMeasure(def, conv);
        std::printf("[metric] %s %s: stripe %.2f/255 (%.2fx the no-halo pair)\n", name.c_str(), p.c_str(), st, st / base);
        const std::string dir = test::outputDir("stripes_" + name + "_" + p);
        writeImage(dir + "/default.png", def);
        writeImage(dir + "/converged.png", conv);
        EXPECT_LE(st, stripeFactor(name, p) * base + kStripeSlack) << name << " " << p << ": images in " << dir;
    }
}

const std::vector<std::string> kStripePresets = {"dark-depth-halo", "white-contour", "cyan-glow", "directional-shadow",
                                                 "depth-and-contour", "cartoon"};

} // namespace

TEST(Stripes, Demo) {
    auto v = std::make_shared<Volume>(makeDemoVolume(96));
    checkStripes(v, "demo", "", kStripePresets);
}

TEST(Stripes, CtHead) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr");
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    checkStripes(v, "cthead", "LPI", kStripePresets);
}

TEST(Stripes, MriWithSkull) {
    auto v = test::sharedScan("nifti_ch2/ch2.nii.gz");
    if (!v) GTEST_SKIP() << "no " << test::sharedData("nifti_ch2/ch2.nii.gz") << " (../shared/data absent)";
    checkStripes(v, "mri", "", kStripePresets);
}

// Seed crossings: the contour a ray grazes between two slices seeds at the crossing, so contour
// halos at the default sample distance come out as they do converged. On the demo with the
// sharpest contour template, M = 1 (so only the sampling differs), the stripe measure of
// Δs 0.5 against 0.125 with the crossings is well below that without them (measured 2026-12-17:
// 3.77 against 20.18/255; without them the eye opening's contour is broken at Δs 0.5), and the
// crossings change the image (25.7/255 at Δs 0.5: they are not a no-op).
namespace {
// The demo at 128^2, turned a little, with template `name`.
Scene demoWithTemplate(const Volume& v, const std::string& name) {
    Scene s = test::sceneFor(v, 128, 128);
    s.camera.orbit(20, 10);
    s.camera.fitTight(v.extent(), 1.0);
    test::applyTemplate(s, name);
    return s;
}
} // namespace

TEST(SeedCrossings, ContoursDoNotDependOnWhereSlicesFall) {
    auto v = std::make_shared<Volume>(makeDemoVolume(96));
    Scene s = demoWithTemplate(*v, "white-contour");
    Scene off = s;
    off.render.seedCrossings = false;
    ASSERT_TRUE(s.render.seedCrossings);
    const Image onCoarse = renderWith(v, s, 1, 0.5), onFine = renderWith(v, s, 1, 0.125);
    const Image offCoarse = renderWith(v, off, 1, 0.5), offFine = renderWith(v, off, 1, 0.125);
    const double on = stripeMeasure(onCoarse, onFine), without = stripeMeasure(offCoarse, offFine);
    const double change = stripeMeasure(onCoarse, offCoarse);
    std::printf("[metric] white-contour on the demo, ds 0.5 vs 0.125 (M 1): stripe %.2f/255 with the seed crossings, "
                "%.2f/255 without; crossings vs none at ds 0.5: %.2f/255\n", on, without, change);
    const std::string dir = test::outputDir("seed_crossings");
    writeImage(dir + "/with_ds05.png", onCoarse);
    writeImage(dir + "/with_ds0125.png", onFine);
    writeImage(dir + "/without_ds05.png", offCoarse);
    writeImage(dir + "/without_ds0125.png", offFine);
    EXPECT_LT(on, 0.6 * without) << dir;
    EXPECT_GT(change, 5.0) << dir;
}

// Emissive halos that grow in the same chunk are composited together, as media mixed over the
// chunk (docs/halo-pipeline.md, "Update"), so the order of the halo list does not change the
// figure. Cartoon (a black contour and a white smooth halo, both emissive, growing at the same
// silhouettes) with its two halos swapped, M 8 so that a chunk holds much of both halos' growth:
// GL and the CPU reference each give the same image either way (measured: max 0, the sums
// commute). Composited one after the other in list order (before 2026-12-18) the two orders
// differed by up to 0.705 (GL, 128^2) and 0.725 (CPU, 48^2) on this scene.
TEST(EmissiveMix, HaloOrderDoesNotChangeTheFigure) {
    auto v = std::make_shared<Volume>(makeDemoVolume(96));
    Scene s = demoWithTemplate(*v, "cartoon");
    ASSERT_EQ(s.halos.size(), 2u);
    ASSERT_TRUE(s.halos[0].type == HaloType::Emissive && s.halos[1].type == HaloType::Emissive);
    Scene swapped = s;
    std::swap(swapped.halos[0], swapped.halos[1]);
    const Image a = renderWith(v, s, 8, 0.5), b = renderWith(v, swapped, 8, 0.5);
    const auto gl = compareImages(a, b);
    Scene small = s, smallSwapped = swapped;
    for (Scene* x : {&small, &smallSwapped}) {
        x->width = x->height = 48;
        x->haloSettings.slicesPerGeneration = 8;
        x->haloSettings.generations = 0;
    }
    const auto cpu = compareImages(renderCpuReference(*v, small, 48, 48), renderCpuReference(*v, smallSwapped, 48, 48));
    Scene plain = s;
    plain.halos.clear();
    const double halos = compareImages(renderWith(v, plain, 8, 0.5), a).maxAbs;
    std::printf("[metric] cartoon, its halos swapped (M 8): GL max %.2e, CPU max %.2e; the halos change the image by %.3f\n",
                gl.maxAbs, cpu.maxAbs, halos);
    const std::string dir = test::outputDir("emissive_mix");
    writeImage(dir + "/listed.png", a);
    writeImage(dir + "/swapped.png", b);
    EXPECT_LE(gl.maxAbs, 1e-5) << dir;
    EXPECT_LE(cpu.maxAbs, 1e-9);
    EXPECT_GT(halos, 0.3) << "the halos are there at all";
}

// Seed sub-steps with the crossings (RenderSettings::seedSubsteps > 1): the sub-steps lie on the
// segment before each slice sample, in ray order, and the crossings are looked for between every
// two consecutive points, so the seed image S at Δs 0.5 with 4 sub-steps is that of Δs 0.125.
// Before (2026-12-20), the sub-steps were extra points around each sample while the crossings were
// looked for only between the slice samples: a pair of sign changes of the gradient along the ray
// within one step (the CT's noise in translucent tissue) went unseen, and 4 sub-steps left S's
// stripe measure against Δs 0.125 where it was without them (CT head, white-contour, 128^2:
// 5.78 against 5.87/255; with them in ray order 0.64; with the template's alpha of 1 since
// 2026-12-20, whose seeds leave most of that noise out, 2.80 against 0.34). Metric: the stripe measure of S's first
// channel drawn as an image (1 - S over white), M 4, no tile termination (S behind opaque pixels).
TEST(SeedSubsteps, WithTheCrossingsTheSeedsConverge) {
    auto v = test::sharedScan("cthead_unc/CThead.nhdr");
    if (!v) GTEST_SKIP() << "no " << test::sharedData("cthead_unc/CThead.nhdr") << " (../shared/data absent)";
    Scene s = test::sceneFor(*v, 128, 128);
    s.volume.orientation = "LPI";
    s.camera.setStandardView(StandardView::Anterior, v->extent(), sceneAxes(s, *v));
    s.camera.orbit(20, 10);
    s.camera.fitTight(v->extent(), 1.0, sceneAxes(s, *v));
    test::applyTemplate(s, "white-contour");
    ASSERT_TRUE(s.render.seedCrossings);
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    RenderOptions ro;
    ro.tileTermination = false;
    auto seeds = [&](double ds, int substeps) {
        Scene t = s;
        t.haloSettings.slicesPerGeneration = 4;
        t.haloSettings.generations = 0;
        t.render.sampleDistance = ds;
        t.render.seedSubsteps = substeps;
        r.render(t, 128, 128, ro);
        const HaloBuffers b = r.readHaloBuffers();
        Image im(128, 128);
        for (std::size_t i = 0; i < std::size_t(128 * 128); ++i) {
            for (int c = 0; c < 3; ++c) im.pixels[i * 4 + c] = 1.0f - b.seed[i * 4];
            im.pixels[i * 4 + 3] = 1.0f;
        }
        return im;
    };
    const Image fine = seeds(0.125, 1), one = seeds(0.5, 1), four = seeds(0.5, 4);
    const double without = stripeMeasure(one, fine), with = stripeMeasure(four, fine);
    std::printf("[metric] CT head white-contour, S at ds 0.5 vs 0.125: stripe %.2f/255 with 4 seed sub-steps, "
                "%.2f/255 with 1\n", with, without);
    const std::string dir = test::outputDir("seed_substeps");
    writeImage(dir + "/seeds_ds05_1.png", one);
    writeImage(dir + "/seeds_ds05_4.png", four);
    writeImage(dir + "/seeds_ds0125.png", fine);
    EXPECT_GT(without, 2.0) << "the coarse seeds differ at all: " << dir;
    EXPECT_LT(with, 0.25 * without) << dir;
}
