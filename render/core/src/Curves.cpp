#include "halo/Curves.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace halo {

namespace {
template <class P> void sortPoints(std::vector<P>& pts) {
    std::stable_sort(pts.begin(), pts.end(), [](const P& a, const P& b) { return a.pos < b.pos; });
}

// Shared by ColorRamp and Curve: find the segment and the weight of x.
template <class P, class V, class Get>
V piecewiseLinear(const std::vector<P>& pts, double x, V empty, Get get) {
    if (pts.empty()) return empty;
    if (!(x > pts.front().pos)) return get(pts.front()); // also catches NaN
    if (x >= pts.back().pos) return get(pts.back());
    const auto it = std::upper_bound(pts.begin(), pts.end(), x,
                                     [](double v, const P& p) { return v < p.pos; });
    const P& b = *it;
    const P& a = *(it - 1);
    const double w = b.pos > a.pos ? (x - a.pos) / (b.pos - a.pos) : 1.0;
    return get(a) * (1.0 - w) + get(b) * w;
}
} // namespace

ColorRamp::ColorRamp(std::vector<ColorPoint> pts) { setPoints(std::move(pts)); }

void ColorRamp::setPoints(std::vector<ColorPoint> pts) {
    sortPoints(pts);
    points_ = std::move(pts);
}

int ColorRamp::addPoint(ColorPoint p) {
    auto it = std::upper_bound(points_.begin(), points_.end(), p.pos,
                               [](double v, const ColorPoint& q) { return v < q.pos; });
    it = points_.insert(it, p);
    return static_cast<int>(it - points_.begin());
}

void ColorRamp::removePoint(int index) {
    if (index >= 0 && index < static_cast<int>(points_.size())) points_.erase(points_.begin() + index);
}

void ColorRamp::setPoint(int index, ColorPoint p) {
    if (index < 0 || index >= static_cast<int>(points_.size())) return;
    const double lo = index > 0 ? points_[index - 1].pos : 0.0;
    const double hi = index + 1 < static_cast<int>(points_.size()) ? points_[index + 1].pos : 1.0;
    p.pos = std::clamp(p.pos, lo, hi);
    points_[index] = p;
}

glm::dvec4 ColorRamp::evaluate(double x) const {
    return piecewiseLinear(points_, x, glm::dvec4(0.0), [](const ColorPoint& p) { return p.rgba; });
}

std::vector<float> ColorRamp::bake(int n) const {
    std::vector<float> out(static_cast<std::size_t>(n) * 4);
    for (int i = 0; i < n; ++i) {
        const glm::dvec4 c = evaluate(n > 1 ? double(i) / (n - 1) : 0.0);
        for (int k = 0; k < 4; ++k) out[4 * i + k] = static_cast<float>(c[k]);
    }
    return out;
}

std::vector<glm::dvec4> ColorRamp::premultipliedIntegral(int n) const {
    auto pm = [&](double x) {
        const glm::dvec4 c = evaluate(x);
        return glm::dvec4(glm::dvec3(c) * c.a, c.a);
    };
    // Simpson on [a, b], exact for the quadratic premultiplied colour of one linear piece.
    auto simpson = [&](double a, double b) { return (b - a) / 6.0 * (pm(a) + 4.0 * pm(0.5 * (a + b)) + pm(b)); };
    std::vector<double> knots;
    for (const auto& p : points_)
        if (p.pos > 0 && p.pos < 1) knots.push_back(p.pos);
    std::vector<glm::dvec4> out(std::size_t(std::max(n, 1)), glm::dvec4(0));
    glm::dvec4 sum(0);
    double x0 = 0;
    std::size_t k = 0;
    for (int i = 1; i < n; ++i) {
        const double x1 = double(i) / (n - 1);
        for (; k < knots.size() && knots[k] <= x1; ++k) {  // split at the ramp's points
            if (knots[k] > x0) sum += simpson(x0, knots[k]);
            x0 = std::max(x0, knots[k]);
        }
        sum += simpson(x0, x1);
        x0 = x1;
        out[std::size_t(i)] = sum;
    }
    return out;
}

double ColorRamp::maxAlpha() const {
    double m = 0;
    for (const auto& p : points_) m = std::max(m, p.rgba.a);
    return m;
}

bool ColorRamp::isOnePiece() const {
    if (points_.size() < 2) return true;
    const ColorPoint &a = points_.front(), &b = points_.back();
    constexpr double kEps = 1e-9;
    if (a.pos > kEps || b.pos < 1 - kEps) {  // constant beyond an end inside [0,1]: a bend there
        for (const auto& p : points_)
            if (glm::any(glm::greaterThan(glm::abs(p.rgba - a.rgba), glm::dvec4(kEps)))) return false;
        return true;
    }
    for (const auto& p : points_) {
        const double t = (p.pos - a.pos) / (b.pos - a.pos);
        const glm::dvec4 onLine = a.rgba + t * (b.rgba - a.rgba);
        if (glm::any(glm::greaterThan(glm::abs(p.rgba - onLine), glm::dvec4(kEps)))) return false;
    }
    return true;
}

Curve::Curve(std::vector<CurvePoint> pts) { setPoints(std::move(pts)); }

void Curve::setPoints(std::vector<CurvePoint> pts) {
    sortPoints(pts);
    points_ = std::move(pts);
}

double Curve::evaluate(double x) const {
    return piecewiseLinear(points_, x, 1.0, [](const CurvePoint& p) { return p.value; });
}

bool Curve::isConstant() const {
    for (const auto& p : points_)
        if (p.value != points_.front().value) return false;
    return true;
}

double AngularFunction::evaluate(double thetaRad) const {
    if (ranges.empty()) return 1.0;
    const double deg = thetaRad * 180.0 / std::numbers::pi;
    double h = 0;
    for (const auto& r : ranges) {
        double diff = std::fmod(std::fabs(deg - r.centerDeg), 360.0);
        if (diff > 180.0) diff = 360.0 - diff;
        const double half = std::max(0.0, r.widthDeg) * 0.5;
        double w;
        if (diff <= half) w = 1.0;
        else if (r.softnessDeg > 0) w = std::max(0.0, 1.0 - (diff - half) / r.softnessDeg);
        else w = 0.0;
        h = std::max(h, w);
    }
    return h;
}

double AngularFunction::mean() const {
    if (ranges.empty()) return 1.0;
    // Exact enough at 0.1 degree steps; only used for the degenerate direction.
    double s = 0;
    const int n = 3600;
    for (int i = 0; i < n; ++i) s += evaluate((i + 0.5) * 2.0 * std::numbers::pi / n);
    return s / n;
}

} // namespace halo
