// The tile lists made on the GPU (render/gl/src/pipeline/GpuTileLists.h; docs/halo-pipeline.md,
// "Tile lists on the GPU") against those the CPU makes from the marks it reads back after every
// chunk (RenderOptions::tileLists).
// Metrics: (1) the largest difference of the image, and with tile termination off of the seeds,
// the last field and the running max, GPU lists against CPU lists: bound 0 (the same tiles drawn
// by the same programs; only the order of the points differs, and tiles do not overlap); the
// frame's tile statistics equal. (2) FrameStats::waits, the times render() made the CPU wait
// for the GPU (gl/Waits.h): with GPU lists at most 3 a frame (the frame's glFinish, the
// statistics' read, a whole-field generation's query results) and the same at twice the
// slices; the CPU lists' count, at least one a chunk, shows that the counter sees the read-backs.
#include "TestUtil.h"

#include "halo/FramePlan.h"
#include "halo/SceneIO.h"

#include <cstdlib>

using namespace halo;

namespace {

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(96));
    return v;
}

using test::Frame;

Frame render(const Scene& s, TileLists where, bool termination) {
    RenderOptions o;
    o.tileLists = where;
    o.tileTermination = termination;
    return test::renderFrame(demo(), s, o);
}

// Returns the fraction of the tiles tile termination stopped. `reduced`: a reduced field, whose
// limited generations draw field tiles (GpuTileLists::generationListsScaled): fewer than the
// whole field's, as on the CPU's lists.
double expectSame(const Scene& s, const std::string& name, bool reduced = false) {
    double stopped = 0;
    for (bool termination : {false, true}) {
        const Frame cpu = render(s, TileLists::Cpu, termination), gpu = render(s, TileLists::Gpu, termination);
        const std::string what = name + (termination ? " (tile termination)" : "");
        EXPECT_TRUE(gpu.stats.gpuTileLists) << what;
        EXPECT_FALSE(cpu.stats.gpuTileLists) << what;
        const double image = compareImages(cpu.image, gpu.image).maxAbs;
        std::printf("[metric] %s: GPU vs CPU tile lists: image max %.3g; slab %.4f / %.4f, generated %.4f / %.4f, "
                    "skipped %d / %d, stopped %.4f / %.4f; waits %d / %d\n",
                    what.c_str(), image, gpu.stats.slabFraction, cpu.stats.slabFraction, gpu.stats.generatedFraction,
                    cpu.stats.generatedFraction, gpu.stats.skippedGenerations, cpu.stats.skippedGenerations,
                    gpu.stats.terminatedFraction, cpu.stats.terminatedFraction, gpu.stats.waits, cpu.stats.waits);
        EXPECT_EQ(image, 0.0) << what;
        EXPECT_DOUBLE_EQ(gpu.stats.slabFraction, cpu.stats.slabFraction) << what;
        EXPECT_DOUBLE_EQ(gpu.stats.generatedFraction, cpu.stats.generatedFraction) << what;
        EXPECT_EQ(gpu.stats.skippedGenerations, cpu.stats.skippedGenerations) << what;
        if (reduced) {
            EXPECT_LT(gpu.stats.generatedFraction, 0.9) << what;
        }
        EXPECT_DOUBLE_EQ(gpu.stats.terminatedFraction, cpu.stats.terminatedFraction) << what;
        EXPECT_LE(gpu.stats.waits, 3) << what;
        stopped = std::max(stopped, gpu.stats.terminatedFraction);
        if (termination) continue;  // it changes the buffers behind opaque pixels
        EXPECT_EQ(test::largestDifference(cpu.buffers.seed, gpu.buffers.seed), 0.0) << what << ": seeds";
        EXPECT_EQ(test::largestDifference(cpu.buffers.field, gpu.buffers.field), 0.0) << what << ": last field";
        EXPECT_EQ(test::largestDifference(cpu.buffers.accumulated, gpu.buffers.accumulated), 0.0) << what << ": running max";
    }
    return stopped;
}

Scene demoScene(int w, int h, const std::string& preset) {
    Scene s = defaultScene(*demo());
    s.width = w;
    s.height = h;
    test::applyTemplate(s, preset);
    return s;
}

// Every template, at a size whose edge tiles are cut (250 x 226: the copies and the points
// clipped there) and with a turned view.
TEST(TileLists, GpuListsDrawTheSameAsCpuLists) {
    double stopped = 0;  // tile termination must have stopped tiles somewhere
    for (const std::string& p : builtinPresetNames()) {
        Scene s = demoScene(250, 226, p);
        s.camera.orbit(30, 15);
        if (!makeFramePlan(s, *demo(), s.width, s.height).anyHalo()) continue;  // the label templates: no labels here
        stopped = std::max(stopped, expectSame(s, p));
    }
    EXPECT_GT(stopped, 0.05);
}

