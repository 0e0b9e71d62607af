// Halo widths independent of the output size: with a reference size, the halo field lives at
// that resolution (HaloFieldLayout; seeds box-averaged into it), so a figure rendered at 2x, 4x or 8x and box-downsampled
// looks like the 1x render, and GL matches the CPU reference at fractional scales.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <utility>

#include "TestUtil.h"
#include "halo/Error.h"
#include "halo/FrameSetup.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/TiledRender.h"

using namespace halo;

TEST(Resolution, LayoutMapsEveryFramePixelToOneFieldPixel) {
    HaloSharedSettings s;
    s.referenceSize = 40;
    for (auto [w, h] : {std::pair{60, 72}, std::pair{61, 50}, std::pair{400, 333}, std::pair{40, 40}, std::pair{20, 30}}) {
        const HaloFieldLayout L = haloFieldLayout(s, w, h);
        EXPECT_EQ(L.width, fieldPixelOf(w - 1, L.scaleQ64) + 1);
        // Every field pixel receives at least one frame pixel (no empty field pixels).
        std::vector<int> hits(std::size_t(L.width), 0);
        for (int x = 0; x < w; ++x) ++hits[std::size_t(fieldPixelOf(x, L.scaleQ64))];
        for (int q = 0; q < L.width; ++q) EXPECT_GT(hits[std::size_t(q)], 0) << w << " " << q;
        if (std::min(w, h) >= 40) EXPECT_EQ(L.passes, s.spreadingPasses);
        else EXPECT_LT(L.passes, s.spreadingPasses);  // smaller than the reference: less reach
    }
    EXPECT_EQ(haloFieldLayout(HaloSharedSettings{}, 512, 512).scaleQ64, 64);  // at the default size
    EXPECT_EQ(haloFieldLayout(HaloSharedSettings{}, 2048, 4096).scaleQ64, 256);
    HaloSharedSettings off;
    off.referenceSize = 0;
    EXPECT_EQ(haloFieldLayout(off, 2048, 2048).scaleQ64, 64);  // off: frame pixels
}

// A reduced field's seeds are the exact box filter of the frame's (fieldOverlapQ64), at each
// scale k/64: the first/last helpers name exactly the pixels that overlap; each frame pixel's
// overlaps sum to the whole pixel; a field pixel inside the frame has weights summing to 1
// whose area centroid (each frame pixel's overlap at the overlap's middle) is its centre
// (f + 0.5) k/64, where the field is read back. On the frame pixels' centres (the points the
// rays sample) the centroid moves by the straddling pixels, +e at one field pixel and -e at the
// next, so over a period of the pattern (64 / gcd(k, 64) field pixels) the mean offset is 0 and
// no field pixel is more than 1/(4 s) frame pixels off (s = k/64; 1/12 at 1.5). The rule before
// (the mean of the frame pixels whose centres fall in the field pixel) is measured alike: 1/4
// frame pixel off on average at k = 96, every pixel (issue 35; 1/8 at 1.25 and 2.25). Bounds 1e-9 on the sum, the
// area centroid and the mean; 1/(4 s) + 1e-9 on the worst. 513/512 rounds to k = 64 (no
// reduction): 65/64 stands for "just above the reference size".
TEST(Resolution, ReducedSeedsAreAnUnbiasedBoxFilter) {
    for (const int k : {65, 80, 96, 144, 192}) {
        const int period = 64 / std::gcd(k, 64), frame = 3 * k + 7, fields = fieldPixelOf(frame - 1, k) + 1;
        double worstSum = 0, worstArea = 0, worstPoint = 0, meanPoint = 0, oldMean = 0;
        int n = 0;
        for (int f = 0; f < fields; ++f) {
            double sum = 0, area = 0, point = 0, oldN = 0, oldPoint = 0;
            for (int x = 0; x < frame; ++x) {
                const int o = fieldOverlapQ64(x, f, k);
                const bool inSpan = x >= firstFramePixelOf(f, k) && x <= lastFramePixelOf(f, k);
                EXPECT_EQ(o > 0, inSpan) << "k " << k << " field " << f << " frame " << x;
                const double lo = std::max(64.0 * x, double(f) * k) / 64.0;  // the overlap [lo, lo + o/64)
                sum += double(o) / k;
                area += double(o) / k * (lo + o / 128.0);
                point += double(o) / k * (x + 0.5);
                if (fieldPixelOf(x, k) == f) {
                    oldN += 1;
                    oldPoint += x + 0.5;
                }
            }
            if (lastFramePixelOf(f, k) >= frame) continue;  // the last may reach past the frame
            const double centre = (f + 0.5) * k / 64.0;
            worstSum = std::max(worstSum, std::abs(sum - 1.0));
            worstArea = std::max(worstArea, std::abs(area / sum - centre));
            worstPoint = std::max(worstPoint, std::abs(point / sum - centre));
            if (f < (fields - 1) / period * period) {  // whole periods
                meanPoint += point / sum - centre, oldMean += oldPoint / oldN - centre;
                ++n;
            }
        }
        for (int x = 0; x < frame; ++x) {
            int total = 0;
            for (int f = 0; f < fields + 1; ++f) {
                const int o = fieldOverlapQ64(x, f, k);
                EXPECT_EQ(o > 0, f >= firstFieldPixelOf(x, k) && f <= lastFieldPixelOf(x, k)) << k << " " << x << " " << f;
                total += o;
            }
            EXPECT_EQ(total, 64) << "k " << k << " frame pixel " << x;
        }
        ASSERT_GT(n, 0) << k;
        meanPoint /= n, oldMean /= n;
        std::printf("[metric] box-filtered seeds at k = %d: |sum - 1| %.1e, area centroid off the centre %.1e, on the "
                    "pixel centres mean %+.1e worst %.4f (bound %.4f) frame px; the centres' mean before: mean %+.4f\n",
                    k, worstSum, worstArea, meanPoint, worstPoint, 16.0 / k, oldMean);
        EXPECT_LE(worstSum, 1e-9) << k;
        EXPECT_LE(worstArea, 1e-9) << k;
        EXPECT_LE(std::abs(meanPoint), 1e-9) << k;
        EXPECT_LE(worstPoint, 16.0 / k + 1e-9) << k;
        if (k == 96) {
            EXPECT_NEAR(oldMean, -0.25, 1e-9);  // the measure sees issue 35's bias
        }
    }
}

