// The frame plan both implementations read, and the constants the shaders are given: a plan
// says which channels are active and of which kind, how slices fall into chunks and how long a
// field waits; every constant reaches the shaders as a #define that reads back as the same value.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/GlBindings.h"

#include <cstdlib>
#include <map>

using namespace halo;

TEST(PipelineConstants, EveryDefineReadsBackAsItsValue) {
    std::map<std::string, double> defs;
    for (const std::string& d : shaderConstantDefines()) {
        const auto space = d.find(' ');
        ASSERT_NE(space, std::string::npos) << d;
        char* end = nullptr;
        const double v = std::strtod(d.c_str() + space + 1, &end);
        EXPECT_EQ(*end, '\0') << "not a number: " << d;
        EXPECT_TRUE(defs.emplace(d.substr(0, space), v).second) << "defined twice: " << d;
    }
    EXPECT_EQ(defs.at("TF_SIZE"), kTfSize);
    EXPECT_EQ(defs.at("HV_SIZE"), kHvSize);
    EXPECT_EQ(defs.at("HD_SIZE"), kHdSize);
    EXPECT_EQ(defs.at("PROFILE_SIZE"), kProfileSize);
    EXPECT_EQ(defs.at("MAX_HALOS"), kMaxHalos);
    EXPECT_EQ(defs.at("SEED_EDGE_CAP"), kSeedEdgeCap);
    EXPECT_EQ(defs.at("PROFILE_FADE"), kProfileFade);
    EXPECT_EQ(defs.at("GRADIENT_EPSILON"), kGradientEpsilon);
    EXPECT_EQ(defs.at("DIRECTION_EPSILON"), kDirectionEpsilon);
    EXPECT_EQ(defs.at("POW_MIN_BASE"), kPowMinBase);
    EXPECT_EQ(defs.at("UNIT_VOLUME"), kUnitVolume);
    EXPECT_EQ(defs.at("UNIT_H0"), kUnitH0);
    // Units are distinct: a pass never has to restore another's binding.
    std::map<double, std::string> units;
    for (const auto& [name, v] : defs)
        if (name.rfind("UNIT_", 0) == 0) {
            EXPECT_TRUE(units.emplace(v, name).second) << name << " shares a unit";
        }
    EXPECT_GE(units.size(), 15u);
}

namespace {
HaloParams makeHalo(HaloType type) {
    HaloParams h;
    h.type = type;
    return h;
}
} // namespace

TEST(FramePlan, ChannelsChunksAndTheDepthWindow) {
    const Volume v = makeDemoVolume(32);
    Scene s = defaultScene(v);
    s.halos = {makeHalo(HaloType::Emissive), makeHalo(HaloType::Occlusive), makeHalo(HaloType::Emissive), makeHalo(HaloType::Emissive)};
    s.halos[2].enabled = false;
    s.halos[3].opacityScale = 0;  // inactive as well
    s.halos[1].gradientScale = 3;
    s.haloSettings.slicesPerGeneration = 4;
    s.haloSettings.generations = 0;
    s.haloSettings.depthWindow = 4;
    s.render.sampleDistance = 0.5;
    const FramePlan p = makeFramePlan(s, v, 64, 48);
    EXPECT_EQ(p.emissiveMask, 1);
    EXPECT_EQ(p.occlusiveMask, 2);
    EXPECT_TRUE(p.halos[0].active && p.halos[0].emissive);
    EXPECT_TRUE(p.halos[1].active && !p.halos[1].emissive);
    EXPECT_FALSE(p.halos[2].active);
    EXPECT_FALSE(p.halos[3].active);
    EXPECT_EQ(p.halos[1].gradientScale, 3);
    EXPECT_DOUBLE_EQ(p.halos[0].gradientScale, autoGradientScale(v));  // "auto" resolved
    EXPECT_EQ(p.M, 4);
    EXPECT_EQ(p.chunks, (p.setup.sliceCount + 3) / 4);
    EXPECT_EQ(p.chunkFirst(1), 4);
    EXPECT_EQ(p.chunkLast(p.chunks - 1), p.setup.sliceCount - 1);
    // 4 voxels of depth over chunks of 4 slices of 0.5 voxel, from the chunk's middle: 1.5
    // generations, 2 whole ones mixed half and half with the next.
    EXPECT_EQ(p.lag, 2);
    EXPECT_DOUBLE_EQ(p.lagBlend, 0.5);
    EXPECT_EQ(p.seedSubsteps, s.render.seedSubsteps);
    EXPECT_GT(p.termination, 1.0);  // hidden structures still seed: rays never stop

    s.halos.clear();
    const FramePlan none = makeFramePlan(s, v, 64, 48);
    EXPECT_FALSE(none.anyHalo());
    EXPECT_EQ(none.chunks, 1);  // the reference renderer: one pass over every slice
    EXPECT_EQ(none.lag, 0);
    EXPECT_EQ(none.lagBlend, 0);
    EXPECT_EQ(none.seedSubsteps, 1);
    EXPECT_EQ(none.termination, s.render.earlyTermination);
}

