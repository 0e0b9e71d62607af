#include "Plot.h"

namespace halo::bench {

std::string pointLabel(const GridPoint& p) {
    std::ostringstream s;
    s << (p.m > 0 ? "M" + std::to_string(p.m) : std::string("Mdepth")) << " ds" << p.ds << " N" << p.n << (p.half ? " half" : "")
      << (p.recon == Reconstruction::CubicSlices ? " cubic" : "") << " s" << p.sub;
    return s.str();
}

namespace {

using namespace OIIO;

const char* const kFont = "DejaVuSans";
const float kWhite[3] = {1, 1, 1}, kBlack[3] = {0, 0, 0}, kGrey[3] = {0.85f, 0.85f, 0.85f},
            kDark[3] = {0.35f, 0.35f, 0.35f}, kMagenta[3] = {0.8f, 0.0f, 0.8f};
const float kColours[4][3] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.5f, 0.05f}, {0.17f, 0.63f, 0.17f}, {0.84f, 0.15f, 0.16f}};

const float* colourOf(int m) { return kColours[m <= 1 ? 0 : m <= 2 ? 1 : m <= 4 ? 2 : 3]; }
int radiusOf(double ds) { return ds <= 0.25 ? 6 : ds <= 0.5 ? 5 : ds <= 1 ? 4 : 3; }

// The plot's frame: log-log axes over the points (and the reference time and levels).
struct Frame {
    static constexpr int W = 1100, H = 720, L = 95, R = 210, T = 60, B = 75;
    double lx0 = 0, lx1 = 1, ly0 = 0, ly1 = 1;
    int px(double ms) const { return L + int((std::log10(ms) - lx0) / (lx1 - lx0) * (W - L - R)); }
    int py(double e) const {
        return H - B - int((std::log10(std::max(e, 1e-6)) - ly0) / (ly1 - ly0) * (H - T - B));
    }
};

Frame frameFor(const std::vector<GridPoint>& pts, Metric metric, double refMs, const std::vector<PlotLevel>& levels) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : pts) {
        x0 = std::min(x0, p.ms), x1 = std::max(x1, p.ms);
        const double e = std::max(p.value(metric), 1e-6);
        y0 = std::min(y0, e), y1 = std::max(y1, e);
    }
    for (const auto& l : levels)
        if (l.value > 0) y0 = std::min(y0, l.value), y1 = std::max(y1, l.value);
    if (refMs > 0) x1 = std::max(x1, refMs);
    Frame f;
    f.lx0 = std::floor(std::log10(x0) * 4) / 4, f.lx1 = std::ceil(std::log10(x1) * 4) / 4 + 1e-9;
    // A tenth of a decade above the highest point: the guides' labels sit at the top.
    f.ly0 = std::floor(std::log10(y0) * 4) / 4, f.ly1 = std::ceil((std::log10(y1) + 0.1) * 4) / 4 + 1e-9;
    return f;
}

// Grid lines and ticks at 1, 2, 5 x 10^k, the box and the axis titles.
void drawAxes(ImageBuf& img, const Frame& f, const std::string& yTitle, const std::string& title) {
    const int W = Frame::W, H = Frame::H, L = Frame::L, R = Frame::R, T = Frame::T, B = Frame::B;
    for (int k = int(std::floor(f.lx0)); k <= int(std::ceil(f.lx1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < f.lx0 || std::log10(v) > f.lx1) continue;
            const int x = f.px(v);
            ImageBufAlgo::render_line(img, x, T, x, H - B, kGrey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, x, H - B + 20, s.str(), 14, kFont, kBlack, ImageBufAlgo::TextAlignX::Center);
        }
    for (int k = int(std::floor(f.ly0)); k <= int(std::ceil(f.ly1)); ++k)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, k);
            if (std::log10(v) < f.ly0 || std::log10(v) > f.ly1) continue;
            const int y = f.py(v);
            ImageBufAlgo::render_line(img, L, y, W - R, y, kGrey);
            std::ostringstream s;
            s << v;
            ImageBufAlgo::render_text(img, L - 6, y + 5, s.str(), 14, kFont, kBlack, ImageBufAlgo::TextAlignX::Right);
        }
    ImageBufAlgo::render_box(img, L, T, W - R, H - B, kBlack);
    ImageBufAlgo::render_text(img, (L + W - R) / 2, H - 22, "frame time (ms, log scale; median)", 16, kFont, kBlack,
                              ImageBufAlgo::TextAlignX::Center);
    ImageBufAlgo::render_text(img, L, T - 12, yTitle, 16, kFont, kBlack);
    ImageBufAlgo::render_text(img, W / 2, 24, title, 17, kFont, kBlack, ImageBufAlgo::TextAlignX::Center);
}

