#include "halo/PrintSize.h"

#include "halo/Error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace halo {

namespace {
std::string num(double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}
} // namespace

int printPixels(double mm, double dpi) { return std::max(1, int(std::lround(mm / kMmPerInch * dpi))); }

std::pair<int, int> printSizePixels(const PrintSize& p, int aspectWidth, int aspectHeight) {
    if (!(p.dpi >= 1 && p.dpi <= 10000)) throw InputError("dpi: " + num(p.dpi) + " is not from 1 to 10000");
    for (const auto& [name, mm] : {std::pair{"width", p.widthMm}, std::pair{"height", p.heightMm}})
        if (mm != 0 && !(mm >= 1 && mm <= 5000))
            throw InputError(std::string(name) + ": " + num(mm) + " mm is not from 1 to 5000 mm");
    if (!p.any()) throw InputError("print size: give a width or a height in mm");
    if (aspectWidth < 1 || aspectHeight < 1) throw InputError("print size: the aspect needs two sides of at least 1 pixel");
    int w = 0, h = 0;
    if (p.widthMm > 0) w = printPixels(p.widthMm, p.dpi);
    if (p.heightMm > 0) h = printPixels(p.heightMm, p.dpi);
    if (w == 0) w = std::max(1, int(std::lround(double(h) * aspectWidth / aspectHeight)));
    if (h == 0) h = std::max(1, int(std::lround(double(w) * aspectHeight / aspectWidth)));
    if (w > 65535 || h > 65535)
        throw InputError("print size: " + std::to_string(w) + " x " + std::to_string(h) + " pixels; at most 65535 a side");
    return {w, h};
}

} // namespace halo
