// The halos of scenes and presets in JSON (SceneIO.cpp reads the rest): each halo, the settings
// they share, and the colour ramps of their profiles (and of the transfer function). Keys and
// ranges of the parameters come from the table (Parameters.h).
#include "JsonFields.h"

namespace halo::sceneio {

ColorRamp readRamp(Obj& o, const std::string& k, const ColorRamp& def) {
    if (!o.has(k)) return def;
    const json& arr = arrayAt(o, k);
    std::vector<ColorPoint> pts;
    for (std::size_t i = 0; i < arr.size(); ++i) {
        Obj p(arr[i], o.sub(k) + "[" + std::to_string(i) + "]", o.ctx());
        ColorPoint cp;
        if (!p.has("pos")) o.ctx().fail(p.sub("pos"), "missing");
        cp.pos = p.number("pos", 0, 0, 1);
        if (!p.has("rgba")) o.ctx().fail(p.sub("rgba"), "missing");
        cp.rgba = p.vec<4>("rgba", {}, 0, 1);
        pts.push_back(cp);
    }
    return ColorRamp(std::move(pts));
}

json writeRamp(const ColorRamp& r) {
    json a = json::array();
    for (const auto& p : r.points()) a.push_back({{"pos", p.pos}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
    return a;
}

json writeHaloSettings(const HaloSharedSettings& s) {
    return {{"M", s.slicesPerGeneration}, {"generations", s.generations}, {"N", s.spreadingPasses}, {"depthWindow", s.depthWindow},
            {"resolution", s.halfResolution ? "half" : "full"}, {"referenceSize", s.referenceSize}};
}

HaloSharedSettings readHaloSettings(Obj& parent) {
    using namespace param;
    HaloSharedSettings s;
    if (!parent.has("haloSettings")) return s;
    Obj o(parent.at("haloSettings"), parent.sub("haloSettings"), parent.ctx());
    s.slicesPerGeneration = o.integer(kSlicesPerGeneration, s.slicesPerGeneration);
    s.generations = o.integer(kGenerations, s.generations);
    s.spreadingPasses = o.integer(kSpreadingPasses, s.spreadingPasses);
    s.depthWindow = o.number(kDepthWindow, s.depthWindow);
    const std::string res = o.string(kResolution.key, "full");
    if (res != "full" && res != "half") o.ctx().fail(o.sub(kResolution.key), "'" + res + "' is not 'full' or 'half'");
    s.halfResolution = res == "half";
    s.referenceSize = o.integer(kReferenceSize, s.referenceSize);
    return s;
}

namespace {

HaloParams readHalo(const json& j, const std::string& path, const Ctx& c) {
    using namespace param;
    Obj o(j, path, c);
    HaloParams h;
    h.enabled = o.boolean("enabled", h.enabled);
    h.name = o.string("name", h.name);
    const std::string type = o.string("type", "emissive");
    if (type == "emissive") h.type = HaloType::Emissive;
    else if (type == "occlusive") h.type = HaloType::Occlusive;
    else c.fail(o.sub("type"), "'" + type + "' is not 'emissive' or 'occlusive'");
    if (o.has("valueInfluence")) {
        Obj v(o.at("valueInfluence"), o.sub("valueInfluence"), c);
        h.linkToTransferFunction = v.boolean("linkToTransferFunction", false);
        if (v.has("points")) {
            const json& arr = arrayAt(v, "points");
            std::vector<CurvePoint> pts;
            for (std::size_t i = 0; i < arr.size(); ++i) {
                Obj p(arr[i], v.sub("points") + "[" + std::to_string(i) + "]", c);
                if (!p.has("pos") || !p.has("value")) c.fail(p.sub("pos"), "a point needs 'pos' and 'value'");
                pts.push_back({p.number("pos", 0, 0, 1), p.number("value", 0, 0, 1)});
            }
            h.valueInfluence.setPoints(std::move(pts));
        }
    }
    if (o.has("directionalInfluence")) {
        const json& arr = arrayAt(o, "directionalInfluence");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            Obj r(arr[i], o.sub("directionalInfluence") + "[" + std::to_string(i) + "]", c);
            AngularRange a;
            a.centerDeg = r.number(kDirectionCenter, a.centerDeg);
            a.widthDeg = r.number(kDirectionWidth, a.widthDeg);
            a.softnessDeg = r.number(kDirectionSoftness, a.softnessDeg);
            h.directionalInfluence.ranges.push_back(a);
        }
    }
    if (o.has("focus")) {
        Obj f(o.at("focus"), o.sub("focus"), c);
        h.focus.enabled = f.boolean("enabled", true);
        h.focus.point = f.vec<3>(kFocusPoint, h.focus.point);
        h.focus.radius = f.number(kFocusRadius, h.focus.radius);
        h.focus.transition = f.number(kFocusTransition, h.focus.transition);
    }
    h.alpha = o.number(kAlpha, h.alpha);
    h.beta = o.number(kBeta, h.beta);
    if (o.has(kGradientScale.key)) {
        const json& g = o.at(kGradientScale.key);
        if (g.is_string()) {
            if (g.get<std::string>() != "auto") c.fail(o.sub(kGradientScale.key), "expected a number or \"auto\"");
            h.gradientScale = 0;
        } else {
            h.gradientScale = o.checkNumber(g, o.sub(kGradientScale.key), kGradientScale.lo, kGradientScale.hi, true);
        }
    }
    h.spread = o.number(kSpread, h.spread);
    h.profile = readRamp(o, "profile", ColorRamp({{0.0, {0, 0, 0, 0}}, {1.0, {0, 0, 0, 1}}}));
    h.opacityScale = o.number(kOpacityScale, h.opacityScale);
    if (o.has("labelInfluence")) h.labelInfluence = readLabelInfluence(o);
    if (o.has("depthFade")) {
        Obj f(o.at("depthFade"), o.sub("depthFade"), c);
        DepthFade& d = h.depthFade;
        d.enabled = f.boolean("enabled", true);
        d.nearDepth = f.number(kFadeNear, d.nearDepth);
        d.farDepth = f.number(kFadeFar, d.farDepth);
        if (d.farDepth < d.nearDepth)
            c.fail(f.sub("far"), "the far depth " + std::to_string(d.farDepth) + " lies in front of the near depth " +
                                     std::to_string(d.nearDepth));
        d.farStrength = f.number(kFadeFarStrength, d.farStrength);
        d.farColor = f.vec<3>("farColor", d.farColor, 0, 1);
        d.colorAmount = f.number(kFadeColorAmount, d.colorAmount);
    }
    return h;
}

} // namespace

json writeHalo(const HaloParams& h) {
    json j;
    j["name"] = h.name;
    j["enabled"] = h.enabled;
    j["type"] = h.type == HaloType::Emissive ? "emissive" : "occlusive";
    json v;
    v["linkToTransferFunction"] = h.linkToTransferFunction;
    json pts = json::array();
    for (const auto& p : h.valueInfluence.points()) pts.push_back({{"pos", p.pos}, {"value", p.value}});
    v["points"] = pts;
    j["valueInfluence"] = v;
    json dir = json::array();
    for (const auto& r : h.directionalInfluence.ranges)
        dir.push_back({{"center", r.centerDeg}, {"width", r.widthDeg}, {"softness", r.softnessDeg}});
    j["directionalInfluence"] = dir;
    j["focus"] = {{"enabled", h.focus.enabled}, {"point", vecJson<3>(h.focus.point)},
                  {"radius", h.focus.radius}, {"transition", h.focus.transition}};
    j["alpha"] = h.alpha;
    j["beta"] = h.beta;
    if (h.gradientScale > 0) j["gradientScale"] = h.gradientScale;
    else j["gradientScale"] = "auto";
    j["spread"] = h.spread;
    j["profile"] = writeRamp(h.profile);
    j["opacityScale"] = h.opacityScale;
    if (h.labelInfluence.enabled || !h.labelInfluence.labels.empty()) j["labelInfluence"] = writeLabelInfluence(h.labelInfluence);
    if (h.depthFade != DepthFade{}) {
        const DepthFade& d = h.depthFade;
        j["depthFade"] = {{"enabled", d.enabled}, {"near", d.nearDepth}, {"far", d.farDepth}, {"farStrength", d.farStrength},
                          {"farColor", vecJson<3>(d.farColor)}, {"colorAmount", d.colorAmount}};
    }
    return j;
}

std::vector<HaloParams> readHalos(Obj& o) {
    std::vector<HaloParams> out;
    if (!o.has("halos")) return out;
    const json& arr = arrayAt(o, "halos");
    if (arr.size() > std::size_t(kMaxHalos))
        o.ctx().fail(o.sub("halos"), std::to_string(arr.size()) + " halos; at most " + std::to_string(kMaxHalos));
    for (std::size_t i = 0; i < arr.size(); ++i)
        out.push_back(readHalo(arr[i], o.sub("halos") + "[" + std::to_string(i) + "]", o.ctx()));
    return out;
}

} // namespace halo::sceneio
