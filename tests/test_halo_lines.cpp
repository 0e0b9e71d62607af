// Halo lines at the view's size look like a large export's (issue 35): a figure at 384^2 against
// its 1536^2 render box-downsampled to 384^2, stripe measure (stripeMeasure: 99.5th percentile of
// the difference of the two images' high-pass, 1/255), with halos against the same pair without.
// The lines are the seed mask cut into the glow (halos lie outside their objects), the
// sharp-border profiles' thresholds and the contours' H0; at 1536^2 the field lives at the
// reference size (512) from the mean seeds, at 384^2 at the frame's resolution from point-sampled
// seeds. So the 384^2 figure renders as an export does: supersampled 2x (exportSupersample in
// Scene.h), its field at 768^2 reduced to the reference size, box-downsampled; the no-halo pair
// as exported too (1x). The goal of issue 35, 1.5x the no-halo pair, is the bound.
// Also the halo amount (haloAmount: how much the halos change the figure) at 384^2 over the
// 1536^2's: above 1 where the halos are wider relative to the figure at the view's size.
// The options measured before: docs/halo-pipeline.md, "Fractional spreading steps" and "Export
// supersampling". Cost of the 2x (halo-render, 384^2 demo, medians of 3 alternated runs,
// llvmpipe under load): frame 1833 -> 3870 ms (2.1x), wall 5.6 -> 7.7 s (1.4x); CT head
// white-contour 3394 -> 10604 ms (3.1x). Slow on llvmpipe: two 1536^2 renders a test.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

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
    double plain2 = 0;            // the no-halo pair with the 384^2 render supersampled 2x too
    double amount = 0;            // haloAmount at 384^2 over that at 1536^2 box-downsampled
    double ratio() const { return halos / plain; }
};

// The 384^2 figure as an export renders it (exportSupersample: 2x, box-downsampled, where the
// scene has halos; 1 for the no-halo scene), against the 1536^2 render box-downsampled.
Pair stripePair(const std::shared_ptr<Volume>& v, const Scene& s, const char* name) {
    Renderer& r = test::renderer();
    r.setVolume(v);
    auto render = [&](const Scene& sc, int size, int supersample) {
        RenderOptions o;
        o.supersample = supersample;
        r.render(sc, size, size, o);
        return r.readImage();
    };
    Scene plain = s;
    plain.halos.clear();
    const int k = exportSupersample(s, 384, 384);
    EXPECT_EQ(k, 2) << name << ": a halo figure below the reference size supersamples";
    EXPECT_EQ(exportSupersample(plain, 384, 384), 1) << name << ": a figure without halos does not";
    const Image small = render(s, 384, k), big = boxDownsample(render(s, 1536, 1), 4);
    const Image plainSmall = render(plain, 384, 1), plainBig = boxDownsample(render(plain, 1536, 1), 4);
    const Image plainSmall2 = render(plain, 384, 2);
    writeImage(test::outputDir("halo_lines") + "/" + name + "_384.png", small);
    writeImage(test::outputDir("halo_lines") + "/" + name + "_1536_downsampled.png", big);
    Pair p{stripeMeasure(big, small), stripeMeasure(plainBig, plainSmall), stripeMeasure(plainBig, plainSmall2)};
    // The halos' own part, both 384^2 renders supersampled alike.
    p.amount = haloAmount(small, plainSmall2) / haloAmount(big, plainBig);
    std::printf("[metric] %s 384^2 (supersampled %dx) vs 1536^2 box-downsampled: stripe %.2f/255 with halos, %.2f "
                "without (as exported, 1x), ratio %.2f (bound 1.5); without halos supersampled 2x too %.2f, ratio %.2f; "
                "halo amount 384^2 / 1536^2 %.3f\n",
                name, k, p.halos, p.plain, p.ratio(), p.plain2, p.halos / p.plain2, p.amount);
    return p;
}

// The halos' own part of a figure (with halos minus without, colour channels), box-downsampled.
std::vector<double> contribution(const Image& halos, const Image& plain, int factor) {
    const Image a = boxDownsample(halos, factor), b = boxDownsample(plain, factor);
    std::vector<double> c(std::size_t(a.width) * a.height * 3);
    for (std::size_t i = 0; i < std::size_t(a.width) * a.height; ++i)
        for (int k = 0; k < 3; ++k) c[i * 3 + k] = double(a.pixels[i * 4 + k]) - b.pixels[i * 4 + k];
    return c;
}

// Sum of squares of a (size^2, 3 channels) read bilinearly at (x + dx, y + dy) minus b at (x, y),
// over the pixels two or more from the edge.
double shiftedError(const std::vector<double>& a, const std::vector<double>& b, int size, double dx, double dy) {
    const int ix = int(std::floor(dx)), iy = int(std::floor(dy));
    const double fx = dx - ix, fy = dy - iy;
    auto at = [&](int x, int y, int k) { return a[(std::size_t(y) * size + x) * 3 + k]; };
    double e = 0;
    for (int y = 2; y < size - 2; ++y)
        for (int x = 2; x < size - 2; ++x)
            for (int k = 0; k < 3; ++k) {
                const int x0 = x + ix, y0 = y + iy;
                const double v = (1 - fy) * ((1 - fx) * at(x0, y0, k) + fx * at(x0 + 1, y0, k)) +
                                 fy * ((1 - fx) * at(x0, y0 + 1, k) + fx * at(x0 + 1, y0 + 1, k));
                const double d = v - b[(std::size_t(y) * size + x) * 3 + k];
                e += d * d;
            }
    return e;
}