// The depth window in generations (haloLag): L = W / D - 1/2 for chunks of depth D, waited as
// ceil(L) whole generations and the rest as the next field's share; nothing waits for L <= 0.
TEST(FramePlan, DepthWindowInFractionsOfAGeneration) {
    HaloSharedSettings h;
    h.depthWindow = 4;
    auto check = [&](double ds, int m, int lag, double blend) {
        const HaloLag l = haloLag(h, ds, m);
        EXPECT_EQ(l.generations, lag) << ds << " x " << m;
        EXPECT_NEAR(l.blend, blend, 1e-12) << ds << " x " << m;
    };
    check(0.125, 1, 32, 0.5);  // the converged render: 31.5 generations
    check(0.5, 2, 4, 0.5);     // the sharp templates
    check(0.5, 8, 1, 0.5);     // 0.5 generations: the next field's half at once
    check(1.25, 1, 3, 0.3);    // 3.2 - 0.5 = 2.7
    check(2.0, 4, 0, 0.0);     // 0.5 - 0.5: no wait
    check(4.0, 4, 0, 0.0);     // below 0
    h.depthWindow = 0;
    check(0.5, 4, 0, 0.0);
}

// Generations paced by depth (HaloSharedSettings::generations, the scenes' default): a frame's M
// is its slices over G, rounded up, so it runs at most G generations whatever its sample
// distance or the volume's size. Stated: (1) a volume 256 voxels deep at Δs 0.5 (512 slices)
// gets the paper's M = 4 and 128 chunks; (2) one twice as deep at half Δs (4x the slices) gets the
// same number of chunks at 4x the M, and so does the first at half Δs (2x M); (3) in no pose of
// a turning volume does a frame run more than G chunks; (4) generations 0 is M as given, as files
// before version 17 and halo-bench table1 have it.
TEST(FramePlan, GenerationsPacedByDepth) {
    auto plan = [](glm::ivec3 dims, double ds, int generations, double turn = 0) {
        const Volume v(dims, VoxelType::UInt8, {1, 1, 1});
        Scene s = defaultScene(v);
        s.halos = {makeHalo(HaloType::Emissive)};
        s.render.sampleDistance = ds;
        s.camera.orbit(turn, 0.3 * turn);
        s.haloSettings.generations = generations;
        return makeFramePlan(s, v, 16, 16);
    };
    const int g = int(param::kGenerations.def);
    ASSERT_EQ(g, 128);
    ASSERT_EQ(HaloSharedSettings{}.generations, g);  // what scenes use
    const glm::ivec3 deep{256, 256, 8}, deeper{512, 512, 8};  // deep along the view, x or y
    const FramePlan a = plan(deep, 0.5, g), b = plan(deeper, 0.25, g), c = plan(deep, 0.25, g);
    std::printf("[metric] slices / M / chunks: 256 deep ds 0.5 %d / %d / %d; 512 deep ds 0.25 %d / %d / %d; "
                "256 deep ds 0.25 %d / %d / %d\n", a.setup.sliceCount, a.M, a.chunks, b.setup.sliceCount, b.M, b.chunks,
                c.setup.sliceCount, c.M, c.chunks);
    ASSERT_EQ(a.setup.sliceCount, 512) << "the view looks along the volume's depth";
    EXPECT_EQ(a.M, 4);
    EXPECT_EQ(a.chunks, 128);
    EXPECT_EQ(b.setup.sliceCount, 4 * a.setup.sliceCount);
    EXPECT_EQ(b.M, 4 * a.M);
    EXPECT_EQ(b.chunks, a.chunks);
    EXPECT_EQ(c.M, 2 * a.M);
    EXPECT_EQ(c.chunks, a.chunks);
    for (double turn : {10.0, 35.0, 60.0, 125.0}) {
        const FramePlan t = plan(deep, 0.5, g, turn);
        EXPECT_LE(t.chunks, g) << turn << " degrees: " << t.setup.sliceCount << " slices, M " << t.M;
        EXPECT_GT(t.chunks, g / 2) << turn << " degrees";  // M is the least that keeps to G
    }
    EXPECT_EQ(plan(deep, 0.5, 7).chunks, 7);  // 512 slices, M 74: 7 chunks
    // The explicit alternative: a generation every M slices.
    const FramePlan m = plan(deeper, 0.25, 0);
    EXPECT_EQ(m.M, HaloSharedSettings{}.slicesPerGeneration);
    EXPECT_EQ(m.chunks, (m.setup.sliceCount + m.M - 1) / m.M);
    // Never more often than the scene's M: a volume 64 deep at ds 0.5 (128 slices) keeps M 4.
    const FramePlan small = plan({64, 64, 8}, 0.5, g);
    EXPECT_EQ(small.M, HaloSharedSettings{}.slicesPerGeneration);
    EXPECT_EQ(small.chunks, 32);
    EXPECT_EQ(slicesPerGeneration(HaloSharedSettings{}, 0), HaloSharedSettings{}.slicesPerGeneration);
}