// Below the reference size pass i's step is the reference's (2^(N-i)) scaled by the frame's
// size over the reference's, at every size, and only the passes whose steps would be half a
// pixel or less are left out (issue 35; the steps were powers of two, up to 41% off, so the
// widths went in powers of two). Each pass's taps are the (1 2 1)/4 Gaussian's at -s, 0, s read
// linearly: weights summing to 1 whose first moment beyond the centre is s/4, and no tap beyond
// 2^(passes-i) pixels, the reach the limited generation redraws.
TEST(Resolution, SpreadingStepsFollowTheSizeBelowTheReference) {
    HaloSharedSettings s;
    s.referenceSize = 512;
    s.spreadingPasses = 4;
    double worst = 0;
    for (int size = 33; size <= 512; ++size) {
        const HaloFieldLayout L = haloFieldLayout(s, size, size + 7);
        const double ratio = size / 512.0;
        ASSERT_GT(L.passes, 0) << size;
        EXPECT_LE(ratio * std::exp2(s.spreadingPasses - L.passes - 1), 0.5) << size << ": a step above half a pixel left out";
        for (int i = 1; i <= L.passes; ++i) {
            const SpreadTaps t = spreadTaps(L, i);
            const double step = L.stepScale * std::exp2(L.passes - i);
            worst = std::max(worst, std::abs(step / (ratio * std::exp2(s.spreadingPasses - i)) - 1.0));
            double sum = 0, moment = 0;
            for (int a = 0; a < t.count; ++a) {
                sum += t.weight[a];
                if (t.offset[a] > 0) moment += t.weight[a] * t.offset[a];
                EXPECT_LE(std::abs(t.offset[a]), int(std::exp2(L.passes - i))) << size << " pass " << i;
            }
            EXPECT_NEAR(sum, 1.0, 1e-12) << size << " pass " << i;
            EXPECT_NEAR(moment, 0.25 * step, 1e-12) << size << " pass " << i;
        }
    }
    std::printf("[metric] spreading step / (reference step x size / 512), sizes 33..512: worst |x - 1| %.2e (bound 1e-9)\n",
                worst);
    EXPECT_LE(worst, 1e-9);
}

TEST(Resolution, GlMatchesCpuAtFractionalScales) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    for (bool half : {false, true}) {
        Scene s = test::sceneFor(*v, 72, 60);
        applyPreset(s, builtinPreset("cyan-glow"));
        s.haloSettings.referenceSize = 40;  // 60 / 40: a field pixel spans 1.5 frame pixels
        s.haloSettings.halfResolution = half;
        const auto c = test::compareGlCpu(v, s, half ? "resolution_half" : "resolution", 1.0 / 255.0, 0.05);
        std::printf("[metric] GL vs CPU, field scale %s: rmse %.2e (bound %.2e), max %.2e (bound 0.05)\n",
                    half ? "3 (half)" : "1.5", c.diff.rmse, 1.0 / 255.0, c.diff.maxAbs);
        EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
        EXPECT_LE(c.diff.maxAbs, 0.05) << c.where;
    }
}

