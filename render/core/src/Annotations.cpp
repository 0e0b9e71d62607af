// Annotations.h: text and shapes drawn with their pixel coverage, and the layout of the scale bar
// and the orientation letters.
#include "halo/Annotations.h"

#include "halo/Camera.h"
#include "halo/Error.h"
#include "halo/Scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace halo {

std::string figureFontPath(bool bold) {
    // Debian's fonts-dejavu-core; the font is found by path so no fontconfig lookup can pick another.
    const std::string p = bold ? "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"
                               : "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (!std::filesystem::exists(p)) throw RenderError(p + ": the figure font is not installed (Debian package fonts-dejavu-core)");
    return p;
}

namespace {

int fontPixels(double sizePx) { return std::max(4, int(std::lround(sizePx))); }

// The ink box of a text, relative to its left end on the baseline (y down).
OIIO::ROI inkBox(const std::string& text, int px, const std::string& font) {
    OIIO::ROI r = OIIO::ImageBufAlgo::text_size(text, px, font);
    if (!r.defined()) throw RenderError(font + ": cannot set text in this font: " + OIIO::geterror());
    return r;
}

} // namespace

TextExtent measureText(const std::string& text, double sizePx, bool bold) {
    const std::string font = figureFontPath(bold);
    const int px = fontPixels(sizePx);
    TextExtent e;
    if (text.empty()) return e;
    const OIIO::ROI r = inkBox(text, px, font);
    // Ascent and descent at least those of "H" and "g", so texts of one size share a line height.
    const OIIO::ROI cap = inkBox("H", px, font), desc = inkBox("g", px, font);
    e.width = std::max(0, r.xend);
    e.ascent = std::max(-r.ybegin, -cap.ybegin);
    e.descent = std::max(r.yend, desc.yend);
    return e;
}

void Canvas::blend(int x, int y, double coverage, const glm::dvec4& c) {
    const int row = y - top_;
    if (x < 0 || x >= img_.width || row < 0 || row >= img_.height || coverage <= 0) return;
    const double a = std::clamp(coverage, 0.0, 1.0) * c.a;
    float* p = img_.at(x, img_.height - 1 - row);  // bottom-up rows
    for (int k = 0; k < 3; ++k) p[k] = float(c[k] * a + p[k] * (1 - a));
    p[3] = float(a + p[3] * (1 - a));
}

void Canvas::fillRect(glm::dvec2 lo, glm::dvec2 hi, glm::dvec4 rgba) {
    const int x0 = int(std::floor(lo.x)), x1 = int(std::ceil(hi.x));
    const int y0 = std::max(int(std::floor(lo.y)), top_), y1 = std::min(int(std::ceil(hi.y)), top_ + img_.height);
    for (int y = y0; y < y1; ++y) {
        const double cy = std::min(hi.y, y + 1.0) - std::max(lo.y, double(y));
        for (int x = std::max(x0, 0); x < std::min(x1, img_.width); ++x) {
            const double cx = std::min(hi.x, x + 1.0) - std::max(lo.x, double(x));
            blend(x, y, cx * cy, rgba);
        }
    }
}

void Canvas::line(glm::dvec2 a, glm::dvec2 b, double width, glm::dvec4 rgba) {
    const glm::dvec2 d = b - a;
    const double len = glm::length(d);
    if (len < 1e-9) return;
    const glm::dvec2 u = d / len, n(-u.y, u.x);
    const double h = width / 2;
    const glm::dvec2 lo = glm::min(a, b) - glm::dvec2(h + 1), hi = glm::max(a, b) + glm::dvec2(h + 1);
    for (int y = std::max(int(std::floor(lo.y)), top_); y < std::min(int(std::ceil(hi.y)), top_ + img_.height); ++y)
        for (int x = std::max(int(std::floor(lo.x)), 0); x < std::min(int(std::ceil(hi.x)), img_.width); ++x) {
            const glm::dvec2 p = glm::dvec2(x + 0.5, y + 0.5) - a;
            const double along = glm::dot(p, u), across = std::abs(glm::dot(p, n));
            // Coverage of a one-pixel box filter, separably across and along the line.
            const double ca = std::clamp(h - across + 0.5, 0.0, 1.0) - std::clamp(-h - across + 0.5, 0.0, 1.0);
            const double cl = std::clamp(along + 0.5, 0.0, 1.0) - std::clamp(along - len + 0.5, 0.0, 1.0);
            blend(x, y, ca * cl, rgba);
        }
}

