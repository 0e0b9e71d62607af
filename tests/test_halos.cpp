// The halo pipeline: GL against the CPU reference, the paper's Figure 3 and Figure 4 on
// synthetic seed images, invariance to M and the sample distance, and what a scene leaves out.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/SceneIO.h"

#include <cmath>

using namespace halo;

namespace {

// GL vs CPU on halo scenes: RMSE over RGBA at most 1/255, largest channel difference below
// (with the default precomputed gradients; see test_gl_vs_cpu.cpp).
constexpr double kHaloMaxRmse = 1.0 / 255.0;
constexpr double kHaloMaxAbs = 0.05;

HaloParams baseHalo(HaloType type, glm::dvec3 color, double maxAlpha) {
    HaloParams h;
    h.type = type;
    h.valueInfluence.setPoints({{0.0, 0.0}, {0.25, 0.0}, {0.35, 1.0}});
    h.profile = ColorRamp({{0, {color, 0}}, {1, {color, maxAlpha}}});
    h.spread = 0.85;
    // The literal reading of the scan's exponents (32 on the gradient, 0.125 on the contour):
    // seeds on every edge, not only at contours, so the comparison covers more of each buffer.
    // The templates' contour reading is compared in test_clipping, test_invariance and the studio.
    h.alpha = 32;
    h.beta = 0.125;
    return h;
}

std::shared_ptr<Volume> spheres() {
    static auto v = std::make_shared<Volume>(test::makeSpheres({40, 36, 30}, {1, 1, 1.5}));
    return v;
}
std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(48));
    return v;
}

// `n` halos of every kind, each seeding a different part of the data: alternately emissive and
// occlusive, value bands across the range, every third directional, every fourth focused, every
// fifth fading with depth, every sixth with a sharp profile; channel 6 is disabled.
std::vector<HaloParams> manyHalos(const Volume& v, int n) {
    std::vector<HaloParams> hs;
    for (int j = 0; j < n; ++j) {
        const double hue = double(j) / n;
        const glm::dvec3 col(0.5 + 0.5 * std::cos(6.283 * hue), 0.5 + 0.5 * std::cos(6.283 * (hue + 0.33)),
                             0.5 + 0.5 * std::cos(6.283 * (hue + 0.67)));
        HaloParams h = baseHalo(j % 2 ? HaloType::Occlusive : HaloType::Emissive, col, 0.6 + 0.4 * ((j * 7) % 5) / 4.0);
        h.name = "halo " + std::to_string(j + 1);
        const double lo = 0.15 + 0.6 * ((j * 5) % n) / n;
        h.valueInfluence.setPoints({{lo, 0.0}, {lo + 0.1, 1.0}});
        h.spread = 0.7 + 0.25 * ((j * 3) % 4) / 3.0;
        if (j % 3 == 2) h.directionalInfluence.ranges = {{30.0 * j, 100, 30}};
        if (j % 4 == 3) h.focus = {true, {0.1 * v.extent().x * (j % 3 - 1), 0, 0}, 0.3 * v.extent().y, 0.1 * v.extent().y};
        if (j % 5 == 4) h.depthFade = {true, 0.2, 0.8, 0.2, {0.2, 0.3, 0.9}, 0.7};
        if (j % 6 == 5) h.profile = ColorRamp({{0, {col, 1}}, {1, {col, 1}}});
        if (j == 6) h.enabled = false;
        hs.push_back(h);
    }
    return hs;
}

// Alpha 1 and three betas: 32 and 7 (whole: the slab squares, 7 sets every bit of the squaring)
// and 32.5 (the logarithms), in one program.
std::vector<HaloParams> wholeExponentHalos() {
    HaloParams e = baseHalo(HaloType::Emissive, {0.2, 0.9, 1}, 1), o = baseHalo(HaloType::Occlusive, {0, 0, 0}, 0.8),
               f = baseHalo(HaloType::Emissive, {1, 0.6, 0}, 0.7);
    for (HaloParams* h : {&e, &o, &f}) h->alpha = 1;
    e.beta = 32;
    o.beta = 7;
    f.beta = 32.5;
    o.spread = 0.5;
    return {e, o, f};
}

struct HaloCase { std::string name; std::function<void(Scene&, const Volume&)> setup; bool perspective; };

class HaloGlVsCpu : public ::testing::TestWithParam<HaloCase> {};

