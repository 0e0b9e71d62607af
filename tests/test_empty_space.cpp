// Empty-space skipping per ray (RenderOptions::brickRanges, docs/halo-pipeline.md "Empty space"):
// each ray's slice range is narrowed to the span from the first to the last 8^3 brick it meets
// whose values can show (the transfer function's opacity) or seed an active halo. Metric: the
// largest channel difference of the image, and of the seed, field and running-max buffers,
// against the same frame whose rays span the box of all such bricks; bound 1e-6 (float
// rounding: the samples left out read only values of opacity 0 and seed 0). Each case also asks
// that the rays took at most 80% of the box's samples, so that the bound cannot hold because
// nothing was skipped.
#include "TestUtil.h"

#include "halo/SceneIO.h"

using namespace halo;

namespace {

struct Run {
    Image image;
    HaloBuffers buffers;
    FrameStats stats;
};

Run render(const std::shared_ptr<Volume>& v, const Scene& s, bool brickRanges) {
    Renderer& r = test::renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    RenderOptions o;
    o.brickRanges = brickRanges;
    o.tileTermination = false;  // it changes the buffers behind opaque pixels
    Run run;
    run.stats = r.render(s, s.width, s.height, o);
    run.image = r.readImage();
    if (!s.halos.empty()) run.buffers = r.readHaloBuffers();
    return run;
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
    EXPECT_EQ(a.size(), b.size());
    double m = 0;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) m = std::max(m, double(std::fabs(a[i] - b[i])));
    return m;
}

void expectSame(const std::shared_ptr<Volume>& v, const Scene& s, const std::string& name) {
    const Run box = render(v, s, false), rays = render(v, s, true);
    const ImageDifference d = compareImages(box.image, rays.image);
    const double seeds = maxDifference(box.buffers.seed, rays.buffers.seed);
    const double field = maxDifference(box.buffers.field, rays.buffers.field);
    const double acc = maxDifference(box.buffers.accumulated, rays.buffers.accumulated);
    const double fraction = rays.stats.raySamples / box.stats.raySamples;
    std::printf("[metric] %s: samples %.0f -> %.0f (%.1f%%), slab drew %.1f%% -> %.1f%% of the tiles, image max %.2g, "
                "seeds %.2g, field %.2g, running max %.2g\n",
                name.c_str(), box.stats.raySamples, rays.stats.raySamples, 100 * fraction, 100 * box.stats.slabFraction,
                100 * rays.stats.slabFraction, d.maxAbs, seeds, field, acc);
    constexpr double kBound = 1e-6;
    EXPECT_LE(d.maxAbs, kBound) << name << " at " << d.maxX << "," << d.maxY;
    EXPECT_LE(seeds, kBound) << name;
    EXPECT_LE(field, kBound) << name;
    EXPECT_LE(acc, kBound) << name;
    EXPECT_LE(fraction, 0.8) << name << ": the rays skipped too little to test anything";
}

std::shared_ptr<Volume> demo() {
    static auto v = std::make_shared<Volume>(makeDemoVolume(64));
    return v;
}

// The demo without halos and with every built-in template, turned so that rays cross bricks
// obliquely, orthographic and perspective.
TEST(EmptySpace, PerRayRangesChangeNothing) {
    for (bool perspective : {false, true})
        for (const std::string& p : [] {
                 std::vector<std::string> names = builtinPresetNames();
                 names.insert(names.begin(), "");
                 return names;
             }()) {
            Scene s = defaultScene(*demo());
            s.width = 112;
            s.height = 96;
            s.camera.orbit(35, 25);
            s.camera.projection = perspective ? Projection::Perspective : Projection::Orthographic;
            s.camera.fitTight(demo()->extent(), 112.0 / 96.0);
            s.halos.clear();
            if (!p.empty()) test::applyTemplate(s, p);
            expectSame(demo(), s, (p.empty() ? std::string("no-halos") : p) + (perspective ? "_persp" : "_ortho"));
        }
}

// A crop box and a clip plane cut the rays first; the bricks narrow what is left.
TEST(EmptySpace, WithCropBoxAndClipPlane) {
    Scene s = defaultScene(*demo());
    s.width = s.height = 96;
    test::applyTemplate(s, "dark-depth-halo");
    s.clipping.cropLo = {0.1, 0.0, 0.2};
    s.clipping.cropHi = {0.9, 0.8, 1.0};
    ClipPlane pl;
    pl.enabled = true;
    pl.point = {0, 0, 5};
    pl.normal = glm::normalize(glm::dvec3(0.3, 0.2, 1.0));
    s.clipping.planes.push_back(pl);
    expectSame(demo(), s, "crop_and_plane");
}

} // namespace