void Canvas::disc(glm::dvec2 c, double r, glm::dvec4 rgba) {
    for (int y = std::max(int(std::floor(c.y - r - 1)), top_); y < std::min(int(std::ceil(c.y + r + 1)), top_ + img_.height); ++y)
        for (int x = std::max(int(std::floor(c.x - r - 1)), 0); x < std::min(int(std::ceil(c.x + r + 1)), img_.width); ++x)
            blend(x, y, std::clamp(r - glm::length(glm::dvec2(x + 0.5, y + 0.5) - c) + 0.5, 0.0, 1.0), rgba);
}

void Canvas::text(const std::string& s, glm::dvec2 leftBaseline, double sizePx, glm::dvec4 rgba, bool bold) {
    if (s.empty()) return;
    const std::string font = figureFontPath(bold);
    const int px = fontPixels(sizePx);
    const OIIO::ROI r = inkBox(s, px, font);
    const int ox = int(std::lround(leftBaseline.x)), oy = int(std::lround(leftBaseline.y));
    // Only set the text when some of its box lies in this band.
    if (oy + r.yend + 1 < top_ || oy + r.ybegin - 1 >= top_ + img_.height) return;
    const int pad = 2, w = r.xend - r.xbegin + 2 * pad, h = r.yend - r.ybegin + 2 * pad;
    OIIO::ImageBuf cov(OIIO::ImageSpec(w, h, 1, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::zero(cov);
    const float one = 1.0f;
    if (!OIIO::ImageBufAlgo::render_text(cov, pad - r.xbegin, pad - r.ybegin, s, px, font, {&one, 1}))
        throw RenderError(font + ": cannot set '" + s + "': " + cov.geterror());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float c = 0;
            cov.getpixel(x, y, &c, 1);
            if (c > 0) blend(ox + r.xbegin - pad + x, oy + r.ybegin - pad + y, c, rgba);
        }
}

double figurePixelsPerMm(const Camera& c, int width, int height) {
    const double shorter = std::min(width, height);
    if (c.projection == Projection::Orthographic) return shorter / c.orthoHeight;
    const double span = 2 * c.distance * std::tan(glm::radians(c.fovYDeg) / 2);  // at the target's depth
    return shorter / span;
}

std::string patientDirection(glm::dvec3 d) {
    const double len = glm::length(d);
    if (!(len > 0)) return "";
    d /= len;
    const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
    std::array<int, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(d[a]) > std::abs(d[b]); });
    const double minComponent = std::sin(glm::radians(22.5));
    std::string s;
    for (int a : order)
        if (std::abs(d[a]) > minComponent) s += d[a] >= 0 ? pos[a] : neg[a];
    return s;
}

namespace {

std::string mmText(double mm) {
    std::ostringstream o;
    o << mm;
    return o.str();
}

PlacedText placed(const std::string& text, glm::dvec2 pos, double sizePx, bool bold = false) {
    PlacedText t;
    t.text = text;
    t.pos = pos;
    t.sizePx = sizePx;
    t.bold = bold;
    t.extent = measureText(text, sizePx, bold);
    return t;
}

// Whether each preview pixel holds the figure (differs from the scene's background), and the
// bounding box of those pixels in figure pixels.
struct ContentMask {
    int w = 0, h = 0;
    std::vector<unsigned char> on;  // top-down rows
    double fraction(glm::dvec2 lo, glm::dvec2 hi, int figW, int figH) const {
        if (w == 0) return 0;
        const int x0 = std::clamp(int(std::floor(lo.x / figW * w)), 0, w), x1 = std::clamp(int(std::ceil(hi.x / figW * w)), 0, w);
        const int y0 = std::clamp(int(std::floor(lo.y / figH * h)), 0, h), y1 = std::clamp(int(std::ceil(hi.y / figH * h)), 0, h);
        if (x1 <= x0 || y1 <= y0) return 0;
        std::size_t n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) n += on[std::size_t(y) * w + x];
        return double(n) / double((x1 - x0) * (y1 - y0));
    }
};

