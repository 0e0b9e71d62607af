// Tile termination (SlabPass.h, docs/halo-pipeline.md "Tile termination"): with halos active,
// whole tiles stop once their pixels, and the pixels of every tile within the halos' reach, are
// at least FramePlan::tileTermination opaque. Metric: the largest channel difference of the
// image against the same frame rendered without it; bound 1 - that opacity (all that the
// stopped samples, and the halos of the seeds they would have left, could still composite behind
// it), plus 1e-6 for float rounding. Each case also asks that tiles did stop and that the slab
// passes drew less: a bound that holds because nothing stopped would prove nothing.
#include "TestUtil.h"

#include "halo/SceneIO.h"

using namespace halo;

namespace {

struct Run {
    Image image;
    FrameStats stats;
};

Run render(const std::shared_ptr<Volume>& v, const Scene& s, bool termination) {
    Renderer& r = test::renderer();
    r.setVolume(v);
    RenderOptions o;
    o.tileTermination = termination;
    Run run;
    run.stats = r.render(s, s.width, s.height, o);
    run.image = r.readImage();
    return run;
}

void expectWithinBound(const std::shared_ptr<Volume>& v, const Scene& s, const std::string& name) {
    const Run off = render(v, s, false), on = render(v, s, true);
    const double bound = 1.0 - s.render.earlyTermination + 1e-6;
    const ImageDifference d = compareImages(off.image, on.image);
    std::printf("[metric] %s: termination %.3f stopped %.1f%% of the tiles, slab drew %.1f%% -> %.1f%%, max %.5f "
                "(bound %.5f) rmse %.6f\n",
                name.c_str(), s.render.earlyTermination, 100 * on.stats.terminatedFraction, 100 * off.stats.slabFraction,
                100 * on.stats.slabFraction, d.maxAbs, bound, d.rmse);
    EXPECT_LE(d.maxAbs, bound) << name << " at " << d.maxX << "," << d.maxY;
    EXPECT_EQ(off.stats.terminatedFraction, 0.0) << name;
    if (off.stats.slabFraction == 1.0) {
        // One pass over every slice: no halo is active (the label templates on a volume
        // without labels).
        EXPECT_EQ(on.stats.terminatedFraction, 0.0) << name;
        return;
    }
    EXPECT_GT(on.stats.terminatedFraction, 0.02) << name << ": no tile stopped";
    EXPECT_LT(on.stats.slabFraction, off.stats.slabFraction) << name;
}

// Dense from a value of 0.3 up: the demo's tissue hides what lies a few voxels behind it, and
// the opacity approaches 1 over several samples (a transfer function of opacity 1 would leave
// exactly nothing behind the termination opacity, and so would not test the bound).
void makeDense(Scene& s) {
    s.transferFunction = ColorRamp({{0.0, {0.0, 0.0, 0.0, 0.0}},
                                    {0.2, {0.8, 0.6, 0.5, 0.0}},
                                    {0.3, {0.9, 0.8, 0.7, 0.3}},
                                    {1.0, {1.0, 1.0, 1.0, 0.3}}});
}

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(64));
    return v;
}

// The demo at w x h with template `name`, made dense, at termination opacity `theta`.
Scene denseScene(int w, int h, const std::string& name, double theta) {
    Scene s = defaultScene(*demo());
    s.width = w;
    s.height = h;
    test::applyTemplate(s, name);
    makeDense(s);
    s.render.earlyTermination = theta;
    return s;
}

// Every built-in template on the dense demo, at the scenes' termination opacity and at a
// low one (0.9: more tiles stop, and the bound is large enough that a wrong reach would break it).
TEST(TileTermination, ImageChangesLessThanTheOpacityLeft) {
    for (const std::string& p : builtinPresetNames())
        for (double theta : {0.995, 0.9})
            expectWithinBound(demo(), denseScene(320, 288, p, theta), p + "_" + std::to_string(theta).substr(0, 5));
}

// A perspective view, turned, with an occlusive and an emissive halo of wider reach (N = 5).
TEST(TileTermination, WideReachPerspective) {
    Scene s = denseScene(416, 416, "depth-and-contour", 0.9);
    s.camera.projection = Projection::Perspective;
    s.camera.orbit(35, 20);
    s.haloSettings.spreadingPasses = 5;
    expectWithinBound(demo(), s, "perspective_N5");
}

// A halo field at half the frame's resolution (a figure twice the reference size): the seeds
// merge in a pass of their own, and the reach is counted in field pixels.
TEST(TileTermination, ReducedField) {
    Scene s = denseScene(448, 448, "dark-depth-halo", 0.9);
    s.haloSettings.referenceSize = 224;
    s.haloSettings.spreadingPasses = 3;
    expectWithinBound(demo(), s, "reduced_field");
}

// Off without halos (the rays' own early termination applies) and when the opacity asked is 1.
TEST(TileTermination, OnlyWithHalosAndAnOpacityBelowOne) {
    Scene s = defaultScene(*demo());
    s.width = s.height = 96;
    s.halos.clear();
    EXPECT_EQ(render(demo(), s, true).stats.terminatedFraction, 0.0);
    test::applyTemplate(s, "dark-depth-halo");
    s.render.earlyTermination = 1.0;
    EXPECT_EQ(render(demo(), s, true).stats.terminatedFraction, 0.0);
}

} // namespace

