// Slicer's CT-Bone and CT-Muscle on a CT in Hounsfield units (issue 40's "done when"). The shared
// data hold no CT in HU, so the CT is our body phantom's trunk (scripts/make-body-phantom.py,
// pelvis to the top of the thorax, 4 mm voxels), written at build time as NIfTI stored as HU + 1024
// with scl_inter -1024: read through the readers' rescale, as a scanner's series is. The UNC CT
// head is used as well with an offset that is an assumption (scripts/cthead-hu.py), which the
// test checks against its histogram first. Renders go to test-output/transfer-functions/.
#include "SlicerPresets.h"
#include "TestUtil.h"

#include "halo/SceneIO.h"
#include "halo/TransferFunctionIO.h"
#include "halo/VolumeIO.h"

#include <filesystem>

namespace fs = std::filesystem;
using namespace halo;

namespace {

// The phantom's tissues in HU (make-body-phantom.py: stored value - 1024).
constexpr double kAir = -1000, kLung = -800, kFat = -100, kSoft = 40, kContrast = 300, kBone = 800, kCortex = 1500;

std::vector<TransferFunctionPreset> slicerPresets() {
    return parseTransferFunctions(test::kSlicerPresetsXml, TransferFunctionFormat::SlicerPresetsXml, "presets.xml");
}

// The file a build step made, or "" (no Python, or no shared data for the CT head).
std::string built(const char* path) { return fs::exists(path) ? path : ""; }
#ifdef HALO_TRUNK_HU
const std::string kTrunk = built(HALO_TRUNK_HU);
#else
const std::string kTrunk;
#endif
#ifdef HALO_CTHEAD_HU
const std::string kCtHead = built(HALO_CTHEAD_HU);
#else
const std::string kCtHead;
#endif

std::shared_ptr<Volume> load(const std::string& path, int downsample = 1) {
    LoadOptions o;
    o.downsample = downsample;
    return std::make_shared<Volume>(loadVolume(path, o));
}

double lerp(double x, double x0, double y0, double x1, double y1) { return y0 + (y1 - y0) * (x - x0) / (x1 - x0); }

// Chromaticity r/(r+g+b), g/(r+g+b): what white light's shading keeps of a colour.
glm::dvec2 chroma(glm::dvec3 c) { return glm::dvec2(c.r, c.g) / std::max(c.r + c.g + c.b, 1e-9); }

// A render of `name` on v from the front, specular off (so a pixel's chromaticity is its
// colours'); the share of the figure's opaque pixels (alpha > 0.9) whose chromaticity lies
// nearer the preset's colour at `boneHu` than at `softHu` (projected on the line between them).
double boneShare(const std::shared_ptr<Volume>& v, const std::string& name, double softHu, double boneHu,
                 const std::string& png, int w, int h) {
    Scene s = test::sceneFor(*v, w, h);
    s.halos.clear();
    applyTransferFunction(pickTransferFunction(slicerPresets(), name, "presets.xml"), *v, s);
    s.render.lighting.specular = 0;
    s.render.transparentBackground = true;  // the figure's pixels are those with alpha
    test::renderer().setVolume(v);
    test::renderer().render(s, w, h);
    const Image img = test::renderer().readImage();
    writeImage(test::outputDir("transfer-functions") + "/" + png, img);
    const glm::dvec2 soft = chroma(glm::dvec3(s.transferFunction.evaluate(v->normalized(softHu))));
    const glm::dvec2 bone = chroma(glm::dvec3(s.transferFunction.evaluate(v->normalized(boneHu))));
    int body = 0, boneLike = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* p = img.at(x, y);
            if (p[3] < 0.9f) continue;
            ++body;
            const glm::dvec2 c = chroma({p[0], p[1], p[2]});
            boneLike += glm::dot(c - soft, bone - soft) / glm::dot(bone - soft, bone - soft) > 0.5;
        }
    const double share = body ? double(boneLike) / body : 0.0;
    std::printf("%s on %s: %d opaque pixels, %.3f bone-coloured\n", name.c_str(), png.c_str(), body, share);
    return share;
}

} // namespace

// The phantom read through the rescale is in HU: air -1000 (stored 24), cortex 1500, and each
// tissue at its value at a point inside it. Without the rescale the minimum would be 24.
TEST(HuPhantom, ReadsInHounsfieldUnitsThroughTheRescale) {
    if (kTrunk.empty()) GTEST_SKIP() << "no trunk phantom (python3 makes it at build time: scripts/make-body-phantom.py)";
    const auto v = load(kTrunk);
    EXPECT_EQ(v->dims(), glm::ivec3(128, 128, 210));
    EXPECT_EQ(v->minValue(), kAir);
    EXPECT_EQ(v->maxValue(), kCortex);  // the femurs' cortex at the bottom slices
    EXPECT_EQ(v->value(2, 2, 100), kAir);    // outside the body
    EXPECT_EQ(v->value(64, 64, 100), kSoft);  // the abdomen's middle
}

