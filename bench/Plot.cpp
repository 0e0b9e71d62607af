#include "Plot.h"

namespace halo::bench {

std::string pointLabel(const GridPoint& p) {
    std::ostringstream s;
    s << "M" << p.m << " ds" << p.ds << " N" << p.n << (p.half ? " half" : "");
    return s.str();
}

void drawPlot(const std::string& path, const std::vector<GridPoint>& pts, const std::string& title,
              double refMs, const GridPoint* deflt) {
    using namespace OIIO;
    const int W = 1100, H = 720, L = 95, R = 200, T = 60, B = 75;
    ImageBuf img(ImageSpec(W, H, 3, TypeDesc::UINT8));
    const float white[3] = {1, 1, 1}, black[3] = {0, 0, 0}, grey[3] = {0.85f, 0.85f, 0.85f},
                dark[3] = {0.35f, 0.35f, 0.35f};
    ImageBufAlgo::fill(img, white);
    const char* font = "DejaVuSans";
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : pts) {
        x0 = std::min(x0, p.ms), x1 = std::max(x1, p.ms);
        const double e = std::max(p.err.rmse, 1e-6);
        y0 = std::min(y0, e), y1 = std::max(y1, e);
    }
    if (refMs > 0) x1 = std::max(x1, refMs);
    const double lx0 = std::floor(std::log10(x0) * 4) / 4, lx1 = std::ceil(std::log10(x1) * 4) / 4 + 1e-9;
    const double ly0 = std::floor(std::log10(y0) * 4) / 4, ly1 = std::ceil(std::log10(y1) * 4) / 4 + 1e-9;
    auto px = [&](double ms) { return L + int((std::log10(ms) - lx0) / (lx1 - lx0) * (W - L - R)); };
    auto py = [&](double e) {
        return H - B - int((std::log10(std::max(e, 1e-6)) - ly0) / (ly1 - ly0) * (H - T - B));
    };
    // Grid and ticks at 1, 2, 5 x 10^k.
    for (int k = int(std::floor(lx0)); k <= int(std::ceil(lx1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < lx0 || std::log10(v) > lx1) continue;
            const int x = px(v);
            ImageBufAlgo::render_line(img, x, T, x, H - B, grey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, x, H - B + 20, s.str(), 14, font, black, ImageBufAlgo::TextAlignX::Center);
        }
    for (int k = int(std::floor(ly0)); k <= int(std::ceil(ly1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < ly0 || std::log10(v) > ly1) continue;
            const int y = py(v);
            ImageBufAlgo::render_line(img, L, y, W - R, y, grey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, L - 6, y + 5, s.str(), 14, font, black, ImageBufAlgo::TextAlignX::Right);
        }
    ImageBufAlgo::render_box(img, L, T, W - R, H - B, black);
    ImageBufAlgo::render_text(img, (L + W - R) / 2, H - 22, "frame time (ms, log scale)", 16, font, black,
                              ImageBufAlgo::TextAlignX::Center);
    ImageBufAlgo::render_text(img, L, T - 12, "RMSE against the converged image (log scale)", 16, font, black);
    ImageBufAlgo::render_text(img, W / 2, 24, title, 17, font, black, ImageBufAlgo::TextAlignX::Center);
    // The converged reference's time and a quarter of it.
    if (refMs > 0)
        for (double f : {1.0, 0.25}) {
            const double v = refMs * f;
            if (std::log10(v) < lx0 || std::log10(v) > lx1) continue;
            const int x = px(v);
            for (int y = T; y < H - B; y += 10) ImageBufAlgo::render_line(img, x, y, x, std::min(y + 5, H - B), dark);
            ImageBufAlgo::render_text(img, x - 4, T + 16 + (f < 1 ? 18 : 0),
                                      f < 1 ? "1/4 of the converged time" : "converged reference (N4)", 13, font, dark,
                                      ImageBufAlgo::TextAlignX::Right);
        }
    const float colours[4][3] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.5f, 0.05f}, {0.17f, 0.63f, 0.17f}, {0.84f, 0.15f, 0.16f}};
    auto colourOf = [&](int m) -> const float* {
        const int i = m <= 1 ? 0 : m <= 2 ? 1 : m <= 4 ? 2 : 3;
        return colours[i];
    };
    // Pareto front: a staircase through the front points in time order.
    std::vector<const GridPoint*> front;
    for (const auto& p : pts)
        if (p.pareto) front.push_back(&p);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {
        const int xa = px(front[i]->ms), ya = py(front[i]->err.rmse), xb = px(front[i + 1]->ms),
                  yb = py(front[i + 1]->err.rmse);
        for (int w = 0; w < 2; ++w) {
            ImageBufAlgo::render_line(img, xa, ya + w, xb, ya + w, black);
            ImageBufAlgo::render_line(img, xb + w, ya, xb + w, yb, black);
        }
    }
    // Points: marker size by ds (larger = finer), colour by M.
    for (const auto& p : pts) {
        const int x = px(p.ms), y = py(p.err.rmse);
        const int r = p.ds <= 0.25 ? 6 : p.ds <= 0.5 ? 5 : p.ds <= 1 ? 4 : 3;
        ImageBufAlgo::render_box(img, x - r, y - r, x + r, y + r, cspan<float>(colourOf(p.m), 3), true);
        if (p.half) ImageBufAlgo::render_box(img, x - r + 2, y - r + 2, x + r - 2, y + r - 2, white, true);
        if (p.pareto) {
            ImageBufAlgo::render_box(img, x - r - 3, y - r - 3, x + r + 3, y + r + 3, black);
            ImageBufAlgo::render_box(img, x - r - 2, y - r - 2, x + r + 2, y + r + 2, black);
        }
    }
    // Labels of the front where they fit: right of the point, else left; skipped when both
    // would overlap a label already placed or leave the plot (the CSV and the table list all).
    std::vector<std::array<int, 4>> placed;
    auto overlaps = [&](int x0, int y0, int x1, int y1) {
        if (x0 < L + 2 || x1 > W - R - 2 || y0 < T + 2 || y1 > H - B - 2) return true;
        for (const auto& b : placed)
            if (x0 < b[2] && b[0] < x1 && y0 < b[3] && b[1] < y1) return true;
        return false;
    };
    for (const GridPoint* p : front) {
        const int x = px(p->ms), y = py(p->err.rmse);
        const std::string text = pointLabel(*p);
        const int tw = int(text.size()) * 7 + 4;
        const int candidates[3][2] = {{x + 10, y - 8}, {x - 10 - tw, y - 8}, {x + 10, y + 18}};
        for (const auto& c : candidates) {
            if (overlaps(c[0], c[1] - 12, c[0] + tw, c[1] + 3)) continue;
            ImageBufAlgo::render_text(img, c[0], c[1], text, 12, font, black);
            placed.push_back({c[0], c[1] - 12, c[0] + tw, c[1] + 3});
            break;
        }
    }
    if (deflt) {
        const float magenta[3] = {0.8f, 0.0f, 0.8f};
        const int x = px(deflt->ms), y = py(deflt->err.rmse);
        for (int k = 9; k <= 11; ++k) ImageBufAlgo::render_box(img, x - k, y - k, x + k, y + k, magenta);
        ImageBufAlgo::render_text(img, x + 6, y + 28, "default (M4 ds0.5 N4)", 13, font, magenta);
    }
    // Legend.
    int ly = T + 10;
    const int lx = W - R + 18;
    ImageBufAlgo::render_text(img, lx, ly, "colour: M", 14, font, black);
    ly += 20;
    for (int i = 0; i < 4; ++i, ly += 20) {
        const int m = 1 << i;
        ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, cspan<float>(colours[i], 3), true);
        ImageBufAlgo::render_text(img, lx + 18, ly, "M = " + std::to_string(m), 14, font, black);
    }
    ly += 10;
    ImageBufAlgo::render_text(img, lx, ly, "size: ds", 14, font, black);
    ly += 20;
    for (double ds : {0.25, 0.5, 1.0, 2.0}) {
        const int r = ds <= 0.25 ? 6 : ds <= 0.5 ? 5 : ds <= 1 ? 4 : 3;
        ImageBufAlgo::render_box(img, lx + 5 - r, ly - 5 - r, lx + 5 + r, ly - 5 + r, dark, true);
        std::ostringstream s;
        s << "ds = " << ds;
        ImageBufAlgo::render_text(img, lx + 18, ly, s.str(), 14, font, black);
        ly += 20;
    }
    ly += 10;
    ImageBufAlgo::render_box(img, lx - 1, ly - 12, lx + 11, ly, black);
    ImageBufAlgo::render_text(img, lx + 18, ly, "Pareto front", 14, font, black);
    ly += 20;
    ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, dark, true);
    ImageBufAlgo::render_box(img, lx + 3, ly - 7, lx + 7, ly - 3, white, true);
    ImageBufAlgo::render_text(img, lx + 18, ly, "half-res field", 14, font, black);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "labels: M, ds, N", 13, font, black);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "time: median", 13, font, black);
    fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    if (!img.write(path)) throw InputError(path + ": cannot write the plot: " + img.geterror());
}

} // namespace halo::bench