ContentMask contentMask(const Image& preview, const RenderSettings& rs) {
    ContentMask m;
    m.w = preview.width;
    m.h = preview.height;
    m.on.assign(std::size_t(m.w) * m.h, 0);
    const glm::dvec4 bg = rs.transparentBackground ? glm::dvec4(0)
                                                   : glm::dvec4(glm::dvec3(rs.background) * rs.background.a, rs.background.a);
    for (int y = 0; y < m.h; ++y)
        for (int x = 0; x < m.w; ++x) {
            const float* p = preview.at(x, m.h - 1 - y);
            double diff = 0;
            for (int k = 0; k < 4; ++k) diff = std::max(diff, std::abs(p[k] - bg[k]));
            m.on[std::size_t(y) * m.w + x] = diff > 6.0 / 255;
        }
    return m;
}

void contentBox(const ContentMask& m, AnnotationLayout& l) {
    l.contentLo = {0, 0};
    l.contentHi = {l.width, l.height};
    if (m.w == 0) return;
    int x0 = m.w, y0 = m.h, x1 = -1, y1 = -1;
    for (int y = 0; y < m.h; ++y)
        for (int x = 0; x < m.w; ++x)
            if (m.on[std::size_t(y) * m.w + x]) { x0 = std::min(x0, x); x1 = std::max(x1, x); y0 = std::min(y0, y); y1 = std::max(y1, y); }
    if (x1 < 0) return;
    const double sx = double(l.width) / m.w, sy = double(l.height) / m.h;
    l.contentLo = {x0 * sx, y0 * sy};
    l.contentHi = {(x1 + 1) * sx, (y1 + 1) * sy};
}

void layoutScaleBar(const Scene& s, const ContentMask& mask, AnnotationLayout& l) {
    const double mm = s.annotations.scaleBarMm;
    l.barPixels = mm * figurePixelsPerMm(s.camera, l.width, l.height);
    if (l.barPixels > 0.8 * l.width)
        throw InputError("scale bar: " + mmText(mm) + " mm is " + std::to_string(int(std::lround(l.barPixels))) +
                         " pixels, more than 80% of the figure's width of " + std::to_string(l.width) + "; choose a shorter bar");
    if (l.barPixels < 4)
        throw InputError("scale bar: " + mmText(mm) + " mm is less than 4 pixels in this figure; choose a longer bar");
    const bool persp = s.camera.projection == Projection::Perspective;
    const std::string text = mmText(mm) + " mm" + (persp ? " at the focus depth" : "");
    const TextExtent te = measureText(text, l.textPx);
    const double thick = std::max(2.0, l.textPx / 5), gap = l.textPx * 0.35;
    const double boxW = std::max(l.barPixels, te.width), boxH = te.ascent + te.descent + gap + thick;
    if (boxW > l.width - 2 * l.margin || boxH > l.height - 2 * l.margin)
        throw InputError("scale bar: its label '" + text + "' needs " + std::to_string(int(std::ceil(boxW))) + " x " +
                         std::to_string(int(std::ceil(boxH))) + " pixels, more than the " + std::to_string(l.width) + " x " +
                         std::to_string(l.height) + " figure holds inside its margins");
    // The corners in order of preference; Auto takes the one holding the least of the figure.
    const std::array<FigureCorner, 4> corners{FigureCorner::BottomRight, FigureCorner::BottomLeft, FigureCorner::TopRight,
                                              FigureCorner::TopLeft};
    auto boxAt = [&](FigureCorner c) {
        const bool right = c == FigureCorner::BottomRight || c == FigureCorner::TopRight;
        const bool bottom = c == FigureCorner::BottomRight || c == FigureCorner::BottomLeft;
        const glm::dvec2 lo(right ? l.width - l.margin - boxW : l.margin, bottom ? l.height - l.margin - boxH : l.margin);
        return std::pair{lo, lo + glm::dvec2(boxW, boxH)};
    };
    FigureCorner corner = s.annotations.scaleBarCorner;
    if (corner == FigureCorner::Auto) {
        double best = 2;
        for (FigureCorner c : corners) {
            const auto [lo, hi] = boxAt(c);
            const double f = mask.fraction(lo, hi, l.width, l.height);
            if (f < best - 1e-9) { best = f; corner = c; }
        }
    }
    const auto [lo, hi] = boxAt(corner);
    // The bar at the bottom of the box, the text centred above it.
    const double barX = lo.x + (boxW - l.barPixels) / 2;
    l.scaleBar = true;
    l.barLo = {barX, hi.y - thick};
    l.barHi = {barX + l.barPixels, hi.y};
    l.barLabel = placed(text, {lo.x + (boxW - te.width) / 2, lo.y + te.ascent}, l.textPx);
}

