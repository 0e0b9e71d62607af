// Stored reference images (tests/baselines/*.png, remade by scripts/make-baselines.sh) against
// today's GL renderer and the double-precision CPU reference. GL against CPU cannot catch a
// mistake both share: both read FramePlan and FrameSetup, so a wrong slice spacing or halo width
// renders wrong in both and they still agree. A stored image was made before the mistake.
//
// Each PNG (16 bits a channel, so storing rounds by 1/131070 at most) holds the scene it was
// rendered from (its metadata); the test reads that scene, renders it again at its size with GL
// and with the CPU reference, and compares with compareImages. Metric: RMSE over the RGBA
// channels at most kMaxRmse (0.25/255) and the largest channel difference at most kMaxAbs
// (0.04). Why: measured on these 13 images (llvmpipe, Debian 12's Mesa), GL reproduces its
// baseline to RMSE 6e-6 and max 1e-5 (the 16-bit rounding), alike with LP_NUM_THREADS=1 and
// with LP_NATIVE_VECTOR_WIDTH=128 (the SSE code an older CPU gets); the CPU reference, an
// independent implementation in double precision, is within RMSE 4.3e-5 and max 0.0058. The
// bounds are 20 times and 7 times that spread; a plan both share that takes a fifth off every
// halo's spread moves the demo by RMSE 0.010 and max 0.133, and GL-vs-CPU passes (tests/README.md).
#include "TestUtil.h"

#include <algorithm>
#include <set>

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

constexpr double kMaxRmse = 0.25 / 255.0;
constexpr double kMaxAbs = 0.04;

namespace fs = std::filesystem;

std::vector<std::string> baselineNames() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(HALO_BASELINES))
        if (e.path().extension() == ".png") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

struct Baseline {
    Image stored;
    Scene scene;
    std::shared_ptr<Volume> volume;
};

Baseline loadBaseline(const std::string& name) {
    const std::string path = std::string(HALO_BASELINES) + "/" + name + ".png";
    Baseline b;
    std::string json;
    b.stored = readImage(path, &json);
    if (json.empty()) throw InputError(path + ": holds no scene (HaloStudio:Scene); remake it with scripts/make-baselines.sh");
    b.scene = sceneFromJson(json, path, HALO_BASELINES);
    // The baselines share their phantom: generated (or loaded) once.
    static std::map<std::string, std::shared_ptr<Volume>> volumes;
    const VolumeSource& src = b.scene.volume;
    auto& v = volumes[src.path.empty() ? "demo:" + std::to_string(src.demoSize) : src.path];
    if (!v) v = loadSceneVolume(b.scene.volume);
    b.volume = v;
    return b;
}

// Writes the three images under HALO_TEST_OUTPUT/baseline_<name>_<what> when a bound fails.
std::string reportFailure(const std::string& name, const std::string& what, const Image& stored,
                          const Image& now) {
    const std::string dir = test::outputDir("baseline_" + name + "_" + what);
    writeImage(dir + "/stored.png", stored, {});
    writeImage(dir + "/" + what + ".png", now, {});
    writeImage(dir + "/diff.png", differenceImage(now, stored), {});
    return dir;
}

void expectClose(const std::string& name, const std::string& what, const Image& stored, const Image& now) {
    ASSERT_EQ(now.width, stored.width) << name;
    ASSERT_EQ(now.height, stored.height) << name;
    const ImageDifference d = compareImages(now, stored);
    std::printf("[metric] baseline %s %s rmse=%.6f max=%.5f ssim=%.5f\n", name.c_str(), what.c_str(), d.rmse,
                d.maxAbs, d.ssim);
    ::testing::Test::RecordProperty(what + "_rmse", std::to_string(d.rmse));
    ::testing::Test::RecordProperty(what + "_max", std::to_string(d.maxAbs));
    if (d.rmse <= kMaxRmse && d.maxAbs <= kMaxAbs) return;
    const std::string dir = reportFailure(name, what, stored, now);
    EXPECT_LE(d.rmse, kMaxRmse) << name << " (" << what << ") against its baseline; images in " << dir;
    EXPECT_LE(d.maxAbs, kMaxAbs) << name << " (" << what << ") at " << d.maxX << "," << d.maxY
                                 << "; images in " << dir;
}

class Baselines : public ::testing::TestWithParam<std::string> {};

TEST_P(Baselines, GlMatchesStoredImage) {
    Baseline b = loadBaseline(GetParam());
    Renderer& r = test::renderer();
    if (r.volume() != b.volume.get()) r.setVolume(b.volume);
    r.render(b.scene, b.scene.width, b.scene.height);
    expectClose(GetParam(), "gl", b.stored, r.readImage());
}

TEST_P(Baselines, CpuReferenceMatchesStoredImage) {
    Baseline b = loadBaseline(GetParam());
    expectClose(GetParam(), "cpu", b.stored, renderCpuReference(*b.volume, b.scene, b.scene.width, b.scene.height));
}

INSTANTIATE_TEST_SUITE_P(Stored, Baselines, ::testing::ValuesIn(baselineNames()), [](const auto& info) {
    std::string n = info.param;
    std::replace(n.begin(), n.end(), '-', '_');
    return n;
});

// The set is complete: the demo with and without its halos and every built-in template, so a
// new template comes with its image (scripts/make-baselines.sh).
TEST(BaselineSet, EveryTemplateHasOne) {
    const auto names = baselineNames();
    const std::set<std::string> have(names.begin(), names.end());
    std::vector<std::string> want = builtinPresetNames();
    want.push_back("demo");
    want.push_back("demo-no-halos");
    for (const auto& w : want) EXPECT_TRUE(have.count(w)) << HALO_BASELINES << "/" << w << ".png is missing";
}

// What the images show differs: halos change the demo visibly, so a renderer that dropped the
// halos (or drew nothing) could not match both demo baselines.
TEST(BaselineSet, HalosChangeTheImage) {
    const Baseline with = loadBaseline("demo"), without = loadBaseline("demo-no-halos");
    const ImageDifference d = compareImages(with.stored, without.stored);
    std::printf("[metric] baseline demo vs demo-no-halos rmse=%.6f\n", d.rmse);
    EXPECT_GT(d.rmse, 10 * kMaxRmse);
}

} // namespace