TEST_P(HaloGlVsCpu, MatchesReference) {
    const HaloCase& c = GetParam();
    for (auto v : {spheres(), demo()}) {
        Scene s = test::sceneFor(*v, 72, 60);
        s.camera.orbit(20, 15);
        s.camera.projection = c.perspective ? Projection::Perspective : Projection::Orthographic;
        s.camera.fitTight(v->extent(), 72.0 / 60.0);
        c.setup(s, *v);
        const std::string name = "halo_" + c.name + (v == demo() ? "_demo" : "_spheres");
        const auto r = test::compareGlCpu(v, s, name, kHaloMaxRmse, kHaloMaxAbs);
        std::printf("[metric] %s rmse=%.6f max=%.5f\n", name.c_str(), r.diff.rmse, r.diff.maxAbs);
        EXPECT_LE(r.diff.rmse, kHaloMaxRmse) << name << " images in " << r.where;
        EXPECT_LE(r.diff.maxAbs, kHaloMaxAbs) << name << " images in " << r.where;
        // The halo must show: the same scene without halos differs.
        Scene plain = s;
        plain.halos.clear();
        test::renderer().render(plain, s.width, s.height);
        const Image noHalo = test::renderer().readImage();
        test::renderer().render(s, s.width, s.height);
        EXPECT_GT(compareImages(noHalo, test::renderer().readImage()).maxAbs, 0.05) << name << ": halo has no effect";
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, HaloGlVsCpu, ::testing::Values(
    HaloCase{"emissive", [](Scene& s, const Volume&) { s.halos = {baseHalo(HaloType::Emissive, {0, 0, 0}, 1)}; }, false},
    HaloCase{"emissivePerspective", [](Scene& s, const Volume&) { s.halos = {baseHalo(HaloType::Emissive, {0, 0.8, 1}, 0.9)}; }, true},
    HaloCase{"fractionalSteps", [](Scene& s, const Volume&) {  // 60 / 80: steps 6, 3, 1.5 (five taps), 0.75
        s.halos = {baseHalo(HaloType::Emissive, {0, 0, 0}, 1), baseHalo(HaloType::Occlusive, {0.3, 0, 0}, 0.8)};
        s.haloSettings.spreadingPasses = 4;
        s.haloSettings.referenceSize = 80;
    }, false},
    HaloCase{"halfResolution", [](Scene& s, const Volume&) {
        s.halos = {baseHalo(HaloType::Emissive, {0, 0, 0}, 1), baseHalo(HaloType::Occlusive, {0.3, 0, 0}, 0.8)};
        s.haloSettings.halfResolution = true;
    }, false},
    HaloCase{"occlusive", [](Scene& s, const Volume&) {
        s.halos = {baseHalo(HaloType::Occlusive, {0.1, 0, 0.3}, 0.9)};
        s.haloSettings.depthWindow = 1.0;
    }, false},
    HaloCase{"directional", [](Scene& s, const Volume&) {
        HaloParams h = baseHalo(HaloType::Emissive, {0, 0, 0}, 1);
        h.directionalInfluence.ranges = {{135, 90, 40}};
        s.halos = {h};
    }, false},
    HaloCase{"positional", [](Scene& s, const Volume& v) {
        HaloParams h = baseHalo(HaloType::Emissive, {1, 0.6, 0}, 1);
        h.focus = {true, {0.2 * v.extent().x, 0, 0}, 0.25 * v.extent().x, 0.1 * v.extent().x};
        s.halos = {h};
    }, false},
    HaloCase{"linkedNoShading", [](Scene& s, const Volume&) {
        HaloParams h = baseHalo(HaloType::Emissive, {1, 1, 1}, 1);
        h.linkToTransferFunction = true;
        s.halos = {h};
        s.render.shading = false;
        s.render.seedSubsteps = 3;  // seed sub-samples and crossings together
    }, false},
    // The templates' contour reading (0.125 on the gradient, 32 on the contour term), where the
    // seed crossings between slices find most of the seeds; and the same without them.
    HaloCase{"contourCrossings", [](Scene& s, const Volume&) {
        HaloParams e = baseHalo(HaloType::Emissive, {0.2, 0.9, 1}, 1), o = baseHalo(HaloType::Occlusive, {0, 0, 0}, 0.8);
        for (HaloParams* h : {&e, &o}) {
            h->alpha = 0.125;
            h->beta = 32;
        }
        o.spread = 0.5;
        s.halos = {e, o};
    }, false},
    // The templates' exponents (1 on the gradient, a whole number on the contour term), whose
    // power the slab takes by squaring (slab.frag, edgeTerm), beside one with a fractional beta
    // (the logarithms) in the same program: 1 and 32, 1 and 7 (every bit of the squaring), 1 and
    // 32.5.
    HaloCase{"wholeExponents", [](Scene& s, const Volume&) { s.halos = wholeExponentHalos(); }, false},
    HaloCase{"contourSamplesOnly", [](Scene& s, const Volume&) {
        HaloParams h = baseHalo(HaloType::Emissive, {1, 1, 1}, 1);
        h.alpha = 0.125;
        h.beta = 32;
        s.halos = {h};
        s.render.seedCrossings = false;
    }, false},
    HaloCase{"depthFade", [](Scene& s, const Volume&) {
        HaloParams a = baseHalo(HaloType::Emissive, {1, 0.8, 0.2}, 1);
        a.depthFade = {true, 0.3, 0.7, 0.1, {0.1, 0.3, 1.0}, 0.8};
        HaloParams b = baseHalo(HaloType::Occlusive, {0, 0, 0}, 0.9);
        b.depthFade = {true, 0.2, 0.6, 0.3, {1, 1, 1}, 1.0};  // the colour fade is for emissive halos only
        s.halos = {a, b};
    }, false},
    HaloCase{"fourHalos", [](Scene& s, const Volume& v) {
        HaloParams a = baseHalo(HaloType::Emissive, {0, 0, 0}, 1);
        HaloParams b = baseHalo(HaloType::Occlusive, {0.2, 0, 0}, 0.8);
        b.valueInfluence.setPoints({{0.5, 0}, {0.7, 1}});
        HaloParams c = baseHalo(HaloType::Emissive, {0, 1, 1}, 0.7);
        c.directionalInfluence.ranges = {{0, 120, 30}};
        c.spread = 0.95;
        HaloParams d = baseHalo(HaloType::Emissive, {1, 1, 0}, 1);
        d.focus = {true, {0, 0, 0}, 0.3 * v.extent().y, 0};
        d.profile = ColorRamp({{0, {1, 1, 0, 1}}, {1, {1, 1, 0, 1}}});  // sharp border
        s.halos = {a, b, c, d};
        s.haloSettings.slicesPerGeneration = 3;
        s.haloSettings.generations = 0;
        s.haloSettings.spreadingPasses = 3;
    }, false},
    // Two groups of four channels: the second group's halos use every influence the first's do
    // (value, direction, focus, depth fade, a sharp profile), one channel in between is off.
    HaloCase{"eightHalos", [](Scene& s, const Volume& v) { s.halos = manyHalos(v, 8); }, false},
    HaloCase{"sixteenHalos", [](Scene& s, const Volume& v) {
        s.halos = manyHalos(v, 16);
        s.haloSettings.halfResolution = true;  // the reduced field's mask, group by group
    }, true}),
    [](const auto& info) { return info.param.name; });

// A halo is the same halo whichever channel of whichever group it runs in: one halo alone in
// channel 0, and the same halo in channel 13 behind 13 disabled ones (four groups). Metric: the
// largest difference of the two images; bound 1e-6 (the same arithmetic, programs specialised
// for one group or four).
TEST(HaloGroups, ChannelPlacementDoesNotChangeTheImage) {
    const auto v = demo();
    for (HaloType type : {HaloType::Emissive, HaloType::Occlusive}) {
        Scene s = test::sceneFor(*v, 96, 80);
        s.camera.orbit(25, 10);
        HaloParams h = baseHalo(type, {0.9, 0.3, 0.1}, 0.9);
        h.directionalInfluence.ranges = {{90, 100, 30}};
        h.focus = {true, {0, 0, 0}, 0.3 * v->extent().y, 0.1 * v->extent().y};
        s.halos = {h};
        test::renderer().setVolume(v);
        test::renderer().render(s, s.width, s.height);
        const Image first = test::renderer().readImage();
        HaloParams off = h;
        off.enabled = false;
        s.halos = std::vector<HaloParams>(13, off);
        s.halos.push_back(h);
        const FrameStats st = test::renderer().render(s, s.width, s.height);
        const Image last = test::renderer().readImage();
        const HaloBuffers b = test::renderer().readHaloBuffers();
        const ImageDifference d = compareImages(first, last);
        std::printf("[metric] channel 0 vs channel 13 (%s): max %.3g\n", type == HaloType::Emissive ? "emissive" : "occlusive",
                    d.maxAbs);
        EXPECT_LE(d.maxAbs, 1e-6);
        EXPECT_GT(st.generations, 0);
        s.halos.clear();
        test::renderer().render(s, s.width, s.height);
        EXPECT_GT(compareImages(test::renderer().readImage(), last).maxAbs, 0.05) << "the halo in channel 13 shows";
        EXPECT_EQ(b.groups, 4);
        EXPECT_EQ(b.seed.size(), std::size_t(s.width) * s.height * 4 * 4);
        // Within one group the halo images hold the channels up to the last active one: R for
        // channel 0, RG for channel 1, RGBA for 2 and 3 (FramePlan::components); the image is
        // the same in each, and the buffers read 0 in the channels the images do not hold.
        for (int c = 1; c < 4; ++c) {
            s.halos = std::vector<HaloParams>(std::size_t(c), off);
            s.halos.push_back(h);
            EXPECT_EQ(makeFramePlan(s, *v, s.width, s.height).components, c == 1 ? 2 : 4);
            test::renderer().render(s, s.width, s.height);
            const double dc = compareImages(first, test::renderer().readImage()).maxAbs;
            const HaloBuffers bc = test::renderer().readHaloBuffers();
            double other = 0;
            for (std::size_t i = 0; i < bc.seed.size(); ++i)
                if (int(i % 4) != c) other = std::max({other, double(std::fabs(bc.seed[i])), double(std::fabs(bc.accumulated[i]))});
            std::printf("[metric] channel 0 vs channel %d: max %.3g; other channels of S and A: max %.3g\n", c, dc, other);
            EXPECT_LE(dc, 1e-6);
            EXPECT_EQ(other, 0.0);
        }
        s.halos = {h};
        EXPECT_EQ(makeFramePlan(s, *v, s.width, s.height).components, 1);
    }
}

// A frame computes only the groups up to its last active halo: two halos, one group.
TEST(HaloGroups, OnlyTheGroupsInUse) {
    const auto v = demo();
    Scene s = test::sceneFor(*v, 48, 40);
    s.halos = manyHalos(*v, 6);
    for (int j = 2; j < 6; ++j) s.halos[std::size_t(j)].enabled = false;
    test::renderer().setVolume(v);
    test::renderer().render(s, s.width, s.height);
    EXPECT_EQ(test::renderer().readHaloBuffers().groups, 1);
    s.halos[5].enabled = true;
    test::renderer().render(s, s.width, s.height);
    EXPECT_EQ(test::renderer().readHaloBuffers().groups, 2);
}

// The seeds themselves where the slab takes the contour term's power by squaring (alpha 1, a
// whole beta: slab.frag, edgeTerm) and by logarithms (a fractional beta) in one program: GL's S
// against the CPU reference's (double precision, guardedPow), channel by channel. Metric: the
// largest difference of a seed; bound 4e-3 (measured 4e-4 to 2.4e-3, the float arithmetic of the
// crossings; x^(beta + 1) in the squaring instead gives 7.7e-3 to 0.034).
TEST(SeedEdge, WholePowersMatchTheReferenceSeeds) {
    for (auto v : {spheres(), demo()}) {
        Scene s = test::sceneFor(*v, 96, 80);
        s.camera.orbit(20, 15);
        s.camera.fitTight(v->extent(), 96.0 / 80.0);
        s.halos = wholeExponentHalos();
        Renderer& r = test::renderer();
        r.setVolume(v);
        RenderOptions ro;
        ro.tileTermination = false;  // S behind opaque pixels too, as the reference has it
        r.render(s, s.width, s.height, ro);
        const HaloBuffers gl = r.readHaloBuffers();
        CpuFrameBuffers cpu;
        renderCpuReference(*v, s, s.width, s.height, {}, &cpu);
        ASSERT_EQ(gl.seed.size(), cpu.lastSeed.size());
        for (int c = 0; c < 3; ++c) {
            double m = 0, peak = 0;
            for (std::size_t i = std::size_t(c); i < gl.seed.size(); i += 4) {
                m = std::max(m, std::fabs(double(gl.seed[i]) - cpu.lastSeed[i]));
                peak = std::max(peak, cpu.lastSeed[i]);
            }
            std::printf("[metric] %s seeds of channel %d (beta %g): max difference %.3g, largest seed %.3f\n",
                        v == demo() ? "demo" : "spheres", c, s.halos[std::size_t(c)].beta, m, peak);
            EXPECT_LE(m, 4e-3) << "channel " << c;
            EXPECT_GT(peak, 0.1) << "channel " << c << " seeds";
        }
    }
}

// Halo generation limited to where the seeds changed (the default) must give exactly the image
// and the buffers of whole-field generation. Metric: the largest difference over every channel
// of the image, the seeds, the last field and the running max; bound 0 (the same shaders compute
// the same values from the same inputs; a pixel left out keeps a value of the same S).
// `lists`: where both frames make their tile lists; `stats`: the limited frame's statistics.
void expectLimitedEqualsFull(const std::shared_ptr<Volume>& v, const Scene& s, const std::string& name,
                             double* fraction = nullptr, TileLists lists = TileLists::Automatic,
                             FrameStats* stats = nullptr) {
    Renderer& r = test::renderer();
    r.setVolume(v);
    RenderOptions full;
    full.fullGeneration = true;
    full.tileTermination = false;  // it changes the buffers behind opaque pixels (test_termination)
    full.tileLists = lists;
    r.render(s, s.width, s.height, full);
    const Image a = r.readImage();
    const HaloBuffers ba = r.readHaloBuffers();
    RenderOptions limited;
    limited.tileTermination = false;
    limited.tileLists = lists;
    const FrameStats st = r.render(s, s.width, s.height, limited);
    if (stats) *stats = st;
    const Image b = r.readImage();
    const HaloBuffers bb = r.readHaloBuffers();
    EXPECT_EQ(compareImages(a, b).maxAbs, 0.0) << name << ": image";
    auto same = [&](const std::vector<float>& x, const std::vector<float>& y, const char* what) {
        ASSERT_EQ(x.size(), y.size()) << name << ": " << what;
        double m = 0;
        for (std::size_t i = 0; i < x.size(); ++i) m = std::max(m, double(std::fabs(x[i] - y[i])));
        EXPECT_EQ(m, 0.0) << name << ": " << what;
    };
    same(ba.seed, bb.seed, "seeds");
    same(ba.field, bb.field, "last field");
    same(ba.accumulated, bb.accumulated, "running max");
    std::printf("[metric] %s limited generation redrew %.1f%% of the frame a generation (%d of %d skipped)\n",
                name.c_str(), 100 * st.generatedFraction, st.skippedGenerations, st.generations);
    if (fraction) *fraction = st.generatedFraction;
}

TEST_P(HaloGlVsCpu, LimitedGenerationEqualsFull) {
    const HaloCase& c = GetParam();
    for (auto v : {spheres(), demo()}) {
        Scene s = test::sceneFor(*v, 200, 150);
        s.camera.orbit(20, 15);
        s.camera.projection = c.perspective ? Projection::Perspective : Projection::Orthographic;
        s.camera.fitTight(v->extent(), 200.0 / 150.0);
        c.setup(s, *v);
        expectLimitedEqualsFull(v, s, c.name + (v == demo() ? "_demo" : "_spheres"));
    }
}

// The templates on the demo at 256^2: the same image, and a generation redraws less than the
// whole frame (the seeds of a chunk change along the contours it meets, not everywhere).
TEST(LimitedGeneration, TemplatesRedrawLessThanTheFrame) {
    const auto v = std::make_shared<Volume>(makeDemoVolume(96));
    for (const std::string& p : builtinPresetNames()) {
        Scene s = defaultScene(*v);
        s.width = s.height = 256;
        test::applyTemplate(s, p);
        double fraction = 1;
        expectLimitedEqualsFull(v, s, "template_" + p, &fraction);
        EXPECT_LT(fraction, 0.9) << p;
    }
}

// A reduced field (a frame larger than the reference size, the half-resolution field, both):
// the same image and buffers as whole generation (bound 0, as above), the passes on field
// tiles and the update on frame tiles, every template (depth window, lag blend, profile
// filter, emissive and occlusive halos), with the CPU's tile lists and with the GPU's
// (GpuTileLists::generationListsScaled; at most 3 waits a frame, the bound of
// test_tile_lists). Fewer tiles than the whole field (< 0.9), so the limited path ran (whole
// generation reports 1).
TEST(LimitedGeneration, ScaledFieldEqualsWhole) {
    const auto v = std::make_shared<Volume>(makeDemoVolume(96));
    struct Layout { const char* name; int width, height, referenceSize; bool half; };
    const Layout layouts[] = {{"larger", 300, 256, 160, false}, {"half", 256, 224, 224, true}, {"both", 288, 256, 200, true}};
    int k = 0;
    for (const std::string& p : builtinPresetNames()) {
        const Layout& l = layouts[k++ % 3];
        Scene s = defaultScene(*v);
        s.width = l.width;
        s.height = l.height;
        test::applyTemplate(s, p);
        s.haloSettings.referenceSize = l.referenceSize;
        s.haloSettings.halfResolution = l.half;
        ASSERT_NE(haloFieldLayout(s.haloSettings, s.width, s.height).scaleQ64, 64) << l.name;
        for (TileLists lists : {TileLists::Cpu, TileLists::Gpu}) {
            const std::string name = std::string("scaled_") + l.name + "_" + p + (lists == TileLists::Gpu ? "_gpu_lists" : "");
            double fraction = 1;
            FrameStats st;
            expectLimitedEqualsFull(v, s, name, &fraction, lists, &st);
            EXPECT_LT(fraction, 0.9) << name;
            if (!makeFramePlan(s, *v, s.width, s.height).anyHalo()) continue;  // label templates: no labels here
            std::printf("[metric] %s: %d waits a frame\n", name.c_str(), st.waits);
            EXPECT_EQ(st.gpuTileLists, lists == TileLists::Gpu) << name;
            if (lists == TileLists::Gpu) EXPECT_LE(st.waits, 3) << name;
        }
    }
}

// ---- Figure 3 and 4: the generation step on synthetic seed images ----

constexpr int kW = 200, kH = 80;
const int kRadii[3] = {2, 8, 32};
const int kCx[3] = {20, 55, 130};

std::vector<double> disks() {
    std::vector<double> s(kW * kH, 0.0);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            for (int d = 0; d < 3; ++d)
                if (std::hypot(x + 0.5 - kCx[d], y + 0.5 - kH / 2.0) <= kRadii[d]) s[y * kW + x] = 1.0;
    return s;
}

// Halo width: pixels beyond a disk's edge (along +y from its centre) where the field is above
// `level`; 'at' is the field value just outside.
double haloWidth(const std::vector<double>& f, int d, double level) {
    const int x = kCx[d];
    int n = 0;
    for (int y = kH / 2 + kRadii[d] + 1; y < kH; ++y, ++n)
        if (f[y * kW + x] < level) break;
    return n;
}

std::vector<double> lowPass(const std::vector<double>& s, int passes) {
    // Figure 3 (b): a plain low-pass of the seeds (the Gaussian taps of the spreading, d = 1,
    // without re-injecting the seeds).
    std::vector<double> cur = s, nxt(s.size());
    const double w[3] = {0.25, 0.5, 0.25};
    for (int i = 1; i <= passes; ++i) {
        const int k = 1 << (passes - i);
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                double acc = 0;
                for (int v = -1; v <= 1; ++v)
                    for (int u = -1; u <= 1; ++u) {
                        const int xx = x + k * u, yy = y + k * v;
                        if (xx >= 0 && yy >= 0 && xx < kW && yy < kH) acc += w[u + 1] * w[v + 1] * cur[yy * kW + xx];
                    }
                nxt[y * kW + x] = acc;
            }
        std::swap(cur, nxt);
    }
    return cur;
}