// The halo's own contribution (the render minus the same render without halos), box-downsampled
// to the reference size, against the contribution at the reference size: relative L2 error.
// With widths in frame pixels the halo narrows as the size grows, and the error grows with it.
namespace {
double contributionError(const Image& halos, const Image& plain, const Image& halos1, const Image& plain1) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < halos.pixels.size(); ++i) {
        const double d = double(halos.pixels[i]) - plain.pixels[i], d1 = double(halos1.pixels[i]) - plain1.pixels[i];
        num += (d - d1) * (d - d1);
        den += d1 * d1;
    }
    return den > 0 ? std::sqrt(num / den) : 0.0;
}
} // namespace

TEST(Resolution, LargerRendersLookLikeTheReference) {
    auto v = std::make_shared<Volume>(makeDemoVolume(64));
    constexpr int kBase = 64;
    for (const char* preset : {"cyan-glow", "dark-depth-halo"}) {
        Scene s = test::sceneFor(*v, kBase, kBase);
        applyPreset(s, builtinPreset(preset));
        s.haloSettings.referenceSize = kBase;
        // Widths alone: cut faces seed as before (the fade towards the box, 2^N + 1 pixels, is a
        // quarter of this 64^2 image and would hide what is measured here).
        s.clipping.cutFaceHalos = true;
        Scene plain = s;
        plain.halos.clear();
        Scene fixed = s;  // widths in frame pixels
        fixed.haloSettings.referenceSize = 0;
        Renderer& r = test::renderer();
        r.setVolume(v);
        auto render = [&](const Scene& sc, int f) {
            r.render(sc, kBase * f, kBase * f);
            return boxDownsample(r.readImage(), f);
        };
        const Image one = render(s, 1), plainOne = render(plain, 1);
        for (int f : {2, 4, 8}) {
            const Image p = render(plain, f), h = render(s, f);
            const double err = contributionError(h, p, one, plainOne);
            const double old = contributionError(render(fixed, f), p, one, plainOne);
            const double stripe = stripeMeasure(h, one), stripePlain = stripeMeasure(p, plainOne);
            std::printf("[metric] %s %dx downsampled vs 1x: stripe %.2f (no halos %.2f, ratio %.2f); halo contribution "
                        "error %.3f (widths in frame pixels: %.3f)\n",
                        preset, f, stripe, stripePlain, stripe / stripePlain, err, old);
            // The goal (issue 10): within 1.5x of the same comparison without halos. Measured
            // (64^2 demo): stripe ratio 0.57-0.75; contribution error 0.18-0.21 against 0.44-0.80
            // with widths in frame pixels (seeds box-averaged into the field; a max let thin
            // noise seeds grow an emissive veil over the object at 4x and 8x).
            EXPECT_LE(stripe, 1.5 * stripePlain) << preset << " at " << f << "x";
            EXPECT_LE(err, 0.3) << preset << " at " << f << "x";
            EXPECT_LT(err, old) << preset << " at " << f << "x";
        }
    }
}

// The drag preview (previewFrame): a quarter of the view, the coarse sample distance, one seed
// sample a slice, and spreading passes kept while the scene has a reference size (the field then
// lives at that size whatever the frame's) or reduced by log2 of the divisor without one.
TEST(Resolution, PreviewFrameIsTheCoarseQuarter) {
    Scene s;
    s.render.sampleDistance = 0.5;
    s.render.seedSubsteps = 3;
    s.haloSettings.spreadingPasses = 4;
    s.haloSettings.referenceSize = 512;
    PreviewFrame p = previewFrame(s, 640, 480, 4);
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    EXPECT_EQ(p.scene.render.sampleDistance, kPreviewSampleDistance);
    EXPECT_EQ(p.scene.render.seedSubsteps, 1);
    EXPECT_EQ(p.scene.haloSettings.spreadingPasses, 4);
    s.haloSettings.referenceSize = 0;
    s.render.sampleDistance = 3.0;  // coarser than the preview's: kept
    p = previewFrame(s, 40, 40, 4);
    EXPECT_EQ(p.width, 16);  // at least 16 pixels a side
    EXPECT_EQ(p.scene.render.sampleDistance, 3.0);
    EXPECT_EQ(p.scene.haloSettings.spreadingPasses, 2);
}

