#pragma once
// Work split over the machine's cores, for the CPU stages of the library (the CPU reference,
// the per-ray slice ranges, the Gaussian, the demo volume).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace halo {

/// Workers to use: `threads` if above 0, else one a core.
inline int workerCount(int threads = 0) {
    return threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
}

/// fn(i) for every i in [0, count), taken one at a time by `threads` workers (the calling thread
/// one of them): for items of uneven cost, such as the rows of an image.
template <class F> void parallelFor(int count, int threads, F&& fn) {
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int i; (i = next.fetch_add(1)) < count;) fn(i);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
}

/// fn(begin, end) over `threads` equal parts of [0, count): for items of even cost.
template <class F> void parallelRanges(std::size_t count, int threads, F&& fn) {
    const std::size_t n = std::min<std::size_t>(std::size_t(std::max(1, threads)), std::max<std::size_t>(count, 1));
    parallelFor(int(n), int(n), [&](int t) { fn(count * std::size_t(t) / n, count * std::size_t(t + 1) / n); });
}

} // namespace halo