// Done when (issue 40): CT-Bone sampled from our transfer function on the HU CT is 0 below
// -16 HU and above 0.7 at 641 HU; every air, lung and fat voxel of the phantom is clear, its bone
// above 0.7. CT-Muscle: fat a faint veil, soft tissue (muscle) well opaque, each at the curve's
// own linear interpolation between its stated points (metric: absolute opacity, 1e-9).
TEST(HuPhantom, SlicerCtBoneAndMuscleOnTheHuCt) {
    if (kTrunk.empty()) GTEST_SKIP() << "no trunk phantom (python3 makes it at build time: scripts/make-body-phantom.py)";
    const auto v = load(kTrunk);
    Scene bone, muscle;
    applyTransferFunction(pickTransferFunction(slicerPresets(), "CT-Bone", "presets.xml"), *v, bone);
    applyTransferFunction(pickTransferFunction(slicerPresets(), "CT-Muscle", "presets.xml"), *v, muscle);
    auto alpha = [&](const Scene& s, double hu) { return s.transferFunction.evaluate(v->normalized(hu)).a; };
    for (double hu = -1000; hu < -16.4458; hu += 7.5) ASSERT_EQ(alpha(bone, hu), 0.0) << hu << " HU";
    EXPECT_EQ(alpha(bone, -16.5), 0.0);
    EXPECT_GT(alpha(bone, 641.385), 0.7);
    for (double hu : {kAir, kLung, kFat}) EXPECT_EQ(alpha(bone, hu), 0.0) << hu << " HU";
    EXPECT_NEAR(alpha(bone, kSoft), lerp(kSoft, -16.4458, 0, 641.385, 0.715686), 1e-9);
    EXPECT_GT(alpha(bone, kBone), 0.7);
    for (double hu : {kAir, kLung}) EXPECT_EQ(alpha(muscle, hu), 0.0) << hu << " HU";
    EXPECT_NEAR(alpha(muscle, kFat), lerp(kFat, -155.407, 0, 217.641, 0.676471), 1e-9);
    EXPECT_NEAR(alpha(muscle, kSoft), lerp(kSoft, -155.407, 0, 217.641, 0.676471), 1e-9);
    EXPECT_NEAR(alpha(muscle, kContrast), lerp(kContrast, 217.641, 0.676471, 419.736, 0.833333), 1e-9);
    EXPECT_LT(alpha(muscle, kFat), 0.15);
    EXPECT_GT(alpha(muscle, kSoft), 0.3);
}

// Renders that show bone and muscle (metric: the share of the figure's pixels coloured nearer the
// preset's 800 HU colour than its 40 HU colour; measured 0.27 and 0.11 when written). CT-Bone: the
// fat is clear and the soft tissue a red veil, so the ribs, the pelvis, the spine and the femurs'
// heads show: above 0.2 of the figure. CT-Muscle: the soft tissue is opaque under a veil of fat, the
// figure is the muscle's surface, with only the ribs (2 mm under the phantom's surface) showing
// through: below 0.16, and under half of CT-Bone's.
// And the CT-Bone frame against the CPU reference at 96 x 128 (RMSE 1/255, largest 0.08, as
// test_gl_vs_cpu).
TEST(HuPhantom, RendersShowBoneAndMuscle) {
    if (kTrunk.empty()) GTEST_SKIP() << "no trunk phantom (python3 makes it at build time: scripts/make-body-phantom.py)";
    const auto v = load(kTrunk);
    const double bone = boneShare(v, "CT-Bone", kSoft, kBone, "trunk-CT-Bone.png", 192, 256);
    const double muscle = boneShare(v, "CT-Muscle", kSoft, kBone, "trunk-CT-Muscle.png", 192, 256);
    EXPECT_GT(bone, 0.2);
    EXPECT_LT(muscle, 0.16);
    EXPECT_GT(bone, 2 * muscle);
    Scene s = test::sceneFor(*v, 96, 128);
    s.halos.clear();
    applyTransferFunction(pickTransferFunction(slicerPresets(), "CT-Bone", "presets.xml"), *v, s);
    const auto c = test::compareGlCpu(v, s, "hu_phantom_ct_bone", 1.0 / 255.0, 0.08);
    std::printf("CT-Bone on the trunk, GL against the CPU reference: RMSE %.5f, largest %.4f\n", c.diff.rmse, c.diff.maxAbs);
    EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
    EXPECT_LE(c.diff.maxAbs, 0.08) << c.where;
}

// The CT head in assumed HU (stored - 1024, scripts/cthead-hu.py): the assumption holds only if
// its histogram's air peak lies near -1000 HU and its soft-tissue peak within brain and scalp's
// +20..+80 HU (checked, 1 HU bins; measured -999 and +51). Then CT-Bone shows the skull (share
// bone-coloured as above, against the colours at 50 and 1000 HU: above 0.35, measured 0.51) and
// CT-Muscle the scalp and face, with the teeth's metal streaks (below 0.15, measured 0.08).
TEST(HuPhantom, CtHeadWithAnAssumedOffset) {
    if (kCtHead.empty()) GTEST_SKIP() << "no CT head in HU (needs the shared data and python3 at build time)";
    const auto v = load(kCtHead);  // at full resolution: 1 mm voxels, where our opacity unit is Slicer's (below)
    EXPECT_EQ(v->minValue(), -1024);
    std::vector<std::size_t> counts(4300, 0);  // -1024 .. 3275 HU
    const glm::ivec3 d = v->dims();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) ++counts[std::size_t(std::lround(v->value(i, j, k)) + 1024)];
    auto peak = [&](int lo, int hi) {
        int best = lo;
        for (int hu = lo; hu <= hi; ++hu)
            if (counts[std::size_t(hu + 1024)] > counts[std::size_t(best + 1024)]) best = hu;
        return best;
    };
    const int air = peak(-1024, -500), soft = peak(-200, 300);
    std::printf("CT head in assumed HU: air peak %d HU, soft-tissue peak %d HU\n", air, soft);
    EXPECT_NEAR(air, -1000, 30);
    EXPECT_GE(soft, 20);
    EXPECT_LE(soft, 80);
    EXPECT_GT(boneShare(v, "CT-Bone", 50, 1000, "cthead-CT-Bone.png", 256, 256), 0.35);
    EXPECT_LT(boneShare(v, "CT-Muscle", 50, 1000, "cthead-CT-Muscle.png", 256, 256), 0.15);
}