TEST(HaloGeneration, Figure3LowPassLosesSmallStructures) {
    const auto lp = lowPass(disks(), 4);
    // Field just outside the edge (3 px): the small disk's is a fraction of the large one's.
    auto outside = [&](int d) { return lp[(kH / 2 + kRadii[d] + 3) * kW + kCx[d]]; };
    std::printf("[metric] low-pass 3px outside: r2=%.3f r8=%.3f r32=%.3f\n", outside(0), outside(1), outside(2));
    EXPECT_LT(outside(0), 0.35 * outside(2));
}

TEST(HaloGeneration, Figure3GradientSpreadingGivesEqualWidths) {
    const auto h = generateHaloFieldCpu(disks(), kW, kH, 4, 0.9);
    double w[3];
    for (int d = 0; d < 3; ++d) w[d] = haloWidth(h, d, 0.1);
    std::printf("[metric] spread-gradient halo widths (H > 0.1): r2=%.0f r8=%.0f r32=%.0f px\n", w[0], w[1], w[2]);
    // Tolerance: 2 px between the smallest and the largest structure.
    EXPECT_LE(std::fabs(w[0] - w[2]), 2.0);
    EXPECT_LE(std::fabs(w[1] - w[2]), 2.0);
    EXPECT_GE(w[2], 4.0);
    // Spreading the seeds instead (Figure 3 (c)): the large disk gets a much wider halo.
    const auto hs = lowPassSeedsCpu(disks(), kW, kH, 4, 0.9);
    EXPECT_GT(haloWidth(hs, 2, 0.1) - haloWidth(hs, 0, 0.1), 3.0);
}

