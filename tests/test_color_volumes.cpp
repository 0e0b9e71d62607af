// Colour volumes (RGB cryosections, secondary captures): the GL renderer against the CPU
// reference with the volume's own colours, with and without halos; the transfer function's
// colours when the scene turns the volume's off; and that scalar volumes leave colour out of the
// plan (and so of the slab shader: the VOLUME_COLORS define). Metric as in test_halos.cpp: RMSE
// over RGBA at most 1/255, largest channel difference at most 0.05.
#include "TestUtil.h"

#include "halo/Error.h"
#include "halo/FramePlan.h"

#include <cmath>

using namespace halo;

namespace {

constexpr double kMaxRmse = 1.0 / 255.0;
constexpr double kMaxAbs = 0.05;
const glm::dvec3 kWhite(1, 1, 1), kBlue(0.2, 0.4, 1), kOrange(1, 0.8, 0.3);

// Three overlapping balls in red, green and blue-white on black, with soft edges (a cryosection
// stands in its embedding medium), and a faint noise; the scalar values are the luminance.
std::shared_ptr<Volume> colorBalls() {
    static std::shared_ptr<Volume> v = [] {
        const glm::ivec3 d(40, 36, 30);
        auto vol = std::make_shared<Volume>(d, VoxelType::UInt8, glm::dvec3(1, 1, 1.5));
        std::vector<std::uint8_t> rgb(3 * vol->voxelCount());
        const glm::dvec3 centres[3] = {{13, 14, 12}, {26, 20, 15}, {20, 12, 20}};
        const double radii[3] = {9, 8, 6};
        const glm::dvec3 colours[3] = {{220, 40, 30}, {40, 200, 60}, {150, 170, 250}};
        std::size_t n = 0;
        for (int k = 0; k < d.z; ++k)
            for (int j = 0; j < d.y; ++j)
                for (int i = 0; i < d.x; ++i, ++n) {
                    glm::dvec3 c(0);
                    for (int b = 0; b < 3; ++b) {
                        const glm::dvec3 q(i - centres[b].x, j - centres[b].y, (k - centres[b].z) * 1.5);
                        const double w = std::clamp(radii[b] - glm::length(q), 0.0, 1.5) / 1.5;
                        c = glm::max(c, w * colours[b]);
                    }
                    c += 6.0 * std::sin(0.7 * i + 1.3 * j + 2.1 * k);
                    for (int ch = 0; ch < 3; ++ch) rgb[3 * n + std::size_t(ch)] = std::uint8_t(std::lround(std::clamp(c[ch], 0.0, 255.0)));
                }
        vol->setColors(std::move(rgb));
        vol->deriveScalarFromColor(ColorScalar::Luminance);
        vol->source = "colour balls";
        return vol;
    }();
    return v;
}

Scene colorScene(const Volume& v, int w, int h) {
    Scene s = test::sceneFor(v, w, h);
    s.camera.orbit(20, 15);
    s.camera.fitTight(v.extent(), double(w) / h);
    // Opaque above the embedding medium's noise, so each ball shows its own colour.
    s.transferFunction = ColorRamp({{0.0, {kWhite, 0}}, {0.12, {kWhite, 0}}, {0.3, {kWhite, 0.6}}, {1.0, {kWhite, 0.9}}});
    return s;
}

HaloParams halo(HaloType type, glm::dvec3 color) {
    HaloParams h;
    h.type = type;
    h.valueInfluence.setPoints({{0.0, 0.0}, {0.15, 0.0}, {0.3, 1.0}});
    h.profile = ColorRamp({{0, {color, 0}}, {1, {color, 0.9}}});
    h.spread = 0.85;
    return h;
}

struct ColorCase { std::string name; std::function<void(Scene&)> setup; };

class ColorGlVsCpu : public ::testing::TestWithParam<ColorCase> {};

TEST_P(ColorGlVsCpu, MatchesReference) {
    const ColorCase& c = GetParam();
    auto v = colorBalls();
    Scene s = colorScene(*v, 72, 60);
    c.setup(s);
    const std::string name = "color_" + c.name;
    const auto r = test::compareGlCpu(v, s, name, kMaxRmse, kMaxAbs);
    std::printf("[metric] %s rmse=%.6f max=%.5f\n", name.c_str(), r.diff.rmse, r.diff.maxAbs);
    EXPECT_LE(r.diff.rmse, kMaxRmse) << name << " images in " << r.where;
    EXPECT_LE(r.diff.maxAbs, kMaxAbs) << name << " images in " << r.where;
    if (s.halos.empty()) return;
    Scene plain = s;  // the halos must show: the same scene without them differs
    plain.halos.clear();
    test::renderer().render(plain, s.width, s.height);
    const Image noHalo = test::renderer().readImage();
    test::renderer().render(s, s.width, s.height);
    EXPECT_GT(compareImages(noHalo, test::renderer().readImage()).maxAbs, 0.05) << name << ": the halos have no effect";
}

INSTANTIATE_TEST_SUITE_P(Scenes, ColorGlVsCpu, ::testing::Values(
    ColorCase{"plain", [](Scene&) {}},
    ColorCase{"flatPerspective", [](Scene& s) {
        s.render.shading = false;
        s.camera.projection = Projection::Perspective;
    }},
    ColorCase{"emissiveAndOcclusive", [](Scene& s) {
        s.halos = {halo(HaloType::Emissive, {1, 0.9, 0.2}), halo(HaloType::Occlusive, {0, 0, 0.1})};
    }},
    ColorCase{"transferFunctionColours", [](Scene& s) {
        s.render.volumeColors = false;
        s.transferFunction = ColorRamp({{0.0, {kBlue, 0}}, {0.12, {kBlue, 0}}, {1.0, {kOrange, 0.9}}});
        s.halos = {halo(HaloType::Emissive, {0, 1, 1})};
    }}),
    [](const ::testing::TestParamInfo<ColorCase>& i) { return i.param.name; });

// The balls show their own colours: the red ball's pixels are red, the green ball's green.
TEST(ColorVolumes, EachBallShowsItsColour) {
    auto v = colorBalls();
    Scene s = colorScene(*v, 96, 80);
    s.camera.setStandardView(StandardView::Anterior, v->extent());
    s.camera.fitTight(v->extent(), 96.0 / 80.0);
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.render(s, s.width, s.height);
    const Image img = r.readImage();
    // Sum colour over the image: red and green balls are the largest, so both dominate blue.
    glm::dvec3 sum(0);
    int redPixels = 0, greenPixels = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float* p = img.at(x, y);
            sum += glm::dvec3(p[0], p[1], p[2]);
            if (p[0] > 0.3f && p[0] > 2.0f * p[1] && p[0] > 2.0f * p[2]) ++redPixels;
            if (p[1] > 0.3f && p[1] > 2.0f * p[0] && p[1] > 1.5f * p[2]) ++greenPixels;
        }
    EXPECT_GT(redPixels, 200) << "the red ball is not red";
    EXPECT_GT(greenPixels, 100) << "the green ball is not green";
}