// Colour termination (FramePlan::colorTermination, docs/halo-pipeline.md "Colour termination"):
// with halos, a ray's samples behind opacity θ are neither shaded nor composited, but still seed.
// Metrics: the largest channel difference of the image against the same frame with every sample
// composited, bound 1 − θ + 1e-6 (what those samples would add lies behind θ, whatever comes
// after them: the image is I_θ + (1 − I_θ.a) X with X in [0, 1] either way); and the largest
// difference of the seeds, the last field and the running max A, bound 1e-6 (the seeds do not
// read the colour; on llvmpipe the tiles whose pixels are all behind θ are drawn by the
// seeds-only program, SEEDS_ONLY, whose seeds must be the main program's: measured 0 there, the
// 1e-6 for a driver that rounds the two programs' arithmetic differently). Each case also asks that
// something was left out: at θ = 0.9 the image must change, and with tile termination on the
// seeds-only program must have drawn.
namespace {

using test::Frame;

Frame renderColor(const Scene& s, bool tileTermination, bool colorTermination) {
    RenderOptions o;
    o.tileTermination = tileTermination;
    o.colorTermination = colorTermination;
    return test::renderFrame(demo(), s, o);
}

void expectColorTerminationBound(const Scene& s, const std::string& name, bool tileTermination) {
    const Frame off = renderColor(s, tileTermination, false), on = renderColor(s, tileTermination, true);
    const double theta = s.render.earlyTermination, bound = 1.0 - theta + 1e-6;
    const ImageDifference d = compareImages(off.image, on.image);
    const double seeds = std::max({test::largestDifference(off.buffers.seed, on.buffers.seed),
                                   test::largestDifference(off.buffers.field, on.buffers.field),
                                   test::largestDifference(off.buffers.accumulated, on.buffers.accumulated)});
    std::printf("[metric] %s%s: colour termination %.3f, image max %.5f (bound %.5f) rmse %.6f, halo buffers max %.3g "
                "(bound 1e-6), seeds-only draws %d of %d chunks\n",
                name.c_str(), tileTermination ? "" : " (no tile termination)", theta, d.maxAbs, bound, d.rmse, seeds,
                on.stats.seedOnlyDraws, on.stats.chunks);
    EXPECT_LE(d.maxAbs, bound) << name << " at " << d.maxX << "," << d.maxY;
    EXPECT_LE(seeds, 1e-6) << name << ": the seeds changed";
    EXPECT_EQ(off.stats.seedOnlyDraws, 0) << name;
    if (off.stats.slabFraction == 1.0) return;  // no halo active (the label templates on the demo)
    if (theta < 0.95) {
        EXPECT_GT(d.maxAbs, 1e-3) << name << ": nothing was left out";
    }
    if (tileTermination) {
        EXPECT_GT(on.stats.seedOnlyDraws, 0) << name << ": no tile drawn seeds-only";
    }
}

// Every template on the dense demo, at the scenes' opacity and a low one, with tile termination
// (the opaque tiles drawn seeds-only) and without it (the branch in the sample loop alone).
TEST(ColorTermination, ImageChangesLessThanTheOpacityLeftAndSeedsStay) {
    for (const std::string& p : builtinPresetNames())
        for (double theta : {0.995, 0.9})
            for (bool tiles : {true, false})
                expectColorTerminationBound(denseScene(256, 224, p, theta), p + "_" + std::to_string(theta).substr(0, 5), tiles);
}

// Seed sub-steps between the crossings, one surface sample and a perspective view: the seeds-only
// loop must keep the crossings' previous point through the sub-steps as the main loop does.
TEST(ColorTermination, SeedSubstepsAndPerspective) {
    Scene s = denseScene(256, 256, "depth-and-contour", 0.9);
    s.render.seedSubsteps = 3;
    s.render.surfaceSubsamples = 1;
    s.camera.projection = Projection::Perspective;
    s.camera.orbit(35, 20);
    expectColorTerminationBound(s, "substeps_perspective", true);
    s.render.seedCrossings = false;  // the sub-steps about the sample instead (slab_substeps.glsl)
    expectColorTerminationBound(s, "substeps_no_crossings", true);
}

// The CPU reference mirrors it: the same bound on its image, and its seeds, field and A the same
// to the last bit (double precision, the same code), on every template at a small size.
TEST(ColorTermination, CpuReferenceWithinTheOpacityLeft) {
    for (const std::string& p : builtinPresetNames())
        for (double theta : {0.995, 0.9}) {
            const Scene s = denseScene(96, 80, p, theta);
            CpuRenderOptions off, on;
            off.colorTermination = false;
            CpuFrameBuffers bOff, bOn;
            const Image a = renderCpuReference(*demo(), s, s.width, s.height, off, &bOff);
            const Image b = renderCpuReference(*demo(), s, s.width, s.height, on, &bOn);
            const ImageDifference d = compareImages(a, b);
            const bool same = bOff.lastSeed == bOn.lastSeed && bOff.lastField == bOn.lastField && bOff.accumulated == bOn.accumulated;
            std::printf("[metric] cpu %s_%.3f: image max %.5f (bound %.5f), halo buffers %s\n", p.c_str(), theta, d.maxAbs,
                        1.0 - theta + 1e-6, same ? "identical" : "differ");
            EXPECT_LE(d.maxAbs, 1.0 - theta + 1e-6) << p << " at " << d.maxX << "," << d.maxY;
            EXPECT_TRUE(same) << p;
            if (theta < 0.95 && bOn.generations > 0) {
                EXPECT_GT(d.maxAbs, 1e-3) << p << ": nothing was left out";
            }
        }
}

} // namespace