// The depth window's mix (FramePlan::lagBlend): the field that is due counts whole, and the next
// one adds its share of its increase only. A linear mix halved a field that one generation held
// and the next did not (an edge the seeds passed through), so the running max never got it whole.
TEST(HaloGeneration, DepthWindowMixKeepsTheDueFieldWhole) {
    const std::vector<double> due = {0.8, 0.2, 0.5, 0.0}, next = {0.2, 0.6, 0.5, 1.0};
    const auto m = mixFields(due, next, 0.5);
    ASSERT_EQ(m.size(), due.size());
    EXPECT_DOUBLE_EQ(m[0], 0.8);  // gone in the next field: kept whole (a linear mix gave 0.5)
    EXPECT_DOUBLE_EQ(m[1], 0.4);  // grows: half its increase
    EXPECT_DOUBLE_EQ(m[2], 0.5);
    EXPECT_DOUBLE_EQ(m[3], 0.5);
    EXPECT_EQ(mixFields(due, next, 0.0), due);
    EXPECT_DOUBLE_EQ(mixFields(due, next, 1.0)[1], 0.6);
}

// The profile filter is left out where every active profile is one linear piece that starts
// transparent (profileNeedsFilter): the box filter leaves such a profile as it is except within
// half a footprint of intensity 1. Metric: the figure with the filter forced on against the one
// without, largest channel difference and RMSE, on the demo and the CT head (128^2); bound 6/255
// (measured 2026-12-20: demo dark-depth-halo 4.4/255, RMSE 4e-4, where the field is steep near
// 1 at this size; the others at most 2/255; at 512^2 on the CT head, the MRI and the demo at most
// 3/255, RMSE below 3e-4). That the comparison sees the filter where it matters: white-contour's
// threshold, unfiltered against filtered, differs by more.
TEST(ProfileFilter, LeftOutWhereEveryProfileIsOnePiece) {
    const glm::dvec3 k(0.0);
    EXPECT_FALSE(profileNeedsFilter(ColorRamp({{0, {k, 0}}, {1, {k, 1}}})));
    EXPECT_FALSE(profileNeedsFilter(ColorRamp({{0, {k, 0}}, {0.5, {k, 0.45}}, {1, {k, 0.9}}})));  // collinear
    EXPECT_FALSE(profileNeedsFilter(ColorRamp()));  // transparent
    EXPECT_TRUE(profileNeedsFilter(ColorRamp({{0, {k, 0}}, {0.3, {k, 0.8}}, {1, {k, 1}}})));  // bends at 0.3
    EXPECT_TRUE(profileNeedsFilter(ColorRamp({{0.2, {k, 0}}, {1, {k, 1}}})));  // bends at 0.2
    EXPECT_TRUE(profileNeedsFilter(ColorRamp({{0, {k, 1}}, {1, {k, 1}}})));  // a step at 0
    // Colour and opacity changing together: the premultiplied colour is quadratic, and the filter
    // adds w^2/12 of its curvature, a small fraction of a footprint w; left out too.
    EXPECT_FALSE(profileNeedsFilter(ColorRamp({{0, {k, 0}}, {1, {1, 1, 1, 1}}})));
    const auto v = std::make_shared<Volume>(makeDemoVolume(64));
    auto planFor = [&](const std::vector<std::string>& templates, bool filter) {
        Scene s = test::sceneFor(*v, 64, 64);
        s.halos.clear();
        for (const auto& t : templates) {
            Scene o = s;
            test::applyTemplate(o, t);
            s.halos.insert(s.halos.end(), o.halos.begin(), o.halos.end());
        }
        s.render.profileFilter = filter;
        return makeFramePlan(s, *v, 64, 64).filterMask;
    };
    EXPECT_EQ(planFor({"dark-depth-halo"}, true), 0);
    EXPECT_EQ(planFor({"dark-depth-halo", "directional-shadow"}, true), 0);
    EXPECT_EQ(planFor({"white-contour"}, true), 1);
    EXPECT_EQ(planFor({"dark-depth-halo", "cyan-glow"}, true), 2);  // channel by channel: the glow's only
    EXPECT_EQ(planFor({"cyan-glow", "dark-depth-halo", "white-contour"}, true), 5);
    EXPECT_EQ(planFor({"cyan-glow"}, false), 0);

    std::vector<std::pair<std::string, std::shared_ptr<Volume>>> scans = {{"demo", std::make_shared<Volume>(makeDemoVolume(96))}};
    if (auto ct = test::sharedScan("cthead_unc/CThead.nhdr")) scans.emplace_back("cthead", ct);
    Renderer& r = test::renderer();
    for (const auto& [name, vol] : scans) {
        r.setVolume(vol);
        auto render = [&](const std::string& t, bool filter, bool everywhere) {
            Scene s = test::sceneFor(*vol, 128, 128);
            if (name == "cthead") s.volume.orientation = "LPI";
            s.camera.orbit(20, 10);
            test::applyTemplate(s, t);
            s.render.profileFilter = filter;
            RenderOptions ro;
            ro.profileFilterEverywhere = everywhere;
            r.render(s, 128, 128, ro);
            return r.readImage();
        };
        for (const char* t : {"dark-depth-halo", "directional-shadow", "depth-fade"}) {
            const auto c = compareImages(render(t, true, false), render(t, true, true));
            std::printf("[metric] %s %s: unfiltered vs filtered max %.4f rmse %.6f\n", name.c_str(), t, c.maxAbs, c.rmse);
            EXPECT_LE(c.maxAbs, 6.0 / 255.0) << name << " " << t;
            EXPECT_LE(c.rmse, 1e-3) << name << " " << t;
        }
        const auto sharp = compareImages(render("white-contour", false, false), render("white-contour", true, false));
        std::printf("[metric] %s white-contour: unfiltered vs filtered max %.4f\n", name.c_str(), sharp.maxAbs);
        EXPECT_GT(sharp.maxAbs, 8.0 / 255.0) << name;
    }
}