// The shift (dx, dy) for which a read at (x + dx, y + dy) best matches b: a grid of 1/32 pixel
// over +-3/8, then one of 1/256 around the best.
std::pair<double, double> bestShift(const std::vector<double>& a, const std::vector<double>& b, int size) {
    double bx = 0, by = 0, best = shiftedError(a, b, size, 0, 0);
    for (const auto& [step, half] : {std::pair{1.0 / 32, 12}, std::pair{1.0 / 256, 8}}) {
        const double cx = bx, cy = by;
        for (int j = -half; j <= half; ++j)
            for (int i = -half; i <= half; ++i) {
                const double e = shiftedError(a, b, size, cx + i * step, cy + j * step);
                if (e < best) best = e, bx = cx + i * step, by = cy + j * step;
            }
    }
    return {bx, by};
}

} // namespace

// A reduced field is not shifted against the figure (issue 35): the demo's halos (with minus
// without) at 768^2 (a field pixel of 1.5 frame pixels) and at 1536^2 (3), both box-downsampled
// to 384^2, matched over sub-pixel shifts of the 768^2 one (bestShift). The field's seeds were
// the mean of the frame pixels whose centres fall in a field pixel, a quarter frame pixel off its
// centre at 1.5 (1/8 pixel of 384^2 on each axis); now the box filter (fieldOverlapQ64).
// Measured (llvmpipe): (+0.094, +0.094) px with the centres' mean, (-0.008, +0.008) with the box
// filter. Bound 1/16 px an axis.
TEST(HaloLines, ReducedFieldIsNotShiftedAgainstTheFigure) {
    ReadReport report;
    Scene s = builtinScene("demo", &report);
    auto v = loadSceneVolume(s.volume);
    completeScene(s, report, *v);
    Scene plain = s;
    plain.halos.clear();
    Renderer& r = test::renderer();
    r.setVolume(v);
    auto render = [&](const Scene& sc, int size) {
        r.render(sc, size, size);
        return r.readImage();
    };
    const std::vector<double> mid = contribution(render(s, 768), render(plain, 768), 2);
    const std::vector<double> big = contribution(render(s, 1536), render(plain, 1536), 4);
    const auto [dx, dy] = bestShift(mid, big, 384);
    std::printf("[metric] demo halos 768^2 against 1536^2, both box-downsampled to 384^2: best shift (%+.4f, %+.4f) px "
                "of 384^2 (bound 1/16 an axis; the centres' mean before: +0.094 each)\n",
                dx, dy);
    EXPECT_LE(std::abs(dx), 1.0 / 16) << "x";
    EXPECT_LE(std::abs(dy), 1.0 / 16) << "y";
}

// The demo figure (halo-render with no --volume: the phantom and its three halos). Measured
// (llvmpipe) at 1x: stripe 24.0 against 3.1 without halos (ratio 7.7) before the seed mask
// filter, 14.0 (4.54) with it, 14.2 (4.59) with fractional spreading steps (amount 1.117), 13.36
// against 2.77 (4.82) with the phantom's Gaussian edges. Supersampled 2x as exported: 3.53
// against 2.77 (1.27); against the no-halo pair supersampled too (1.00) 3.52, so the halo figure
// is still rougher against its large render than the plain figure would be if it supersampled;
// amount 1.004. Bounds: ratio 1.5 (the goal; 4.8 without the supersampling), amount 1.05 (1.117
// at 1x: the widths follow the large render's).
TEST(HaloLines, DemoAtTheViewsSizeLikeItsLargeRender) {
    ReadReport report;
    Scene s = builtinScene("demo", &report);
    auto v = loadSceneVolume(s.volume);
    completeScene(s, report, *v);
    const Pair p = stripePair(v, s, "demo");
    EXPECT_LE(p.ratio(), 1.5);
    EXPECT_LE(p.amount, 1.05);
}

// The CT head with white-contour (--volume CThead.nhdr --orient LPI --preset white-contour).
// Measured at 1x: 17.2 against 5.65 (ratio 3.04), 17.3 (3.06) with fractional spreading steps;
// halo amount 1.43: white-contour spreads twice (N = 2), and its line is mostly H0, the seeds'
// gradient over two frame pixels at 384^2 against two field pixels (1.5 frame pixels of the
// 384^2 figure) at 1536^2. Supersampled 2x as exported: 3.63 against 5.65 (0.64); against the
// no-halo pair supersampled too (1.66) 2.18; amount 1.008. Bounds: ratio 1.5 (the goal; 3.06
// without the supersampling), amount 1.05 (1.43 at 1x).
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
    EXPECT_LE(p.ratio(), 1.5);
    EXPECT_LE(p.amount, 1.05);
}