void layoutLetters(const Scene& s, AnnotationLayout& l) {
    const glm::dmat3 r = glm::mat3_cast(s.camera.rotation);
    const glm::dvec3 right = r[0], up = r[1];
    const double W = l.width, H = l.height, m = l.margin;
    const double px = l.textPx * 1.1;
    auto add = [&](glm::dvec3 dir, int side) {  // 0 left, 1 right, 2 top, 3 bottom
        const std::string t = patientDirection(dir);
        if (t.empty()) return;
        const TextExtent e = measureText(t, px, true);
        glm::dvec2 pos;
        if (side == 0) pos = {m, H / 2 + e.ascent / 2};
        else if (side == 1) pos = {W - m - e.width, H / 2 + e.ascent / 2};
        else if (side == 2) pos = {W / 2 - e.width / 2, m + e.ascent};
        else pos = {W / 2 - e.width / 2, H - m - e.descent};
        l.letters.push_back(placed(t, pos, px, true));
    };
    add(-right, 0);
    add(right, 1);
    add(up, 2);
    add(-up, 3);
}

} // namespace

AnnotationLayout layoutAnnotations(const Scene& s, int width, int height, const AnnotationInputs& in) {
    if (width < 1 || height < 1) throw RenderError("annotations: empty figure");
    AnnotationLayout l;
    l.width = width;
    l.height = height;
    const double shorter = std::min(width, height);
    l.textPx = std::max(9.0, shorter / 32);
    l.lineWidth = std::max(1.0, l.textPx / 12);
    l.margin = std::max(4.0, l.textPx * 0.8);
    const RenderSettings& rs = s.render;
    const glm::dvec3 bg = rs.transparentBackground ? glm::dvec3(1) : glm::dvec3(rs.background);
    const double luma = 0.2126 * bg.r + 0.7152 * bg.g + 0.0722 * bg.b;
    l.ink = luma > 0.5 ? glm::dvec4(0.05, 0.05, 0.05, 1) : glm::dvec4(0.95, 0.95, 0.95, 1);
    const ContentMask mask = in.preview ? contentMask(*in.preview, rs) : ContentMask{};
    contentBox(mask, l);
    if (s.annotations.scaleBarMm > 0) layoutScaleBar(s, mask, l);
    if (s.annotations.orientationLetters) {
        if (in.orientationKnown) layoutLetters(s, l);
        else l.notes.push_back("orientation letters left out: the scan stores no orientation (give --orient, or Set orientation in the studio)");
    }
    return l;
}

void drawAnnotations(Canvas& c, const AnnotationLayout& l) {
    if (l.scaleBar) {
        c.fillRect(l.barLo, l.barHi, l.ink);
        c.text(l.barLabel.text, l.barLabel.pos, l.barLabel.sizePx, l.ink, l.barLabel.bold);
    }
    for (const auto& t : l.letters) c.text(t.text, t.pos, t.sizePx, l.ink, t.bold);
    for (const auto& co : l.callouts) {
        for (std::size_t i = 1; i < co.leader.size(); ++i) c.line(co.leader[i - 1], co.leader[i], l.lineWidth, l.ink);
        c.disc(co.anchorPx, std::max(1.5, l.lineWidth * 1.5), l.ink);
        c.text(co.label.text, co.label.pos, co.label.sizePx, l.ink, co.label.bold);
    }
}

Image annotationLayer(const AnnotationLayout& l) {
    Image img(l.width, l.height);
    Canvas c(img);
    drawAnnotations(c, l);
    return img;
}

} // namespace halo
