// The stripe measure sees what a global RMSE averages away: a thin line, not a smooth change.
#include <gtest/gtest.h>

#include <cmath>

#include "halo/Image.h"

using namespace halo;

namespace {
Image gray(int w, int h, float v) {
    Image im(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = im.at(x, y);
            p[0] = p[1] = p[2] = v;
            p[3] = 1;
        }
    return im;
}
} // namespace

TEST(StripeMeasure, FlagsAOnePixelLineNotASmoothChange) {
    const Image base = gray(128, 128, 0.5f);
    Image line = base;  // a 1-pixel line of 0.1 contrast across the image
    for (int x = 0; x < 128; ++x)
        for (int c = 0; c < 3; ++c) line.at(x, 64)[c] -= 0.1f;
    Image smooth = base;  // a 2% change that varies slowly over the image
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x)
            for (int c = 0; c < 3; ++c) smooth.at(x, y)[c] += 0.02f * float(x) / 127.0f;
    const ImageDifference dl = compareImages(base, line), ds = compareImages(base, smooth);
    // The line covers 1/128 of the pixels: its RMSE (0.0077) is below the smooth change's (0.0115).
    EXPECT_LT(dl.rmse, ds.rmse);
    EXPECT_GT(dl.stripe, 10.0) << "a 0.1 line (25.5/255) must stand out";
    EXPECT_LT(ds.stripe, 1.0) << "a smooth 2% change must not";
    EXPECT_EQ(compareImages(base, base).stripe, 0.0);
}

TEST(StripeMeasure, BoxDownsampleAverages) {
    Image a(4, 2);
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 2; ++y) a.at(x, y)[0] = float(x + 4 * y);
    const Image b = boxDownsample(a, 2);
    ASSERT_EQ(b.width, 2);
    ASSERT_EQ(b.height, 1);
    EXPECT_FLOAT_EQ(b.at(0, 0)[0], (0 + 1 + 4 + 5) / 4.0f);
    EXPECT_FLOAT_EQ(b.at(1, 0)[0], (2 + 3 + 6 + 7) / 4.0f);
    EXPECT_THROW(boxDownsample(a, 3), std::exception);
}