// Turned off, the volume's colours give way to the transfer function's: the same image, to the
// bit, as the scalar values alone (the colours dropped from the volume).
TEST(ColorVolumes, TransferFunctionColoursWhenTurnedOff) {
    auto v = colorBalls();
    auto scalar = std::make_shared<Volume>(*v);
    scalar->setColors({});
    Scene s = colorScene(*v, 64, 56);
    s.transferFunction = ColorRamp({{0.0, {kBlue, 0}}, {0.12, {kBlue, 0}}, {1.0, {kOrange, 0.9}}});
    s.halos = {halo(HaloType::Emissive, {0, 1, 1})};
    s.render.volumeColors = false;
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.render(s, s.width, s.height);
    const Image off = r.readImage();
    r.setVolume(scalar);
    r.render(s, s.width, s.height);
    const Image plain = r.readImage();
    EXPECT_EQ(compareImages(off, plain).maxAbs, 0.0);
    s.render.volumeColors = true;
    r.setVolume(v);
    r.render(s, s.width, s.height);
    EXPECT_GT(compareImages(off, r.readImage()).maxAbs, 0.2) << "the volume's colours have no effect";
}

// What the frame leaves out: colour only where the volume has it and the scene uses it.
TEST(ColorVolumes, PlanUsesColoursOnlyForColourVolumes) {
    auto v = colorBalls();
    const Volume spheres = test::makeSpheres({20, 20, 20});
    Scene s = colorScene(*v, 32, 32);
    EXPECT_TRUE(makeFramePlan(s, *v, 32, 32).volumeColors);
    EXPECT_FALSE(makeFramePlan(s, spheres, 32, 32).volumeColors);
    s.render.volumeColors = false;
    EXPECT_FALSE(makeFramePlan(s, *v, 32, 32).volumeColors);
}

// The scalar values follow the channel asked for.
TEST(ColorVolumes, ScalarValuesFromTheChosenChannel) {
    Volume v(glm::ivec3(2, 1, 1), VoxelType::UInt8);
    v.setColors({200, 100, 50, 0, 255, 10});
    v.deriveScalarFromColor(ColorScalar::Luminance);
    EXPECT_EQ(v.value(0, 0, 0), std::lround(0.2126 * 200 + 0.7152 * 100 + 0.0722 * 50));
    EXPECT_EQ(v.value(1, 0, 0), std::lround(0.7152 * 255 + 0.0722 * 10));
    v.deriveScalarFromColor(ColorScalar::Blue);
    EXPECT_EQ(v.value(0, 0, 0), 50);
    EXPECT_EQ(v.maxValue(), 50);
    EXPECT_THROW(v.setColors({1, 2, 3}), InputError);
    EXPECT_EQ(v.colorAt(1, 0, 0), glm::dvec3(0, 1, 10 / 255.0));
}

} // namespace