// The filter is decided channel by channel: a halo looks the same whether or not another halo
// of the scene has a profile that needs the filter (with one decision for the frame, adding a
// sharp halo filtered the others too).
TEST(ProfileFilter, DecidedChannelByChannel) {
    const auto vol = std::make_shared<Volume>(makeDemoVolume(96));
    Renderer& r = test::renderer();
    r.setVolume(vol);
    auto render = [&](bool withSharp, bool everywhere) {
        Scene s = test::sceneFor(*vol, 128, 128);
        s.camera.orbit(20, 10);
        test::applyTemplate(s, "dark-depth-halo");
        if (withSharp) {
            Scene o = s;
            test::applyTemplate(o, "white-contour");
            HaloParams sharp = o.halos.at(0);
            sharp.focus.enabled = true;  // h_p = 0 everywhere: it never seeds, its field stays 0
            sharp.focus.point = glm::dvec3(1e6);
            sharp.focus.radius = 1e-3;
            sharp.focus.transition = 0;
            s.halos.push_back(sharp);
        }
        RenderOptions ro;
        ro.profileFilterEverywhere = everywhere;
        r.render(s, 128, 128, ro);
        return r.readImage();
    };
    const Image alone = render(false, false);
    const auto c = compareImages(alone, render(true, false));
    const auto f = compareImages(alone, render(false, true));
    std::printf("[metric] dark-depth-halo alone vs beside a sharp halo: max %.6f; the filter on it: max %.4f\n", c.maxAbs,
                f.maxAbs);
    EXPECT_LE(c.maxAbs, 1e-5);
    // What the frame-wide decision would have changed, 20x the bound above: 0.017 before the
    // seed mask filter (issue 35), 9.2e-4 since (the mask's filtered edge leaves the field
    // smooth where the one-piece profile's filter would act), 3.3e-4 since the phantom's edges
    // are a Gaussian point spread's (DemoVolume.cpp; was 40x until then).
    EXPECT_GT(f.maxAbs, 20 * 1e-5);
}