// Dashed lines: vertical at the converged render's time and a quarter of it, horizontal at the
// levels (floor, bounds).
void drawGuides(ImageBuf& img, const Frame& f, double refMs, const std::vector<PlotLevel>& levels) {
    const int W = Frame::W, H = Frame::H, L = Frame::L, R = Frame::R, T = Frame::T, B = Frame::B;
    if (refMs > 0)
        for (double k : {1.0, 0.25}) {
            const double v = refMs * k;
            if (std::log10(v) < f.lx0 || std::log10(v) > f.lx1) continue;
            const int x = f.px(v);
            for (int y = T; y < H - B; y += 10) ImageBufAlgo::render_line(img, x, y, x, std::min(y + 5, H - B), kDark);
            ImageBufAlgo::render_text(img, x - 4, T + 16 + (k < 1 ? 18 : 0),
                                      k < 1 ? "1/4 of the converged time" : "converged render", 13, kFont, kDark,
                                      ImageBufAlgo::TextAlignX::Right);
        }
    for (const auto& l : levels) {
        if (l.value <= 0) continue;
        const int y = f.py(l.value);
        if (y < T || y > H - B) continue;
        for (int x = L; x < W - R; x += 12) ImageBufAlgo::render_line(img, x, y, std::min(x + 6, W - R), y, kDark);
        ImageBufAlgo::render_text(img, W - R - 4, y - 4, l.label, 12, kFont, kDark, ImageBufAlgo::TextAlignX::Right);
    }
}

// The points (marker size by ds, colour by M, hollow for the half-resolution field, a cross for
// cubic-slices), the front as a staircase with its labels where they fit, the scene default.
void drawPoints(ImageBuf& img, const Frame& f, const std::vector<GridPoint>& pts, Metric metric, const GridPoint* deflt) {
    std::vector<const GridPoint*> front;
    for (const auto& p : pts)
        if (p.onFront(metric)) front.push_back(&p);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
    for (std::size_t i = 0; i + 1 < front.size(); ++i) {
        const int xa = f.px(front[i]->ms), ya = f.py(front[i]->value(metric)), xb = f.px(front[i + 1]->ms),
                  yb = f.py(front[i + 1]->value(metric));
        for (int w = 0; w < 2; ++w) {
            ImageBufAlgo::render_line(img, xa, ya + w, xb, ya + w, kBlack);
            ImageBufAlgo::render_line(img, xb + w, ya, xb + w, yb, kBlack);
        }
    }
    for (const auto& p : pts) {
        const int x = f.px(p.ms), y = f.py(p.value(metric)), r = radiusOf(p.ds);
        ImageBufAlgo::render_box(img, x - r, y - r, x + r, y + r, cspan<float>(colourOf(p.m), 3), true);
        if (p.half) ImageBufAlgo::render_box(img, x - r + 2, y - r + 2, x + r - 2, y + r - 2, kWhite, true);
        if (p.recon == Reconstruction::CubicSlices) {
            ImageBufAlgo::render_line(img, x - r, y - r, x + r, y + r, kBlack);
            ImageBufAlgo::render_line(img, x - r, y + r, x + r, y - r, kBlack);
        }
        if (p.onFront(metric))
            for (int k = 2; k <= 3; ++k) ImageBufAlgo::render_box(img, x - r - k, y - r - k, x + r + k, y + r + k, kBlack);
    }
    // Labels of the front: right of the point, else left, else below; skipped where all three
    // would overlap a label already placed or leave the plot (the CSV and the table list all).
    std::vector<std::array<int, 4>> placed;
    auto overlaps = [&](int x0, int y0, int x1, int y1) {
        if (x0 < Frame::L + 2 || x1 > Frame::W - Frame::R - 2 || y0 < Frame::T + 2 || y1 > Frame::H - Frame::B - 2) return true;
        for (const auto& b : placed)
            if (x0 < b[2] && b[0] < x1 && y0 < b[3] && b[1] < y1) return true;
        return false;
    };
    if (deflt) {  // its label's place is taken first
        const int x = f.px(deflt->ms), y = f.py(deflt->value(metric));
        for (int k = 9; k <= 11; ++k) ImageBufAlgo::render_box(img, x - k, y - k, x + k, y + k, kMagenta);
        const std::string text = "scene default";
        ImageBufAlgo::render_text(img, x + 6, y + 28, text, 13, kFont, kMagenta);
        placed.push_back({x + 6, y + 15, x + 6 + int(text.size()) * 7, y + 31});
    }
    for (const GridPoint* p : front) {
        const int x = f.px(p->ms), y = f.py(p->value(metric));
        const std::string text = pointLabel(*p);
        const int tw = int(text.size()) * 7 + 4;
        const int candidates[3][2] = {{x + 10, y - 8}, {x - 10 - tw, y - 8}, {x + 10, y + 18}};
        for (const auto& c : candidates) {
            if (overlaps(c[0], c[1] - 12, c[0] + tw, c[1] + 3)) continue;
            ImageBufAlgo::render_text(img, c[0], c[1], text, 12, kFont, kBlack);
            placed.push_back({c[0], c[1] - 12, c[0] + tw, c[1] + 3});
            break;
        }
    }
}

