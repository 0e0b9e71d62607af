// Halo lines at the view's size look like a large export's (issue 35): a figure at 384^2 against
// its 1536^2 render box-downsampled to 384^2, stripe measure (stripeMeasure: 99.5th percentile of
// the difference of the two images' high-pass, 1/255), with halos against the same pair without.
// The lines are the seed mask cut into the glow (halos lie outside their objects) and the
// sharp-border profiles' thresholds; at 1536^2 the field lives at the reference size (512) from
// the mean seeds, at 384^2 at the frame's resolution from point-sampled seeds, which the update's
// mask filters (kSeedMaskTap* in PipelineConstants.h; docs/halo-pipeline.md, "Seed mask filter").
// The goal of issue 35 is 1.5x the no-halo pair; what holds today is the bound below (see there).
// Also the halo amount (haloAmount: how much the halos change the figure) at 384^2 over the
// 1536^2's: above 1 where the halos are wider relative to the figure at the view's size.
// What is left and why: docs/halo-pipeline.md, "Fractional spreading steps".
// Slow on llvmpipe: two 1536^2 renders a test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "TestUtil.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

using namespace halo;

namespace {

// How much a halo changes the figure: the sum over the pixels of |a - b| in every colour
// channel (a with halos, b without). At equal opacity it grows with the halos' widths.
double haloAmount(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        if (i % 4 != 3) sum += std::abs(double(a.pixels[i]) - double(b.pixels[i]));
    return sum;
}

struct Pair {
    double halos = 0, plain = 0;  // stripe measures, 1/255
    double amount = 0;            // haloAmount at 384^2 over that at 1536^2 box-downsampled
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
    p.amount = haloAmount(small, plainSmall) / haloAmount(big, plainBig);
    std::printf("[metric] %s 384^2 vs 1536^2 box-downsampled: stripe %.2f/255 with halos, %.2f without, ratio %.2f "
                "(goal 1.5); halo amount 384^2 / 1536^2 %.3f\n",
                name, p.halos, p.plain, p.ratio(), p.amount);
    return p;
}

} // namespace

// The demo figure (halo-render with no --volume: the phantom and its three halos). Measured
// (llvmpipe): stripe 24.0 against 3.1 without halos (ratio 7.7) before the seed mask filter, 14.0
// against 3.1 (4.54) with it, 14.2 (4.59) with fractional spreading steps, whose halo amount is
// 1.117 (1.202 with widths in powers of two). Since the phantom's edges are a Gaussian point
// spread's (DemoVolume.cpp: no rings on the skull) both measures fell, the no-halo pair's most:
// 13.36 against 2.77 (4.82). Bounds: ratio 4.95 (so the filter cannot be lost: 7.7 without),
// amount 1.15 (so the fractional steps cannot); the goal 1.5 is not met.
TEST(HaloLines, DemoAtTheViewsSizeLikeItsLargeRender) {
    ReadReport report;
    Scene s = builtinScene("demo", &report);
    auto v = loadSceneVolume(s.volume);
    completeScene(s, report, *v);
    const Pair p = stripePair(v, s, "demo");
    EXPECT_LE(p.ratio(), 4.95);
    EXPECT_LE(p.amount, 1.15);
}

// The CT head with white-contour (--volume CThead.nhdr --orient LPI --preset white-contour).
// Measured: 17.2 against 5.65 (ratio 3.04), 17.3 (3.06) with fractional spreading steps; halo
// amount 1.43 either way: white-contour spreads twice (N = 2), and its line is mostly H0, the
// seeds' gradient over two frame pixels at 384^2 against two field pixels (1.5 frame pixels of
// the 384^2 figure) at 1536^2. H0 scaled by the steps' scale brought it to 13.2 (2.33, amount
// 1.06) but the demo's skin outline from 4.22 to 5.12: not kept. Bound 3.15, just above today's;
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
    EXPECT_LE(p.ratio(), 3.15);
}
