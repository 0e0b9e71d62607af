// Stiff and extreme cases (docs/halo-pipeline.md, "Guards"): none may produce NaN, infinity or a crash. Every
// buffer is read back (colour, seeds, halo field, accumulated field) and checked, on GL and on
// the CPU reference.
#include "TestUtil.h"

#include "halo/Error.h"

#include <cmath>
#include <functional>

using namespace halo;

namespace {

struct Stiff {
    std::string name;
    std::function<Volume()> volume;
    std::function<void(Scene&, const Volume&)> setup;
    int w = 40, h = 36;
    bool cpu = true;
};

HaloParams halo(HaloType t) {
    HaloParams h;
    h.type = t;
    h.profile = ColorRamp({{0, {0, 0, 0, 0}}, {1, {0.2, 0.1, 0, 1}}});
    h.valueInfluence.setPoints({{0.1, 0}, {0.3, 1}});
    return h;
}

void twoHalos(Scene& s, const Volume&) { s.halos = {halo(HaloType::Emissive), halo(HaloType::Occlusive)}; }

Volume spheres() { return test::makeSpheres({20, 18, 16}); }

void expectFinite(const std::vector<float>& v, const std::string& what, float hi) {
    std::size_t bad = 0, out = 0;
    for (float x : v) {
        if (!std::isfinite(x)) ++bad;
        else if (x < -1e-5f || x > hi) ++out;
    }
    EXPECT_EQ(bad, 0u) << what << ": non-finite values";
    EXPECT_EQ(out, 0u) << what << ": values outside [0, " << hi << "]";
}

class StiffCases : public ::testing::TestWithParam<Stiff> {};

TEST_P(StiffCases, FiniteEverywhere) {
    const Stiff& c = GetParam();
    auto v = std::make_shared<Volume>(c.volume());
    Scene s = test::sceneFor(*v, c.w, c.h);
    s.camera.orbit(20, 20);
    s.camera.fitTight(v->extent(), double(c.w) / c.h);
    c.setup(s, *v);
    Renderer& r = test::renderer();
    r.setVolume(v);
    ASSERT_NO_THROW(r.render(s, c.w, c.h));
    const Image img = r.readImage();
    expectFinite(img.pixels, c.name + " GL colour", 1.0f + 1e-4f);
    const HaloBuffers b = r.readHaloBuffers();
    expectFinite(b.seed, c.name + " GL seeds", 1.0f + 1e-5f);
    expectFinite(b.field, c.name + " GL halo field", 1.0f + 1e-5f);
    expectFinite(b.accumulated, c.name + " GL accumulated field", 1.0f + 1e-5f);
    if (!c.cpu) return;
    CpuFrameBuffers cb;
    const Image ci = renderCpuReference(*v, s, c.w, c.h, {}, &cb);
    expectFinite(ci.pixels, c.name + " CPU colour", 1.0f + 1e-4f);
    auto asFloat = [](const std::vector<double>& d) { return std::vector<float>(d.begin(), d.end()); };
    expectFinite(asFloat(cb.lastSeed), c.name + " CPU seeds", 1.0f + 1e-5f);
    expectFinite(asFloat(cb.lastField), c.name + " CPU halo field", 1.0f + 1e-5f);
    expectFinite(asFloat(cb.accumulated), c.name + " CPU accumulated", 1.0f + 1e-5f);
    // And both still agree on these inputs.
    EXPECT_LT(compareImages(img, ci).rmse, 2.0 / 255.0) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Cases, StiffCases, ::testing::Values(
    Stiff{"spreadZero", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.spread = 0; }},
    Stiff{"spreadOne", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.spread = 1; }},
    Stiff{"noPasses", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.haloSettings.spreadingPasses = 0; }},
    Stiff{"manyPasses", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.haloSettings.spreadingPasses = 12; }},
    Stiff{"mOne", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.haloSettings.slicesPerGeneration = 1; s.haloSettings.generations = 0; }},
    Stiff{"mHuge", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.haloSettings.slicesPerGeneration = 100000; s.haloSettings.generations = 0; }},
    Stiff{"alphaBetaZero", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.alpha = h.beta = 0; }},
    Stiff{"alphaBetaHuge", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.alpha = h.beta = 1e4; }},
    Stiff{"gradientScaleHuge", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.gradientScale = 1e6; }},
    Stiff{"hardFocus", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.focus = {true, {0, 0, 0}, 5, 0}; }},
    Stiff{"zeroRadiusFocus", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.focus = {true, {0, 0, 0}, 0, 0}; }},
    Stiff{"directionHardEdges", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.directionalInfluence.ranges = {{0, 0, 0}}; }},
    Stiff{"opacityScaleHigh", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); for (auto& h : s.halos) h.opacityScale = 100; }},
    Stiff{"shininessZero", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.render.lighting.shininess = 0; }},
    Stiff{"opaqueTf", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.transferFunction = ColorRamp({{0, {1, 1, 1, 1}}}); }},
    Stiff{"constantVolume", [] { Volume v({16, 16, 16}, VoxelType::UInt8); v.updateStatistics(); return v; }, twoHalos},
    Stiff{"singleVoxel", [] { Volume v({1, 1, 1}, VoxelType::UInt16); v.setValue(0, 0, 0, 7); v.updateStatistics(); return v; }, twoHalos},
    Stiff{"oneSlice", [] { Volume v = test::makeSpheres({24, 24, 1}); return v; }, twoHalos},
    Stiff{"anisotropic", [] { return test::makeSpheres({24, 24, 6}, {0.5, 0.5, 20}); }, twoHalos},
    Stiff{"floatNaNInf", [] { return test::makeBlobFloat({20, 20, 20}, {1, 1, 1}, true); }, twoHalos},
    Stiff{"perspectiveInside", spheres, [](Scene& s, const Volume& v) {
        twoHalos(s, v); s.camera.projection = Projection::Perspective; s.camera.distance = 1.0; }},
    Stiff{"tinySampleDistance", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.render.sampleDistance = 0.01; }, 24, 20},
    Stiff{"viewport1x1", spheres, twoHalos, 1, 1},
    Stiff{"halfResolutionOddSize", spheres, [](Scene& s, const Volume& v) { twoHalos(s, v); s.haloSettings.halfResolution = true; }, 37, 1},
    Stiff{"viewportLarge", [] { return test::makeSpheres({8, 8, 8}); }, twoHalos, 2048, 2048, false}),
    [](const auto& info) { return info.param.name; });