// The depth window's cases: no window, one slot mixed with the field just made, several slots
// mixed, several slots alone; two groups of halos (layered images, copied layer by layer); a
// reduced field (the passes' lists of field tiles), alone and in a depth window with several
// slots mixed (the copies' lists of field tiles).
TEST(TileLists, DepthWindowsGroupsAndReducedField) {
    Scene s = demoScene(200, 168, "depth-and-contour");
    s.haloSettings.depthWindow = 0;
    expectSame(s, "no_window");
    for (int m : {1, 2, 8, 0}) {
        Scene w = demoScene(200, 168, "cyan-glow");
        w.haloSettings.slicesPerGeneration = std::max(m, 1);
        if (m == 0) w.haloSettings.depthWindow = 3.75;  // 7 slots, alone (lagBlend 0) at M = 1
        const FramePlan plan = makeFramePlan(w, *demo(), w.width, w.height);
        expectSame(w, "cyan-glow_M" + std::to_string(m) + "_lag" + std::to_string(plan.lag) + "_blend" +
                          std::to_string(plan.lagBlend).substr(0, 4));
    }
    Scene g = demoScene(200, 168, "depth-and-contour");
    const std::vector<HaloParams> two = g.halos;
    for (int k = 0; k < 2; ++k)
        for (HaloParams h : two) {
            h.spread = 0.5 + 0.2 * k;  // other halos, the same kinds
            g.halos.push_back(h);
        }
    ASSERT_GT(makeFramePlan(g, *demo(), g.width, g.height).groups, 1);
    expectSame(g, "two_groups");
    Scene r = demoScene(320, 320, "dark-depth-halo");
    r.haloSettings.referenceSize = 160;
    expectSame(r, "reduced_field", true);
    Scene rw = demoScene(300, 264, "cyan-glow");
    rw.haloSettings.referenceSize = 150;
    rw.haloSettings.halfResolution = true;
    rw.haloSettings.slicesPerGeneration = 2;
    const FramePlan rp = makeFramePlan(rw, *demo(), rw.width, rw.height);
    ASSERT_GT(rp.lag, 1);
    expectSame(rw, "reduced_field_window_lag" + std::to_string(rp.lag) + "_blend" + std::to_string(rp.lagBlend).substr(0, 4),
               true);
}

// The bound on waits at the size of Table 1 (512^2 demo, one halo), M = 1 and M = 4, and at
// twice the slices (half the sample distance): the same count.
TEST(TileLists, WaitsAFrameDoNotGrowWithTheSlices) {
    for (int m : {1, 4}) {
        Scene s = demoScene(512, 512, "dark-depth-halo");
        s.haloSettings.slicesPerGeneration = m;
        const Frame gpu = render(s, TileLists::Gpu, true), cpu = render(s, TileLists::Cpu, true);
        Scene fine = s;
        fine.render.sampleDistance = s.render.sampleDistance / 2;
        const Frame gpuFine = render(fine, TileLists::Gpu, true);
        std::printf("[metric] 512^2 demo, M = %d: waits a frame, GPU lists %d (%d chunks), at twice the slices %d "
                    "(%d chunks); CPU lists %d\n",
                    m, gpu.stats.waits, gpu.stats.chunks, gpuFine.stats.waits, gpuFine.stats.chunks, cpu.stats.waits);
        EXPECT_TRUE(gpu.stats.gpuTileLists);
        EXPECT_LE(gpu.stats.waits, 3);
        EXPECT_EQ(gpuFine.stats.waits, gpu.stats.waits);
        EXPECT_GT(gpuFine.stats.chunks, gpu.stats.chunks);
        EXPECT_GE(cpu.stats.waits, cpu.stats.chunks) << "the counter misses the CPU lists' read-backs";
        // Automatic: the GPU's lists, except on a software rasteriser (llvmpipe), where the CPU's
        // pay (unless HALO_TILE_LISTS says otherwise).
        const bool software = test::renderer().glInfo().find("llvmpipe") != std::string::npos;
        if (!std::getenv("HALO_TILE_LISTS")) {
            EXPECT_EQ(render(s, TileLists::Automatic, true).stats.gpuTileLists, !software);
        }
    }
}

} // namespace
