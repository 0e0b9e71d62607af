// The callouts' layout: names in a left and a right column, leaders that do not cross
// (Callouts.h states the method).
#include "halo/Callouts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace halo {

namespace {

double orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double scale = glm::length(b - a) * glm::length(c - a);
    return std::fabs(v) <= 1e-12 * scale ? 0.0 : v;
}

bool onSegment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Each end of one strictly on either side of the other's line: a crossing that exchanging the
// two leaders' slots removes, shortening their total length (the triangle inequality).
bool properlyCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

// Centres as near `want` (ascending) as they can be in that order, at least `pitch` apart,
// within [lo, hi]: least squares, by pool-adjacent-violators on want_i - i pitch (the problem
// is then an isotonic regression; with the same bounds for all, clamping its solution is the
// bounded one's).
std::vector<double> spacedCentres(const std::vector<double>& want, double pitch, double lo, double hi) {
    const std::size_t n = want.size();
    struct Block { double sum; std::size_t count; };
    std::vector<Block> blocks;
    for (std::size_t i = 0; i < n; ++i) {
        blocks.push_back({want[i] - double(i) * pitch, 1});
        while (blocks.size() > 1) {
            const Block& b = blocks.back();
            const Block& a = blocks[blocks.size() - 2];
            if (a.sum / double(a.count) <= b.sum / double(b.count)) break;
            const Block merged{a.sum + b.sum, a.count + b.count};
            blocks.pop_back();
            blocks.back() = merged;
        }
    }
    std::vector<double> c;
    const double zHi = std::max(lo, hi - double(n - 1) * pitch);
    for (const Block& b : blocks)
        for (std::size_t k = 0; k < b.count; ++k) c.push_back(std::clamp(b.sum / double(b.count), lo, zHi));
    for (std::size_t i = 0; i < n; ++i) c[i] += double(i) * pitch;
    return c;
}

struct Item {
    const CalloutTarget* target;
    TextExtent extent;
};

struct Metrics {
    double T, gap, pad, edge, stub, ascent = 0, descent = 0;
    double boxHeight() const { return ascent + descent; }
    double pitch() const { return boxHeight() + gap; }
};

std::string joinNames(const std::vector<Item>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i].target->name;
    return s;
}


// What the columns must keep clear of: the letters, the scale bar and its label.
std::vector<std::pair<glm::dvec2, glm::dvec2>> obstacles(const AnnotationLayout& L) {
    std::vector<std::pair<glm::dvec2, glm::dvec2>> o;
    for (const PlacedText& t : L.letters) o.emplace_back(t.boxLo(), t.boxHi());
    if (L.scaleBar) {
        o.emplace_back(L.barLo, L.barHi);
        if (!L.barLabel.text.empty()) o.emplace_back(L.barLabel.boxLo(), L.barLabel.boxHi());
    }
    return o;
}

// One column: the items of a side, sorted by their anchors' y, placed and drawn into L.
void layoutColumn(AnnotationLayout& L, std::vector<Item> items, bool left, const Metrics& m, double cx) {
    if (items.empty()) return;
    const double W = L.width, H = L.height;
    double outer = left ? m.edge : W - m.edge;
    double top = m.edge, bottom = H - m.edge;
    // Names wider than half the figure fit in no column.
    std::vector<Item> wide;
    const double room = std::fabs(cx - outer) - m.pad - m.stub;
    std::erase_if(items, [&](const Item& it) {
        if (it.extent.width <= room) return false;
        wide.push_back(it);
        return true;
    });
    if (!wide.empty()) L.notes.push_back("callouts left out, wider than half the figure: " + joinNames(wide));
    if (items.empty()) return;
    double maxW = 0;
    for (const Item& it : items) maxW = std::max(maxW, it.extent.width);
    // The inner edge (where the texts end, towards the content): beside the content, or at the
    // figure's edge where that is too narrow.
    auto innerEdge = [&] {
        const double beside = left ? L.contentLo.x - m.pad : L.contentHi.x + m.pad;
        if (left) return beside - maxW >= outer ? beside : outer + maxW;
        return beside + maxW <= outer ? beside : outer - maxW;
    };
    double inner = innerEdge();
    // Keep clear of the letters and the bar: one at the side's middle moves the column inwards,
    // one in a corner shortens it.
    for (const auto& [lo, hi] : obstacles(L)) {
        const double x0 = left ? inner - maxW : inner, x1 = left ? inner : inner + maxW;
        if (!(lo.x < x1 && x0 < hi.x)) continue;
        const double cy = 0.5 * (lo.y + hi.y);
        if (cy > H / 3 && cy < 2 * H / 3) {
            outer = left ? std::max(outer, hi.x + m.gap) : std::min(outer, lo.x - m.gap);
            inner = innerEdge();
        } else if (cy < H / 2) {
            top = std::max(top, hi.y + m.gap);
        } else {
            bottom = std::min(bottom, lo.y - m.gap);
        }
    }
    std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
        const glm::dvec2 p = a.target->anchorPx, q = b.target->anchorPx;
        return p.y != q.y ? p.y < q.y : p.x != q.x ? p.x < q.x : a.target->name < b.target->name;
    });
    const std::size_t capacity = std::size_t(std::max(0.0, std::floor((bottom - top + m.gap) / m.pitch())));
    if (items.size() > capacity) {
        const std::vector<Item> rest(items.begin() + std::ptrdiff_t(capacity), items.end());
        L.notes.push_back(std::string("callouts left out, no room in the ") + (left ? "left" : "right") +
                          " column: " + joinNames(rest));
        items.resize(capacity);
        if (items.empty()) return;
    }
    std::vector<double> want;
    for (const Item& it : items) want.push_back(it.target->anchorPx.y);
    const std::vector<double> centre = spacedCentres(want, m.pitch(), top + 0.5 * m.boxHeight(), bottom - 0.5 * m.boxHeight());
    std::vector<glm::dvec2> port;
    for (double c : centre) port.emplace_back(left ? inner + m.stub : inner - m.stub, c);
    // Leaders that cross exchange slots until none do (each exchange shortens the total).
    std::vector<std::size_t> slot(items.size());
    std::iota(slot.begin(), slot.end(), 0);
    const std::size_t n = items.size();
    for (std::size_t round = 0, changed = 1; changed && round < 4 * n * n + 4; ++round) {
        changed = 0;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (properlyCross(port[slot[i]], items[i].target->anchorPx, port[slot[j]], items[j].target->anchorPx)) {
                    std::swap(slot[i], slot[j]);
                    changed = 1;
                }
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Item& it = items[i];
        PlacedCallout pc;
        pc.name = it.target->name;
        pc.label.text = it.target->name;
        pc.label.sizePx = m.T;
        pc.label.extent = it.extent;
        const double baseline = centre[slot[i]] - 0.5 * m.boxHeight() + m.ascent;
        pc.label.pos = {left ? inner - it.extent.width : inner, baseline};
        pc.anchorPx = it.target->anchorPx;
        pc.leader = {port[slot[i]], it.target->anchorPx};
        L.callouts.push_back(pc);
    }
}

} // namespace

