// CPU reference of halo generation (Section 3.2): the seed image's gradient spread by N
// feature-preserving passes (halo_gradient.frag and halo_spread.frag on the GL side), in double
// precision, and the halo profile function (CpuProfile.h). Split from CpuReference.cpp, which
// calls them.
#include "halo/CpuReference.h"

#include "halo/FrameSetup.h"
#include "halo/PipelineConstants.h"
#include "CpuProfile.h"

#include <algorithm>
#include <cmath>

namespace halo {

namespace {
// Generation (Section 3.2), one channel. A spreading pass: F = the 3x3 Gaussian of `cur` with
// the taps `t` in x and y (spreadTaps: k pixels apart, or a fractional step read linearly; 0
// outside the image), then out = d F + (1 - d F) base.
void spreadPass(const std::vector<double>& cur, const std::vector<double>& base, std::vector<double>& out,
                int w, int h, const SpreadTaps& t, double spread) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double f = 0;
            for (int b = 0; b < t.count; ++b)
                for (int a = 0; a < t.count; ++a) {
                    const int xx = x + t.offset[a], yy = y + t.offset[b];
                    if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
                    f += t.weight[a] * t.weight[b] * cur[std::size_t(yy) * w + xx];
                }
            const double df = spread * f;
            out[std::size_t(y) * w + x] = df + (1.0 - df) * base[std::size_t(y) * w + x];
        }
}

std::vector<double> spreadAll(std::vector<double> base, int w, int h, int passes, double spread,
                              double stepScale = 1.0) {
    HaloFieldLayout layout;
    layout.passes = passes;
    layout.stepScale = stepScale;
    std::vector<double> cur = base, nxt(base.size());
    for (int i = 1; i <= passes; ++i) {
        spreadPass(cur, base, nxt, w, h, spreadTaps(layout, i), spread);
        std::swap(cur, nxt);
    }
    return cur;
}
} // namespace

std::vector<double> generateHaloFieldCpu(const std::vector<double>& seed, int w, int h, int passes,
                                         double spread, double stepScale) {
    auto s = [&](int x, int y) {
        return seed[std::size_t(std::clamp(y, 0, h - 1)) * w + std::clamp(x, 0, w - 1)];
    };
    std::vector<double> h0(std::size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double gx = s(x + 1, y) - s(x - 1, y), gy = s(x, y + 1) - s(x, y - 1);
            h0[std::size_t(y) * w + x] = std::clamp(std::sqrt(gx * gx + gy * gy), 0.0, 1.0);
        }
    return spreadAll(std::move(h0), w, h, passes, spread, stepScale);
}

std::vector<double> lowPassSeedsCpu(const std::vector<double>& seed, int w, int h, int passes,
                                    double spread) {
    return spreadAll(seed, w, h, passes, spread);
}

std::vector<double> mixFields(const std::vector<double>& a, const std::vector<double>& b, double t) {
    std::vector<double> m = a;
    for (std::size_t i = 0; i < m.size() && i < b.size(); ++i) m[i] += t * std::max(0.0, b[i] - m[i]);
    return m;
}

namespace cpu {

// The profile of channel c at intensity t (mapProfile in shaders/common.glsl).
glm::dvec4 mapProfile(const HaloChannel& c, double t) {
    if (!(t > 0)) return glm::dvec4(0);
    glm::dvec4 col = c.params.profile.evaluate(std::min(t, 1.0));
    col.a = std::clamp(col.a * c.opacityScale * std::min(1.0, t * kProfileFade), 0.0, 1.0);
    return col;
}

// The profile filter (mapProfileFiltered in shaders/common.glsl): the profile box-filtered over
// [t - w/2, t + w/2] (w at least one table entry) through its premultiplied integral, read from
// the table of kProfileSize entries linearly like the GL texture; 0 below 0, the profile's value
// at 1 above 1. The fade and the opacity scale apply at t.
namespace {
glm::dvec4 profileIntegralAt(const std::vector<glm::dvec4>& table, const HaloChannel& c, double t) {
    const double u = std::clamp(t, 0.0, 1.0) * (kProfileSize - 1);
    const int i0 = std::min(int(std::floor(u)), kProfileSize - 2);
    const double f = u - i0;
    glm::dvec4 v = (1 - f) * table[std::size_t(i0)] + f * table[std::size_t(i0 + 1)];
    if (t > 1.0) {
        const glm::dvec4 p1 = c.params.profile.evaluate(1.0);
        v += (t - 1.0) * glm::dvec4(glm::dvec3(p1) * p1.a, p1.a);
    }
    return v;
}
} // namespace

glm::dvec4 mapProfileFiltered(const std::vector<glm::dvec4>& table, const HaloChannel& c, double t, double w) {
    if (!(t > 0)) return glm::dvec4(0);
    w = std::max(w, kProfileFilterMin);
    const glm::dvec4 pm = (profileIntegralAt(table, c, t + 0.5 * w) - profileIntegralAt(table, c, std::max(t - 0.5 * w, 0.0))) / w;
    glm::dvec4 col(pm.a > 0 ? glm::dvec3(pm) / pm.a : glm::dvec3(0), pm.a);
    col.a = std::clamp(col.a * c.opacityScale * std::min(1.0, t * kProfileFade), 0.0, 1.0);
    return col;
}

} // namespace cpu

} // namespace halo
