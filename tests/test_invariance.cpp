// The halo's appearance must not depend on M or the sample distance beyond the depth accuracy M
// trades (ALGORITHM.md, "Invariance"). Metric: RMSE over RGBA between the two settings, and
// SSIM of the luminance; bounds below. Checked on the demo and on the UNC CT head.
#include "TestUtil.h"

#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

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
    applyPreset(s, builtinPreset(preset));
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
    // The halos are there at all: without them the image differs clearly.
    EXPECT_GT(compareImages(renderWith(v, plain, 4, 0.5), renderWith(v, s, 4, 0.5)).rmse, 0.01);
}

TEST(Invariance, Demo) {
    auto v = std::make_shared<Volume>(makeDemoVolume(96));
    for (const char* p : {"dark-depth-halo", "directional-shadow", "cyan-glow"}) checkInvariance(v, "demo", p);
}

TEST(Invariance, CtHead) {
    const std::string path = test::sharedData("cthead_unc/CThead.nhdr");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (../shared/data absent)";
    LoadOptions o;
    o.downsample = 2;
    auto v = std::make_shared<Volume>(loadVolume(path, o));
    for (const char* p : {"dark-depth-halo", "directional-shadow"}) checkInvariance(v, "cthead", p);
}

} // namespace
