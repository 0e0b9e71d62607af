// Slicer's and ParaView's transfer functions onto ours and back (TransferFunctionIO.h); the
// readers are in TransferFunctionRead.cpp.
#include "halo/TransferFunctionIO.h"

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

namespace halo {

namespace {

using nlohmann::json;

// A piecewise-linear curve in data units, constant beyond its ends (as VTK's functions are with
// clamping on, Slicer's and ParaView's default).
template <class P, class F> auto evalAt(const std::vector<P>& pts, double x, F value) {
    if (x <= pts.front().x) return value(pts.front());
    if (x >= pts.back().x) return value(pts.back());
    auto hi = std::upper_bound(pts.begin(), pts.end(), x, [](double v, const P& p) { return v < p.x; });
    auto lo = hi - 1;
    const double t = (x - lo->x) / (hi->x - lo->x);
    return value(*lo) * (1 - t) + value(*hi) * t;
}

// A curve's values at x: one, interpolated, where no point lies at x; else those of the points at
// x, in order. Several are a step (our ramp holds one as points at one position, and an export
// writes them as points at one x), or points stacked where a window/level drag pushed them.
template <class P, class F> auto valuesAt(const std::vector<P>& pts, double x, F value) {
    const auto first = std::lower_bound(pts.begin(), pts.end(), x, [](const P& p, double v) { return p.x < v; });
    const auto last = std::upper_bound(first, pts.end(), x, [](double v, const P& p) { return v < p.x; });
    std::vector<decltype(value(pts.front()))> out;
    for (auto it = first; it != last; ++it) out.push_back(value(*it));
    if (out.empty()) out.push_back(evalAt(pts, x, value));
    return out;
}

std::string fmtRange(double lo, double hi) {
    std::ostringstream s;
    s << "[" << lo << ", " << hi << "]";
    return s.str();
}

} // namespace

const TransferFunctionPreset& pickTransferFunction(const std::vector<TransferFunctionPreset>& presets,
                                                   const std::string& name, const std::string& origin) {
    std::string names;
    for (const auto& p : presets) {
        if (!name.empty() && p.name == name) return p;
        names += (names.empty() ? "" : ", ") + ("'" + p.name + "'");
    }
    if (name.empty() && presets.size() == 1) return presets.front();
    if (name.empty()) throw InputError(origin + ": holds " + std::to_string(presets.size()) + " presets; name one (" + names + ")");
    throw InputError(origin + ": no preset '" + name + "' (it holds " + names + ")");
}

ColorRamp rampFromPreset(const TransferFunctionPreset& p, double lo, double hi, std::vector<std::string>* notes) {
    if (p.opacity.empty() || p.color.empty()) throw InputError("transfer function '" + p.name + "' has no points");
    const double span = hi > lo ? hi - lo : 1e-9;
    std::vector<double> xs;
    for (const auto& o : p.opacity) xs.push_back(o.x);
    for (const auto& c : p.color) xs.push_back(c.x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    // Cut at the range's ends: the curves' values there stand for what lies beyond (our ramp is
    // constant beyond its first and last point, over values the volume does not hold).
    const auto outside = std::count_if(xs.begin(), xs.end(), [&](double x) { return x < lo || x > hi; });
    if (outside > 0) {
        const bool below = xs.front() < lo, above = xs.back() > hi;
        xs.erase(std::remove_if(xs.begin(), xs.end(), [&](double x) { return x < lo || x > hi; }), xs.end());
        if (below) xs.insert(xs.begin(), lo);
        if (above) xs.push_back(hi);
        if (notes)
            notes->push_back("'" + p.name + "': " + std::to_string(outside) + " points lie outside the volume's range " +
                             fmtRange(lo, hi) + ": cut off at its ends");
    }
    std::vector<ColorPoint> pts;
    for (double x : xs) {
        // Points at one x stay points at one position, as many as the curve with more holds there
        // (evaluating once kept a step's right side only, and the ramp then rose to it from the
        // point before); the other curve's last value there fills in.
        const auto a = valuesAt(p.opacity, x, [](const DataOpacityPoint& o) { return o.opacity; });
        const auto c = valuesAt(p.color, x, [](const DataColorPoint& c) { return c.rgb; });
        const double pos = std::clamp((x - lo) / span, 0.0, 1.0);
        for (std::size_t i = 0; i < std::max(a.size(), c.size()); ++i)
            pts.push_back({pos, glm::dvec4(c[std::min(i, c.size() - 1)], a[std::min(i, a.size() - 1)])});
    }
    return ColorRamp(std::move(pts));
}

void applyTransferFunction(const TransferFunctionPreset& p, const Volume& v, Scene& scene, std::vector<std::string>* notes,
                           const std::string& file) {
    scene.transferFunction = rampFromPreset(p, v.minValue(), v.maxValue(), notes);
    if (p.shade) scene.render.shading = *p.shade;
    if (p.lighting) scene.render.lighting = *p.lighting;
    // The file's name only: the record names it in messages, and a path would not resolve on
    // another machine the scene goes to.
    scene.transferFunctionImport = {p.name.empty() ? "imported" : p.name, std::filesystem::path(file).filename().string(), p.shade};
    if (notes) {
        for (const auto& n : p.notes) notes->push_back("'" + p.name + "': " + n);
        // Slicer's CT presets are in HU; on a scan that does not hold them (no air near -1000)
        // they land elsewhere.
        if (p.name.rfind("CT", 0) == 0 && !holdsHounsfieldUnits(v) && v.minValue() > -500)
            notes->push_back("'" + p.name + "' is a CT preset in Hounsfield units, and this volume does not hold them (range " +
                             fmtRange(v.minValue(), v.maxValue()) + ")");
    }
}

ColorRamp windowLevel(const ColorRamp& r, double levelShift, double widthFactor) {
    const auto& pts = r.points();
    if (pts.empty()) return r;
    const double mid = 0.5 * (pts.front().pos + pts.back().pos);
    std::vector<ColorPoint> out = pts;
    for (auto& p : out) p.pos = std::clamp(mid + levelShift + (p.pos - mid) * widthFactor, 0.0, 1.0);
    return ColorRamp(std::move(out));
}

TransferFunctionPreset presetFromScene(const Scene& scene, double lo, double hi, const std::string& name) {
    TransferFunctionPreset p;
    p.name = name;
    for (const auto& c : scene.transferFunction.points()) {
        const double x = lo + c.pos * (hi - lo);
        p.opacity.push_back({x, c.rgba.a});
        p.color.push_back({x, glm::dvec3(c.rgba)});
    }
    if (p.opacity.empty()) {  // an empty ramp is transparent black
        p.opacity = {{lo, 0.0}};
        p.color = {{lo, {0, 0, 0}}};
    }
    p.shade = scene.render.shading;
    p.lighting = scene.render.lighting;
    return p;
}

std::string writeSlicerVpJson(const TransferFunctionPreset& p) {
    json op = json::array(), col = json::array();
    for (const auto& o : p.opacity) op.push_back({{"x", o.x}, {"y", o.opacity}, {"midpoint", 0.5}, {"sharpness", 0.0}});
    for (const auto& c : p.color)
        col.push_back({{"x", c.x}, {"color", {c.rgb.r, c.rgb.g, c.rgb.b}}, {"midpoint", 0.5}, {"sharpness", 0.0}});
    const Lighting l = p.lighting.value_or(Lighting{});
    const double lo = std::min(p.opacity.front().x, p.color.front().x), hi = std::max(p.opacity.back().x, p.color.back().x);
    json comp = {{"componentWeight", 1.0},
                 {"shade", p.shade.value_or(true)},
                 {"lighting", {{"ambient", l.ambient}, {"diffuse", l.diffuse}, {"specular", l.specular}, {"specularPower", l.shininess}}},
                 {"disableGradientOpacity", true},
                 {"scalarOpacityUnitDistance", 1.0},
                 {"scalarOpacity", {{"type", "piecewiseFunction"}, {"points", op}}},
                 {"rgbTransferFunction", {{"type", "colorTransferFunction"}, {"points", col}}}};
    json vp = {{"name", p.name},
               {"effectiveRange", {lo, hi}},
               {"isoSurfaceValues", json::array()},
               {"independentComponents", true},
               {"interpolationType", "linear"},
               {"useClippedVoxelIntensity", false},
               {"clippedVoxelIntensity", -1e10},
               {"components", json::array({comp})}};
    json doc = {{"@schema", "https://raw.githubusercontent.com/slicer/slicer/main/Modules/Loadable/VolumeRendering/Resources/Schema/volume-property-schema-v1.0.0.json#"},
                {"volumeProperties", json::array({vp})}};
    return doc.dump(2) + "\n";
}

std::string writeParaViewJson(const TransferFunctionPreset& p) {
    json rgb = json::array(), pts = json::array();
    for (const auto& c : p.color) for (double v : {c.x, c.rgb.r, c.rgb.g, c.rgb.b}) rgb.push_back(v);
    for (const auto& o : p.opacity) for (double v : {o.x, o.opacity, 0.5, 0.0}) pts.push_back(v);
    json m = {{"Name", p.name}, {"Creator", "Halo Studio"}, {"ColorSpace", "RGB"}, {"RGBPoints", rgb}, {"Points", pts}};
    return json::array({m}).dump(2) + "\n";
}

void writeTransferFunctionFile(const std::string& path, const TransferFunctionPreset& p) {
    const auto f = transferFunctionFormatOf(path);
    std::string text;
    if (f == TransferFunctionFormat::SlicerVpJson) text = writeSlicerVpJson(p);
    else if (f == TransferFunctionFormat::ParaViewJson) text = writeParaViewJson(p);
    else throw InputError(path + ": transfer functions are written as .vp.json (Slicer 5) or .json (ParaView)");
    writeFileAtomic(path, text);  // a failed write leaves the file that was there
}

} // namespace halo
