// Image operations the CPU reference needs too (Image.h declares them; the file formats and the
// comparisons live in render/io).
#include "halo/Image.h"

#include "halo/Error.h"

#include <string>

namespace halo {

// Averaged in double: the CPU reference's supersampled frame (CpuRenderOptions::supersample)
// comes through here, and a float sum of 4 or 16 values would round before the mean.
Image boxDownsample(const Image& img, int factor) {
    if (factor < 1 || img.width % factor || img.height % factor)
        throw RenderError("cannot box-downsample " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                          " by " + std::to_string(factor));
    Image o(img.width / factor, img.height / factor);
    const double inv = 1.0 / double(factor * factor);
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            double sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < factor; ++dy)
                for (int dx = 0; dx < factor; ++dx)
                    for (int c = 0; c < 4; ++c) sum[c] += img.at(x * factor + dx, y * factor + dy)[c];
            for (int c = 0; c < 4; ++c) o.at(x, y)[c] = float(sum[c] * inv);
        }
    return o;
}

} // namespace halo