// Exports below the reference size supersample (exportSupersample, issue 35): 2 where the scene
// has halos (on or off), widths are set at a reference size and the shorter side is below it, else 1;
// and only where the figure fits one frame at twice its size (untiledSupersample).
TEST(Resolution, ExportsBelowTheReferenceSizeSupersample) {
    Scene s;
    applyPreset(s, builtinPreset("cyan-glow"));
    ASSERT_GT(s.activeHaloCount(), 0);
    ASSERT_EQ(s.haloSettings.referenceSize, 512);
    const std::pair<int, int> sizes[] = {{383, 2}, {384, 2}, {511, 2}, {512, 1}, {1024, 1}};
    for (const auto& [size, k] : sizes)
        EXPECT_EQ(exportSupersample(s, size, size), k) << size << "^2";
    EXPECT_EQ(exportSupersample(s, 2048, 384), 2) << "the shorter side decides";
    EXPECT_EQ(exportSupersample(s, 384, 2048), 2) << "the shorter side decides";
    EXPECT_EQ(exportSupersample(s, 512, 2048), 1);
    Scene none = s;
    none.halos.clear();
    EXPECT_EQ(exportSupersample(none, 384, 384), 1) << "no halos";
    Scene off = s;
    for (HaloParams& h : off.halos) h.enabled = false;
    EXPECT_EQ(exportSupersample(off, 384, 384), 2) << "halos switched off: the twin without halos renders alike";
    Scene pixels = s;
    pixels.haloSettings.referenceSize = 0;
    EXPECT_EQ(exportSupersample(pixels, 64, 64), 1) << "widths in frame pixels: no reference size";
    EXPECT_EQ(untiledSupersample(s, 384, 384, 2, kDefaultMaxTile), 2);
    EXPECT_EQ(untiledSupersample(s, 384, 384, 2, 512), 1) << "768^2 is beyond a tile of 512";
    EXPECT_EQ(untiledSupersample(s, 384, 384, 1, kDefaultMaxTile), 1);
}

// A supersampled frame (RenderOptions::supersample 2) against the CPU reference's
// (CpuRenderOptions::supersample 2): the demo with cyan-glow at 48^2, widths at 80 (a field at
// the 96^2 frame's resolution scaled 96 / 80), opaque and transparent (alpha averaged alike).
// Bounds of HaloGlVsCpu: RMSE 1/255, max 0.05. The GL downsample pass against boxDownsample of
// the same scene rendered at 96^2: the same floats averaged, at most 1e-6. And supersampling
// shows: the plain 48^2 render differs by more than 0.02 somewhere.
TEST(Resolution, SupersampledGlMatchesCpu) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    for (bool transparent : {false, true}) {
        Scene s = test::sceneFor(*v, 48, 48);
        applyPreset(s, builtinPreset("cyan-glow"));
        s.haloSettings.referenceSize = 80;
        s.render.transparentBackground = transparent;
        ASSERT_EQ(exportSupersample(s, 48, 48), 2);
        const std::string name = transparent ? "supersample_transparent" : "supersample";
        const auto c = test::compareGlCpu(v, s, name, 1.0 / 255.0, 0.05, 2);
        Renderer& r = test::renderer();
        RenderOptions ro;
        ro.supersample = 2;
        const FrameStats st = r.render(s, 48, 48, ro);
        const Image ss = r.readImage();
        r.render(s, 96, 96);
        const double pass = compareImages(ss, boxDownsample(r.readImage(), 2)).maxAbs;
        r.render(s, 48, 48);
        const double plain = compareImages(ss, r.readImage()).maxAbs;
        std::printf("[metric] %s 48^2 at 2x, GL vs CPU: rmse %.2e (bound %.2e), max %.2e (bound 0.05); downsample pass "
                    "vs boxDownsample of 96^2: max %.1e (bound 1e-6); vs plain 48^2: max %.3f (above 0.02)\n",
                    name.c_str(), c.diff.rmse, 1.0 / 255.0, c.diff.maxAbs, pass, plain);
        EXPECT_EQ(st.supersample, 2);
        EXPECT_EQ(ss.width, 48);
        EXPECT_EQ(ss.height, 48);
        EXPECT_LE(c.diff.rmse, 1.0 / 255.0) << c.where;
        EXPECT_LE(c.diff.maxAbs, 0.05) << c.where;
        EXPECT_LE(pass, 1e-6);
        EXPECT_GT(plain, 0.02);
    }
    Renderer& r = test::renderer();
    RenderOptions bad;
    bad.supersample = 2;
    bad.window = {96, 96, 0, 0};
    EXPECT_THROW(r.render(test::sceneFor(*v, 48, 48), 48, 48, bad), RenderError) << "a window is not supersampled";
}
