#pragma once
// A figure's size on paper: a width and/or a height in millimetres at a resolution in dots per
// inch, as publishers ask for them (e.g. 300 dpi at a column width of 85 or 170 mm).
#include <utility>

namespace halo {

constexpr double kMmPerInch = 25.4;

struct PrintSize {
    double widthMm = 0;   ///< 0: follows the height and the aspect
    double heightMm = 0;  ///< 0: follows the width and the aspect
    double dpi = 0;       ///< dots per inch; 0: no print size
    bool any() const { return widthMm > 0 || heightMm > 0; }
};

/// Pixels of a length at a resolution: round(mm / 25.4 * dpi), at least 1.
int printPixels(double mm, double dpi);

/// The figure's size in pixels for a print size: the sides given in mm at `dpi`; a side not given
/// follows the aspect aspectWidth : aspectHeight (e.g. the --size or the view). 170 mm at 300 dpi
/// with an aspect of 800 x 600 gives 2008 x 1506. Throws InputError naming the field when the dpi
/// is not from 1 to 10000, a length is not from 1 to 5000 mm, or a side exceeds 65535 pixels.
std::pair<int, int> printSizePixels(const PrintSize& p, int aspectWidth, int aspectHeight);

} // namespace halo