bool segmentsCross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) || (o3 == 0 && onSegment(c, d, a)) ||
           (o4 == 0 && onSegment(c, d, b));
}

void layoutCalloutTargets(AnnotationLayout& layout, const std::vector<CalloutTarget>& targets) {
    layout.callouts.clear();
    if (targets.empty()) return;
    glm::dvec2 lo = layout.contentLo, hi = layout.contentHi;
    if (!(hi.x > lo.x && hi.y > lo.y)) {
        lo = {0, 0};
        hi = {double(layout.width), double(layout.height)};
        layout.contentLo = lo;
        layout.contentHi = hi;
    }
    const double cx = 0.5 * (lo.x + hi.x);
    std::size_t nLeft = 0;
    for (const CalloutTarget& t : targets) nLeft += t.anchorPx.x < cx ? 1 : 0;
    const double T0 = layout.textPx > 0 ? layout.textPx : 12.0;
    const double edge = layout.margin > 0 ? layout.margin : 0.5 * T0;  // between a column and the figure's edge
    // The names' size: the layout's, smaller (down to kCalloutMinTextScale of it, at least 8 px)
    // where the fuller column would not hold them all at it, or a side's widest name would not
    // fit beside the content (then its column would stand over the content).
    const std::size_t fullest = std::max(nLeft, targets.size() - nLeft);
    double boxAt0 = 0;  // the names' box height at T0 (text scales linearly)
    double wideAt0[2] = {0, 0};  // the widest name of the left and the right side at T0
    {
        double a = 0, d = 0;
        for (const CalloutTarget& t : targets) {
            const TextExtent e = measureText(t.name, T0);
            a = std::max(a, e.ascent);
            d = std::max(d, e.descent);
            double& w = wideAt0[t.anchorPx.x < cx ? 0 : 1];
            w = std::max(w, e.width);
        }
        boxAt0 = a + d;
    }
    auto holds = [&](double T) {
        const double pitch = boxAt0 * T / T0 + 0.35 * T + 0.5;  // + rounding of the glyphs' extents
        return double(fullest) * pitch - 0.35 * T <= layout.height - 2 * edge;
    };
    // The columns' outer ends: the figure's edges, or past a letter at a side's middle (the
    // column moves inwards past it, as layoutColumn does).
    double outerL = edge, outerR = layout.width - edge;
    for (const auto& [olo, ohi] : obstacles(layout)) {
        const double cy = 0.5 * (olo.y + ohi.y);
        if (!(cy > layout.height / 3.0 && cy < 2 * layout.height / 3.0)) continue;
        if (ohi.x < cx) outerL = std::max(outerL, ohi.x + 0.35 * T0);
        else outerR = std::min(outerR, olo.x - 0.35 * T0);
    }
    auto besideContent = [&](double T) {
        const double k = T / T0 + 0.01;
        return wideAt0[0] * k <= lo.x - 0.8 * T - outerL && wideAt0[1] * k <= outerR - hi.x - 0.8 * T;
    };
    double T = T0;
    const double minT = std::min(T0, std::max(8.0, kCalloutMinTextScale * T0));
    while (!holds(T) && T * 0.97 >= minT) T *= 0.97;
    if (!besideContent(T)) {
        double t = T;
        while (!besideContent(t) && t * 0.97 >= minT) t *= 0.97;
        if (besideContent(t)) T = t;  // only where it then fits: else the columns go to the edges at T
    }
    Metrics m;
    m.T = T;
    m.gap = 0.35 * T;   // between two names' boxes
    m.pad = 0.8 * T;    // between the content and a column
    m.edge = edge;
    m.stub = 0.3 * T;   // between a name and its leader's start
    std::vector<Item> items;
    for (const CalloutTarget& t : targets) {
        items.push_back({&t, measureText(t.name, m.T)});
        m.ascent = std::max(m.ascent, items.back().extent.ascent);
        m.descent = std::max(m.descent, items.back().extent.descent);
    }
    std::vector<Item> left, right;
    for (const Item& it : items) (it.target->anchorPx.x < cx ? left : right).push_back(it);
    layoutColumn(layout, left, true, m, cx);
    layoutColumn(layout, right, false, m, cx);
}

} // namespace halo
