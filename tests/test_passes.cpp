// The passes a halo frame draws, and the update drawn in the spreading passes' framebuffers
// (RenderOptions::joinUpdate; docs/halo-pipeline.md, "What a pass costs on llvmpipe").
// Metrics: (1) the largest difference of the image and, with tile termination off, of the seeds,
// the last field and the running max, joined against separate updates: bound 0 (the same draws
// of the same programs over the same tiles, in one framebuffer instead of two), on the CPU's
// tile lists and on the GPU's, every template and the depth window's cases. (2) The frame's
// passes with a scene of their own (FrameStats::passes - joinedPasses; CPU tile lists) at most chunks + 1 +
// (N + 1) a generation with work + 2 for each update that cannot be joined (the first `lag`
// generations' and the last ones'): a halo frame's own passes cannot creep back.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/SceneIO.h"

using namespace halo;

namespace {

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(96));
    return v;
}

struct Frame {
    Image image;
    HaloBuffers buffers;
    FrameStats stats;
};

Frame render(const Scene& s, TileLists lists, bool join) {
    Renderer& r = test::renderer();
    r.setVolume(demo());
    RenderOptions o;
    o.tileLists = lists;
    o.tileTermination = false;  // it changes the buffers behind opaque pixels (test_termination)
    o.joinUpdate = join;
    Frame f;
    f.stats = r.render(s, s.width, s.height, o);
    f.image = r.readImage();
    f.buffers = r.readHaloBuffers();
    return f;
}

double largest(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return 1e30;
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, double(std::fabs(a[i] - b[i])));
    return m;
}

// The own passes' bound of metric (2) for a frame's statistics and plan.
int ownPassBound(const FrameStats& st, const FramePlan& plan) {
    const int worked = st.generations - st.skippedGenerations;
    const int unjoined = 2 * (plan.lag + 2);  // the first lag generations, the last, finish's; two passes each
    return st.chunks + 1 + worked * (plan.field.passes + 1) + unjoined;
}

// Returns the joined passes of the frame (0 where nothing could be joined).
int expectSame(const Scene& s, const std::string& name) {
    const FramePlan plan = makeFramePlan(s, *demo(), s.width, s.height);
    int joined = 0;
    for (TileLists lists : {TileLists::Cpu, TileLists::Gpu}) {
        const std::string what = name + (lists == TileLists::Gpu ? " (GPU lists)" : "");
        const Frame a = render(s, lists, false), b = render(s, lists, true);
        const double image = compareImages(a.image, b.image).maxAbs;
        const int own = b.stats.passes - b.stats.joinedPasses;
        std::printf("[metric] %s: joined vs separate update: image max %.3g; passes %d (%d joined, %d own, bound %d) "
                    "against %d\n",
                    what.c_str(), image, b.stats.passes, b.stats.joinedPasses, own, ownPassBound(b.stats, plan),
                    a.stats.passes);
        EXPECT_EQ(image, 0.0) << what;
        EXPECT_EQ(largest(a.buffers.seed, b.buffers.seed), 0.0) << what << ": seeds";
        EXPECT_EQ(largest(a.buffers.field, b.buffers.field), 0.0) << what << ": last field";
        EXPECT_EQ(largest(a.buffers.accumulated, b.buffers.accumulated), 0.0) << what << ": running max";
        EXPECT_EQ(a.stats.joinedPasses, 0) << what;
        EXPECT_EQ(a.stats.passes, b.stats.passes) << what << ": the same draws";
        // The GPU's lists draw their copies and every generation's (empty) lists: the bound is the CPU's.
        if (lists == TileLists::Cpu) EXPECT_LE(own, ownPassBound(b.stats, plan)) << what;
        if (plan.lag >= 2) EXPECT_GT(b.stats.joinedPasses, 0) << what << ": the joined path ran";
        else EXPECT_EQ(b.stats.joinedPasses, 0) << what << ": the update needs the field being made";
        joined = std::max(joined, b.stats.joinedPasses);
    }
    return joined;
}

Scene demoScene(int w, int h, const std::string& preset) {
    Scene s = defaultScene(*demo());
    s.width = w;
    s.height = h;
    test::applyTemplate(s, preset);
    return s;
}

} // namespace

// Every template (emissive, occlusive, profile-filtered two-pass updates, several halos), at a
// size whose edge tiles are cut and with a turned view.
TEST(JoinedUpdate, SameImageAndBuffersAsSeparate) {
    int joined = 0;
    for (const std::string& p : builtinPresetNames()) {
        Scene s = demoScene(250, 226, p);
        s.camera.orbit(30, 15);
        if (!makeFramePlan(s, *demo(), s.width, s.height).anyHalo()) continue;  // label templates: no labels here
        joined = std::max(joined, expectSame(s, p));
    }
    EXPECT_GT(joined, 0);
}

// The depth window's cases: one slot (not joined: the update mixes the field being made), two
// mixed, several mixed, several alone; two groups of halos (layered images).
TEST(JoinedUpdate, DepthWindowsAndGroups) {
    for (int m : {1, 2, 4, 0}) {
        Scene w = demoScene(200, 168, "cyan-glow");
        w.haloSettings.slicesPerGeneration = std::max(m, 1);
        if (m == 0) w.haloSettings.depthWindow = 3.75;  // 7 slots, alone (lagBlend 0) at M = 1
        const FramePlan plan = makeFramePlan(w, *demo(), w.width, w.height);
        expectSame(w, "cyan-glow_M" + std::to_string(m) + "_lag" + std::to_string(plan.lag));
    }
    Scene g = demoScene(200, 168, "depth-and-contour");
    while (g.halos.size() < 6) g.halos.push_back(g.halos[g.halos.size() % 2]);
    ASSERT_EQ(makeFramePlan(g, *demo(), g.width, g.height).groups, 2);
    expectSame(g, "six_halos");
}

// Table 1's one halo (dark-depth-halo, M = 4, N = 4) on the demo at 512²: the pass count of
// metric (2), and at most 5 own passes a generation with work (the gradient, 4 spreading
// passes; the slab pass a chunk and the final pass besides), where separate updates took 6.
TEST(PassCount, HaloFrameOwnPassesBounded) {
    Scene s = demoScene(512, 512, "dark-depth-halo");
    s.haloSettings.slicesPerGeneration = 4;
    s.haloSettings.generations = 0;
    const FramePlan plan = makeFramePlan(s, *demo(), s.width, s.height);
    ASSERT_GE(plan.lag, 2);
    const Frame f = render(s, TileLists::Cpu, true);
    const int own = f.stats.passes - f.stats.joinedPasses, worked = f.stats.generations - f.stats.skippedGenerations;
    const double perGeneration = double(own - f.stats.chunks - 1) / std::max(1, worked);
    std::printf("[metric] demo 512^2, one halo, M 4: %d passes, %d joined, %d own; %d chunks, %d generations with work; "
                "%.3f own passes a generation beyond the slab's (bound 5.1)\n",
                f.stats.passes, f.stats.joinedPasses, own, f.stats.chunks, worked, perGeneration);
    EXPECT_LE(own, ownPassBound(f.stats, plan));
    EXPECT_LE(perGeneration, 5.1);
}
