#include "io/DicomPixels.h"

#include <algorithm>
#include <cmath>

namespace halo::io {

bool isSupportedColorPhotometric(const std::string& p) {
    return p == "RGB" || p == "YBR_FULL" || p == "YBR_FULL_422" || p == "YBR_RCT" || p == "YBR_ICT";
}

void colorFrameToRgb(const std::uint8_t* samples, std::size_t pixels, int bitsAllocated, int bitsStored, bool planar,
                     const std::string& photometric, std::vector<std::uint8_t>& rgb) {
    rgb.resize(3 * pixels);
    const double maxStored = std::ldexp(1.0, std::clamp(bitsStored, 1, 16)) - 1.0;
    auto sample = [&](std::size_t pixel, int c) -> double {
        const std::size_t at = planar ? std::size_t(c) * pixels + pixel : 3 * pixel + std::size_t(c);
        double v;
        if (bitsAllocated == 8) {
            v = samples[at];
        } else {
            std::uint16_t w;
            std::memcpy(&w, samples + 2 * at, 2);
            v = w;
        }
        return std::min(v, maxStored) * 255.0 / maxStored;  // to 0..255
    };
    const bool ybr = photometric == "YBR_FULL";
    for (std::size_t i = 0; i < pixels; ++i) {
        double r = sample(i, 0), g = sample(i, 1), b = sample(i, 2);
        if (ybr) {  // Y, Cb, Cr full range (PS3.3 C.7.6.3.1.2, inverted)
            const double y = r, cb = g - 128.0, cr = b - 128.0;
            r = y + 1.402 * cr;
            g = y - 0.344136 * cb - 0.714136 * cr;
            b = y + 1.772 * cb;
        }
        rgb[3 * i] = static_cast<std::uint8_t>(std::lround(std::clamp(r, 0.0, 255.0)));
        rgb[3 * i + 1] = static_cast<std::uint8_t>(std::lround(std::clamp(g, 0.0, 255.0)));
        rgb[3 * i + 2] = static_cast<std::uint8_t>(std::lround(std::clamp(b, 0.0, 255.0)));
    }
}

} // namespace halo::io