// Effective halo width: the field summed along the line from a disk's edge outwards (px).
double effectiveWidth(const std::vector<double>& f, int d) {
    double sum = 0;
    for (int y = kH / 2 + kRadii[d] + 1; y < kH; ++y) sum += f[y * kW + kCx[d]];
    return sum;
}

TEST(HaloGeneration, Figure4SpreadWidensMonotonically) {
    double last = -1;
    for (double d : {0.0, 0.7, 0.8, 0.9, 0.95, 1.0}) {
        const auto h = generateHaloFieldCpu(disks(), kW, kH, 4, d);
        const double w = effectiveWidth(h, 1);
        std::printf("[metric] d=%.2f effective width=%.2f px (H > 0.05: %.0f px)\n", d, w, haloWidth(h, 1, 0.05));
        EXPECT_GT(w, last) << "d=" << d;
        last = w;
    }
}

TEST(HaloGeneration, GlMatchesCpu) {
    const auto seeds = disks();
    std::vector<float> rgba(kW * kH * 4);
    for (int i = 0; i < kW * kH; ++i) {
        rgba[i * 4 + 0] = float(seeds[i]);
        rgba[i * 4 + 1] = float(seeds[i] * 0.5);
        rgba[i * 4 + 2] = float(seeds[(i * 7) % (kW * kH)]);
        rgba[i * 4 + 3] = 0.0f;
    }
    const glm::vec4 d(0.9f, 0.7f, 0.95f, 0.5f);
    const auto gl = test::renderer().generateHaloField(rgba, kW, kH, 4, d);
    for (int c = 0; c < 4; ++c) {
        std::vector<double> ch(kW * kH);
        for (int i = 0; i < kW * kH; ++i) ch[i] = rgba[i * 4 + c];
        const auto cpu = generateHaloFieldCpu(ch, kW, kH, 4, d[c]);
        double maxErr = 0;
        for (int i = 0; i < kW * kH; ++i) maxErr = std::max(maxErr, std::fabs(cpu[i] - gl[i * 4 + c]));
        EXPECT_LT(maxErr, 1e-5) << "channel " << c;
    }
}

