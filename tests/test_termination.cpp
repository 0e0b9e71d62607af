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
