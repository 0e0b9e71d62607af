// CPU reference of halo generation (Section 3.2): the seed image's gradient spread by N
// feature-preserving passes (halo_gradient.frag and halo_spread.frag on the GL side), in double
// precision. Split from CpuReference.cpp, which calls it once a generation.
#include "halo/CpuReference.h"

#include "halo/PipelineConstants.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {
// Generation (Section 3.2), one channel. A spreading pass: F = 3x3 Gaussian of `cur` with taps
// k pixels apart (0 outside the image), then out = d F + (1 - d F) base.
void spreadPass(const std::vector<double>& cur, const std::vector<double>& base, std::vector<double>& out,
                int w, int h, int k, double spread) {
    const double wts[3] = {kSpreadTapOuter, kSpreadTapCentre, kSpreadTapOuter};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double f = 0;
            for (int v = -1; v <= 1; ++v)
                for (int u = -1; u <= 1; ++u) {
                    const int xx = x + k * u, yy = y + k * v;
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    f += wts[u + 1] * wts[v + 1] * cur[std::size_t(yy) * w + xx];
                }
            const double df = spread * f;
            out[std::size_t(y) * w + x] = df + (1.0 - df) * base[std::size_t(y) * w + x];
        }
}

std::vector<double> spreadAll(std::vector<double> base, int w, int h, int passes, double spread) {
    std::vector<double> cur = base, nxt(base.size());
    for (int i = 1; i <= passes; ++i) {
        spreadPass(cur, base, nxt, w, h, 1 << std::max(0, passes - i), spread);
        std::swap(cur, nxt);
    }
    return cur;
}
} // namespace

std::vector<double> generateHaloFieldCpu(const std::vector<double>& seed, int w, int h, int passes,
                                         double spread) {
    auto s = [&](int x, int y) {
        return seed[std::size_t(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
    };
    std::vector<double> h0(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double gx = s(x + 1, y) - s(x - 1, y), gy = s(x, y + 1) - s(x, y - 1);
            h0[std::size_t(y) * w + x] = std::clamp(std::sqrt(gx * gx + gy * gy), 0.0, 1.0);
        }
    return spreadAll(std::move(h0), w, h, passes, spread);
}

std::vector<double> lowPassSeedsCpu(const std::vector<double>& seed, int w, int h, int passes,
                                    double spread) {
    return spreadAll(seed, w, h, passes, spread);
}

} // namespace halo
