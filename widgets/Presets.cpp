#include "Presets.h"

#include "halo/Scene.h"
#include "halo/Volume.h"

#include <algorithm>

namespace studio {

halo::ColorRamp profilePreset(ProfileShape shape, glm::dvec3 inner, glm::dvec3 outer) {
    using P = halo::ColorPoint;
    switch (shape) {
    case ProfileShape::ColorRamp:
        return halo::ColorRamp({P{0.0, {inner, 0.0}}, P{1.0, {inner, 1.0}}});
    case ProfileShape::SharpBorder:
        // A short ramp at the rim instead of a step, so the border does not alias.
        return halo::ColorRamp({P{0.0, {inner, 0.0}}, P{0.08, {inner, 1.0}}, P{1.0, {inner, 1.0}}});
    case ProfileShape::ColorFade:
        return halo::ColorRamp({P{0.0, {outer, 0.0}}, P{0.35, {outer, 0.7}}, P{1.0, {inner, 1.0}}});
    }
    return {};
}

QStringList ctWindowNames() { return {"Skin", "Bone", "Vessels"}; }

halo::ColorRamp ctWindow(const QString& name, const halo::Volume& v) {
    const double offset = v.minValue() < -100 ? 0.0 : 1000.0;
    auto x = [&](double hu) { return std::clamp(v.normalized(hu + offset), 0.0, 1.0); };
    using P = halo::ColorPoint;
    const glm::dvec3 skin{0.95, 0.72, 0.62}, bone{1.0, 0.97, 0.9}, red{0.85, 0.18, 0.15};
    std::vector<P> pts;
    if (name == "Skin") {
        pts = {{0.0, {0, 0, 0, 0}}, {x(-400), {skin, 0.0}}, {x(-200), {skin, 0.5}},
               {x(100), {skin, 0.6}}, {x(400), {bone, 0.9}}, {x(1000), {bone, 1.0}}, {1.0, {bone, 1.0}}};
    } else if (name == "Bone") {
        pts = {{0.0, {0, 0, 0, 0}}, {x(150), {bone * 0.9, 0.0}}, {x(500), {bone, 0.7}},
               {x(1200), {bone, 1.0}}, {1.0, {1, 1, 1, 1}}};
    } else if (name == "Vessels") {
        pts = {{0.0, {0, 0, 0, 0}}, {x(-300), {skin, 0.0}}, {x(-100), {skin, 0.01}},
               {x(50), {skin, 0.0}}, {x(150), {red, 0.0}}, {x(300), {red, 0.5}},
               {x(500), {bone, 0.5}}, {x(1200), {bone, 1.0}}, {1.0, {1, 1, 1, 1}}};
    } else {
        return halo::defaultTransferFunction(v);
    }
    return halo::ColorRamp(std::move(pts));
}

halo::HaloParams newHalo(const QString& name) {
    halo::HaloParams h;
    h.name = name.toStdString();
    h.linkToTransferFunction = true;
    h.profile = profilePreset(ProfileShape::ColorRamp, {0.05, 0.05, 0.1}, {0.05, 0.05, 0.1});
    return h;
}

halo::ColorRamp curveToRamp(const halo::Curve& c) {
    std::vector<halo::ColorPoint> pts;
    for (const auto& p : c.points()) pts.push_back({p.pos, {1, 1, 1, p.value}});
    return halo::ColorRamp(std::move(pts));
}

halo::Curve rampToCurve(const halo::ColorRamp& r) {
    std::vector<halo::CurvePoint> pts;
    for (const auto& p : r.points()) pts.push_back({p.pos, p.rgba.a});
    return halo::Curve(std::move(pts));
}

} // namespace studio
