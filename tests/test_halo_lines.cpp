// Halo lines at the view's size look like a large export's (issue 35): a figure at 384^2 against
// its 1536^2 render box-downsampled to 384^2, stripe measure (stripeMeasure: 99.5th percentile of
// the difference of the two images' high-pass, 1/255), with halos against the same pair without.
// The lines are the seed mask cut into the glow (halos lie outside their objects) and the
// sharp-border profiles' thresholds; at 1536^2 the field lives at the reference size (512) from
// the mean seeds, at 384^2 at the frame's resolution from point-sampled seeds, which the update's
// mask filters (kSeedMaskTap* in PipelineConstants.h; docs/halo-pipeline.md, "Seed mask filter").
// The goal of issue 35 is 1.5x the no-halo pair; what holds today is the bound below (see there).
// Slow on llvmpipe: two 1536^2 renders a test.
#include <gtest/gtest.h>

#include <cstdio>

#include "TestUtil.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

struct Pair {
    double halos = 0, plain = 0;  // stripe measures, 1/255
    double ratio() const { return halos / plain; }
};

Pair stripePair(const std::shared_ptr<Volume>& v, const Scene& s, const char* name) {
    Renderer& r = test::renderer();
    r.setVolume(v);
    auto render = [&](const Scene& sc, int size) {
        r.render(sc, size, size);
        return r.readImage();
    };
    Scene plain = s;
    plain.halos.clear();
    const Image small = render(s, 384), big = boxDownsample(render(s, 1536), 4);
    const Image plainSmall = render(plain, 384), plainBig = boxDownsample(render(plain, 1536), 4);
    writeImage(test::outputDir("halo_lines") + "/" + name + "_384.png", small);
    writeImage(test::outputDir("halo_lines") + "/" + name + "_1536_downsampled.png", big);
    Pair p{stripeMeasure(big, small), stripeMeasure(plainBig, plainSmall)};
    std::printf("[metric] %s 384^2 vs 1536^2 box-downsampled: stripe %.2f/255 with halos, %.2f without, ratio %.2f "
                "(goal 1.5)\n",
                name, p.halos, p.plain, p.ratio());
    return p;
}

} // namespace

// The demo figure (halo-render with no --volume: the phantom and its three halos). Measured
// (llvmpipe): stripe 24.0 against 3.1 without halos (ratio 7.7) before the seed mask filter, 14.0
// against 3.1 (4.54) with it. Bound: 5, so the filter cannot be lost; the goal 1.5 is not met.
TEST(HaloLines, DemoAtTheViewsSizeLikeItsLargeRender) {
    ReadReport report;
    Scene s = builtinScene("demo", &report);
    auto v = loadSceneVolume(s.volume);
    completeScene(s, report, *v);
    const Pair p = stripePair(v, s, "demo");
    EXPECT_LE(p.ratio(), 5.0);
}

// The CT head with white-contour (--volume CThead.nhdr --orient LPI --preset white-contour).
// Measured: 17.2 against 5.65 (ratio 3.04); halo-render gave 18.5 against 5.8 (3.17) before the
// filter and 17.6 (3.02) with it: its lines are mostly the profile's threshold, and the widths
// below the reference size (powers of two; 14.8 with both renders at --reference-size 384).
// Bound 3.3: a guard against making it worse, not a proof of the filter (the demo's test is);
// the goal 1.5 is not met.
TEST(HaloLines, CtHeadWhiteContourAtTheViewsSizeLikeItsLargeRender) {
    if (!test::sharedDataAvailable()) GTEST_SKIP() << "shared data absent (" << test::sharedData("") << ")";
    auto v = test::sharedScan("cthead_unc/CThead.nhdr", 1);
    if (!v) GTEST_SKIP() << "cthead_unc/CThead.nhdr absent from the shared data";
    Scene s;
    s.volume.path = test::sharedData("cthead_unc/CThead.nhdr");
    s.volume.orientation = "LPI";
    applyPreset(s, builtinPreset("white-contour"));
    completeScene(s, ReadReport{}, *v);
    const Pair p = stripePair(v, s, "cthead_white_contour");
    EXPECT_LE(p.ratio(), 3.3);
}