// ---- Leave out what the scene does not need ----

TEST(LeaveOut, NoHaloIsTheReferenceRenderer) {
    auto v = demo();
    test::renderer().setVolume(v);
    Scene s = test::sceneFor(*v, 64, 64);
    const FrameStats ref = test::renderer().render(s, 64, 64);
    EXPECT_EQ(ref.chunks, 1);
    EXPECT_EQ(ref.generations, 0);
    EXPECT_EQ(ref.passes, 2);  // one slab pass over all slices, one final pass
    // Halos present but all disabled, or with zero opacity: the same work.
    s.halos = {baseHalo(HaloType::Emissive, {0, 0, 0}, 1), baseHalo(HaloType::Occlusive, {0, 0, 0}, 1)};
    s.halos[0].enabled = false;
    s.halos[1].opacityScale = 0;
    const FrameStats off = test::renderer().render(s, 64, 64);
    EXPECT_EQ(off.passes, ref.passes);
    EXPECT_EQ(off.features, ref.features);
    const Image a = test::renderer().readImage();
    s.halos.clear();
    test::renderer().render(s, 64, 64);
    EXPECT_EQ(compareImages(a, test::renderer().readImage()).maxAbs, 0.0);
}

TEST(LeaveOut, ShaderSpecialisedToTheScene) {
    auto v = demo();
    test::renderer().setVolume(v);
    Scene s = test::sceneFor(*v, 48, 48);
    HaloParams h = baseHalo(HaloType::Emissive, {0, 0, 0}, 1);
    h.valueInfluence = Curve();  // constant 1
    s.halos = {h};
    auto has = [](const FrameStats& st, const std::string& f) {
        for (const auto& x : st.features) if (x == f) return true;
        return false;
    };
    FrameStats st = test::renderer().render(s, 48, 48);
    EXPECT_TRUE(has(st, "HALOS"));
    EXPECT_FALSE(has(st, "HV_TEXTURE"));
    EXPECT_FALSE(has(st, "HD_TEXTURE"));
    EXPECT_FALSE(has(st, "FOCUS"));
    EXPECT_TRUE(has(st, "OCC_MASK 0"));
    s.halos[0].directionalInfluence.ranges = {{90, 40, 10}};
    s.halos[0].focus.enabled = true;
    s.halos[0].valueInfluence.setPoints({{0.2, 0}, {0.4, 1}});
    s.halos[0].type = HaloType::Occlusive;
    st = test::renderer().render(s, 48, 48);
    EXPECT_TRUE(has(st, "HV_TEXTURE"));
    EXPECT_TRUE(has(st, "HD_TEXTURE"));
    EXPECT_TRUE(has(st, "FOCUS"));
    EXPECT_TRUE(has(st, "OCC_MASK 1"));
    EXPECT_TRUE(has(st, "EMI_MASK 0"));
    // An occlusive-only scene needs no generation after the last slab.
    EXPECT_EQ(st.generations, st.chunks - 1);
}

} // namespace