TEST(Stiff, VeryLargeViewportWithoutHalos) {
    auto v = std::make_shared<Volume>(test::makeSpheres({8, 8, 8}));
    Scene s = test::sceneFor(*v, 4096, 4096);
    test::renderer().setVolume(v);
    ASSERT_NO_THROW(test::renderer().render(s, 4096, 4096));
    expectFinite(test::renderer().readImage().pixels, "4096^2 colour", 1.0f + 1e-4f);
}

TEST(Stiff, OversizedViewportIsAClearError) {
    auto v = std::make_shared<Volume>(test::makeSpheres({8, 8, 8}));
    test::renderer().setVolume(v);
    Scene s = test::sceneFor(*v, 8, 8);
    try {
        test::renderer().render(s, 100000, 8);
        FAIL() << "accepted a 100000-pixel-wide viewport";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("exceeds the GL limit"), std::string::npos) << e.what();
    }
}

} // namespace

namespace {

// Past the limit on one axis a volume is held as several textures (test_partition.cpp); past it
// on two it is refused.
TEST(Stiff, VolumeBeyondTextureLimitOnTwoAxesIsRefusedClearly) {
    Renderer& r = test::renderer();
    auto small = std::make_shared<Volume>(test::makeSpheres({8, 8, 8}));
    r.setVolume(small);
    const int limit = r.max3DTextureSize();
    auto big = std::make_shared<Volume>(glm::ivec3(limit + 1, limit + 1, 1), VoxelType::UInt8);
    big->updateStatistics();
    try {
        r.setVolume(big);
        FAIL() << "accepted a volume wider than GL_MAX_3D_TEXTURE_SIZE on two axes";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("3D texture limit"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("downsampled"), std::string::npos) << e.what();
    }
    EXPECT_EQ(r.volume(), small.get());  // the previous volume stays in place
}

TEST(Stiff, VolumeSizeOverflowIsAnInputError) {
    EXPECT_THROW(Volume(glm::ivec3(1 << 30, 1 << 30, 1 << 30), VoxelType::Float32), InputError);
    EXPECT_THROW(Volume(glm::ivec3(0, 4, 4), VoxelType::UInt8), InputError);
    EXPECT_THROW(Volume(glm::ivec3(4, 4, 4), VoxelType::UInt8, {1, -1, 1}), InputError);
}

} // namespace
