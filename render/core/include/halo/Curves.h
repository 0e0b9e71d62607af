#pragma once
// Piecewise-linear curves: the value transfer function, halo profiles and value influences are
// all control points over [0,1], evaluated exactly in double (CPU) or baked into lookup tables.
#include <vector>

#include <glm/glm.hpp>

#include "halo/Parameters.h"

namespace halo {

/// A control point: position in [0,1] and straight (not premultiplied) RGBA.
struct ColorPoint {
    double pos = 0;
    glm::dvec4 rgba{0, 0, 0, 0};
    bool operator==(const ColorPoint&) const = default;
};

/// Piecewise-linear RGBA over [0,1]; constant beyond the first and last point; transparent black
/// when empty. Points are kept sorted by position.
class ColorRamp {
public:
    ColorRamp() = default;
    explicit ColorRamp(std::vector<ColorPoint> pts);

    const std::vector<ColorPoint>& points() const { return points_; }
    void setPoints(std::vector<ColorPoint> pts);
    /// Inserts keeping the order; returns the new point's index.
    int addPoint(ColorPoint p);
    void removePoint(int index);
    /// Moves/recolours a point; the position is clamped between its neighbours so the order holds.
    void setPoint(int index, ColorPoint p);

    glm::dvec4 evaluate(double x) const;
    /// n samples at x = i/(n-1), as floats RGBA (for a GL_LINEAR lookup texture).
    std::vector<float> bake(int n) const;
    /// The integral from 0 of the premultiplied ramp (rgb * a, a) at x = i/(n-1), exact (Simpson's
    /// rule on each piece between points, where the product is quadratic): the table a profile
    /// is box-filtered with (docs/halo-pipeline.md, "Profile filter").
    std::vector<glm::dvec4> premultipliedIntegral(int n) const;
    /// Largest opacity over the whole ramp.
    double maxAlpha() const;
    /// Whether the ramp is one linear piece over [0,1] (no point inside where its slope changes;
    /// constant ramps too): box-filtering it over an interval inside [0,1] gives its value at
    /// the middle, up to the curvature of the premultiplied colour where colour and opacity both
    /// change (FramePlan::profileFilter).
    bool isOnePiece() const;
    bool operator==(const ColorRamp&) const = default;

private:
    std::vector<ColorPoint> points_;
};

/// A scalar point of a 1D influence curve.
struct CurvePoint {
    double pos = 0;
    double value = 0;
    bool operator==(const CurvePoint&) const = default;
};

/// Piecewise-linear scalar function over [0,1], constant beyond the ends; 1 when empty.
class Curve {
public:
    Curve() = default;
    explicit Curve(std::vector<CurvePoint> pts);
    const std::vector<CurvePoint>& points() const { return points_; }
    void setPoints(std::vector<CurvePoint> pts);
    double evaluate(double x) const;
    /// True when the curve is the same value everywhere.
    bool isConstant() const;
    bool operator==(const Curve&) const = default;

private:
    std::vector<CurvePoint> points_;
};

/// One brushed range of directions (degrees). The weight is 1 inside |angle-centre| <= width/2
/// and falls to 0 linearly over `softness` beyond it.
struct AngularRange {
    double centerDeg = param::kDirectionCenter.def;
    double widthDeg = param::kDirectionWidth.def;
    double softnessDeg = param::kDirectionSoftness.def;
    bool operator==(const AngularRange&) const = default;
};

/// Periodic directional influence h_d over the angle of the projected eye-space normal, measured
/// from the image's +y axis towards +x. No ranges means all directions (h_d = 1).
class AngularFunction {
public:
    std::vector<AngularRange> ranges;
    /// h_d(theta), theta in radians, any value (periodic).
    double evaluate(double thetaRad) const;
    /// Mean over a full turn; used where the projected normal vanishes (see FrameSetup.h).
    double mean() const;
    bool isConstant() const { return ranges.empty(); }
    bool operator==(const AngularFunction&) const = default;
};

} // namespace halo