void drawLegend(ImageBuf& img) {
    int ly = Frame::T + 10;
    const int lx = Frame::W - Frame::R + 18;
    ImageBufAlgo::render_text(img, lx, ly, "colour: M", 14, kFont, kBlack);
    ly += 20;
    for (int i = 0; i < 4; ++i, ly += 20) {
        ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, cspan<float>(kColours[i], 3), true);
        ImageBufAlgo::render_text(img, lx + 18, ly, "M = " + std::to_string(1 << i) + (i == 3 ? "+" : ""), 14, kFont, kBlack);
    }
    ly += 10;
    ImageBufAlgo::render_text(img, lx, ly, "size: ds", 14, kFont, kBlack);
    ly += 20;
    for (double ds : {0.25, 0.5, 1.0, 2.0}) {
        const int r = radiusOf(ds);
        ImageBufAlgo::render_box(img, lx + 5 - r, ly - 5 - r, lx + 5 + r, ly - 5 + r, kDark, true);
        std::ostringstream s;
        s << "ds = " << ds;
        ImageBufAlgo::render_text(img, lx + 18, ly, s.str(), 14, kFont, kBlack);
        ly += 20;
    }
    ly += 10;
    ImageBufAlgo::render_box(img, lx - 1, ly - 12, lx + 11, ly, kBlack);
    ImageBufAlgo::render_text(img, lx + 18, ly, "Pareto front", 14, kFont, kBlack);
    ly += 20;
    ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, kDark, true);
    ImageBufAlgo::render_box(img, lx + 3, ly - 7, lx + 7, ly - 3, kWhite, true);
    ImageBufAlgo::render_text(img, lx + 18, ly, "half-res field", 14, kFont, kBlack);
    ly += 20;
    ImageBufAlgo::render_box(img, lx, ly - 10, lx + 10, ly, kDark, true);
    ImageBufAlgo::render_line(img, lx, ly - 10, lx + 10, ly, kBlack);
    ImageBufAlgo::render_line(img, lx, ly, lx + 10, ly - 10, kBlack);
    ImageBufAlgo::render_text(img, lx + 18, ly, "cubic-slices", 14, kFont, kBlack);
    ly += 20;
    for (int k = 3; k <= 4; ++k) ImageBufAlgo::render_box(img, lx + 5 - k, ly - 5 - k, lx + 5 + k, ly - 5 + k, kMagenta);
    ImageBufAlgo::render_text(img, lx + 18, ly, "scene default", 14, kFont, kMagenta);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "labels: M, ds, N,", 13, kFont, kBlack);
    ly += 16;
    ImageBufAlgo::render_text(img, lx, ly, "  s = surface sub-samples", 13, kFont, kBlack);
    ly += 20;
    ImageBufAlgo::render_text(img, lx, ly, "time: median", 13, kFont, kBlack);
}

} // namespace

void drawPlot(const std::string& path, const std::vector<GridPoint>& pts, Metric metric, const std::string& title,
              double refMs, const GridPoint* deflt, const std::vector<PlotLevel>& levels) {
    ImageBuf img(ImageSpec(Frame::W, Frame::H, 3, TypeDesc::UINT8));
    ImageBufAlgo::fill(img, kWhite);
    const Frame f = frameFor(pts, metric, refMs, levels);
    drawAxes(img, f,
             metric == Metric::Rmse ? "RMSE against the converged render (log scale)"
                                    : "stripe measure against the converged render (1/255, log scale)",
             title);
    drawGuides(img, f, refMs, levels);
    drawPoints(img, f, pts, metric, deflt);
    drawLegend(img);
    fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path());
    if (!img.write(path)) throw InputError(path + ": cannot write the plot: " + img.geterror());
}

} // namespace halo::bench
