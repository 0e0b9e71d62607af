// halo-compare: compares two figures (any image OpenImageIO reads, same size) and prints RMSE,
// the largest channel difference, SSIM and the stripe measure (see halo/Image.h). With
// --downsample K the first image is box-downsampled by K first (a 2x render against a 1x one).
// Exit codes: 0 done, 2 usage error, 3 an input cannot be read or the sizes differ.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "halo/Error.h"
#include "halo/Image.h"

int main(int argc, char** argv) {
    std::string a, b;
    int down = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string f = argv[i];
        if (f == "--help" || f == "-h") {
            std::cout << "usage: halo-compare [--downsample K] A B\n"
                         "  prints rmse, max, ssim and stripe (99.5th percentile of the high-pass luminance\n"
                         "  difference, in 1/255) of A against B\n";
            return 0;
        }
        if (f == "--downsample") {
            if (i + 1 >= argc || (down = std::atoi(argv[++i])) < 1) {
                std::cerr << "halo-compare: --downsample needs a factor of at least 1\n";
                return 2;
            }
        } else if (a.empty()) a = f;
        else if (b.empty()) b = f;
        else {
            std::cerr << "halo-compare: give two images (see --help)\n";
            return 2;
        }
    }
    if (b.empty()) {
        std::cerr << "halo-compare: give two images (see --help)\n";
        return 2;
    }
    try {
        halo::Image ia = halo::readImage(a), ib = halo::readImage(b);
        if (down > 1) ia = halo::boxDownsample(ia, down);
        const halo::ImageDifference d = halo::compareImages(ia, ib);
        std::cout << "rmse " << d.rmse << "\nmax " << d.maxAbs << "\nssim " << d.ssim << "\nstripe " << d.stripe << "\n";
    } catch (const std::exception& e) {
        std::cerr << "halo-compare: " << e.what() << "\n";
        return 3;
    }
    return 0;
}
