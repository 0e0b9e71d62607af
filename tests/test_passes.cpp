// The passes a halo frame draws (FrameStats::passes; docs/halo-pipeline.md, "What a pass costs on
// llvmpipe"): each pass ends llvmpipe's scene, so a halo frame's pass count is part of its cost
// and must not creep back. Metric: a frame's passes beyond its slab passes and the final pass,
// over the generations with work (CPU tile lists, whose every pass is a draw of its own), at
// Table 1's settings (M = 4, N = 4, 512²) on the demo. Bounds: what the code reaches, the
// gradient, N = 4 spreading passes and the update a generation (6), or 7 where the update takes
// two passes (a profile-filtered emissive halo), plus the depth window's last updates spread over
// the frame (0.1).
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/SceneIO.h"

using namespace halo;

namespace {

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(96));
    return v;
}

// The passes a generation with work of `preset`'s frame, at M = 4 and 512².
double passesPerGeneration(const std::string& preset) {
    Scene s = defaultScene(*demo());
    s.width = s.height = 512;
    test::applyTemplate(s, preset);
    s.haloSettings.slicesPerGeneration = 4;
    s.haloSettings.generations = 0;
    Renderer& r = test::renderer();
    r.setVolume(demo());
    RenderOptions o;
    o.tileLists = TileLists::Cpu;
    const FrameStats st = r.render(s, s.width, s.height, o);
    const int worked = st.generations - st.skippedGenerations;
    const double perGeneration = double(st.passes - st.chunks - st.seedOnlyDraws - 1) / std::max(1, worked);
    std::printf("[metric] %s, demo 512^2, M 4: %d passes, %d chunks, %d generations with work: %.3f passes a "
                "generation\n",
                preset.c_str(), st.passes, st.chunks, worked, perGeneration);
    EXPECT_GT(worked, 10) << preset << ": generations ran";
    return perGeneration;
}

} // namespace

TEST(PassCount, HaloFramePassesBounded) {
    EXPECT_LE(passesPerGeneration("dark-depth-halo"), 6.1);  // Table 1's one halo: one update pass
    EXPECT_LE(passesPerGeneration("cyan-glow"), 7.1);        // the filtered profile: a two-pass update
}
