#include "halo/Smoothing.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include "Parallel.h"

namespace halo {

int gaussianRadius(double sigma) {
    if (!(sigma >= kMinSmoothingSigma)) return 0;
    return int(std::ceil(3.0 * sigma));
}

std::vector<double> gaussianTaps(double sigma) {
    const int r = gaussianRadius(sigma);
    std::vector<double> w(std::size_t(r) + 1, 1.0);
    if (r == 0) return w;
    double sum = 1.0;
    for (int x = 1; x <= r; ++x) {
        w[std::size_t(x)] = std::exp(-0.5 * double(x) * double(x) / (sigma * sigma));
        sum += 2.0 * w[std::size_t(x)];
    }
    for (double& t : w) t /= sum;
    return w;
}

template <class T> void gaussianSmooth(std::vector<T>& field, glm::ivec3 d, glm::dvec3 sigma) {
    const std::size_t stride[3] = {1, std::size_t(d.x), std::size_t(d.x) * std::size_t(d.y)};
    const std::size_t n = field.size();
    std::vector<T> out(n);
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double> w = gaussianTaps(sigma[axis]);
        const int r = int(w.size()) - 1, len = d[axis];
        if (r == 0 || len < 2) continue;
        const std::size_t s = stride[axis];
        // Lines along the axis, split over the threads by their first voxel.
        const std::size_t lines = n / std::size_t(len);
        auto lineStart = [&](std::size_t l) {
            // l enumerates the voxels whose coordinate along `axis` is 0.
            const std::size_t below = l % s, above = l / s;
            return below + above * s * std::size_t(len);
        };
        auto run = [&](std::size_t l0, std::size_t l1) {
            for (std::size_t l = l0; l < l1; ++l) {
                const std::size_t base = lineStart(l);
                for (int c = 0; c < len; ++c) {
                    double acc = w[0] * double(field[base + std::size_t(c) * s]);
                    for (int k = 1; k <= r; ++k) {
                        const int lo = std::max(c - k, 0), hi = std::min(c + k, len - 1);
                        acc += w[std::size_t(k)] * (double(field[base + std::size_t(lo) * s]) + double(field[base + std::size_t(hi) * s]));
                    }
                    out[base + std::size_t(c) * s] = T(acc);
                }
            }
        };
        parallelRanges(lines, n < (std::size_t(1) << 16) ? 1 : std::min(workerCount(), 16), run);
        field.swap(out);
    }
}

template void gaussianSmooth<float>(std::vector<float>&, glm::ivec3, glm::dvec3);
template void gaussianSmooth<double>(std::vector<double>&, glm::ivec3, glm::dvec3);

} // namespace halo
