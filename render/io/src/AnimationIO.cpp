// Animations beyond the plain turntable: halo sweeps, camera keyframes, and the animation file
// (Animation.h). The frames themselves are stills of their scenes (TurntableRender.cpp).
#include "halo/Animation.h"

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"
#include "JsonFields.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace halo {

using namespace sceneio;

bool isSweepParameter(const std::string& p) {
    return p == "opacity" || p == "spread" || p == "focusRadius" || p == "focusPoint";
}

std::string unknownSweepParameter(const std::string& p) {
    return "parameter '" + p + "' is not opacity, spread, focusRadius or focusPoint";
}

namespace {

// What a sweep may take: [lo, hi] for scalars (open below when openLo), what a scene file may
// hold (Parameters.h).
struct SweepRange { double lo, hi; bool openLo; };
SweepRange sweepRange(const std::string& p) {
    const Param& t = p == "opacity"       ? param::kOpacityScale
                     : p == "spread"      ? param::kSpread
                     : p == "focusRadius" ? param::kFocusRadius
                                          : param::kFocusPoint;  // world mm
    return {t.lo, t.hi, t.openLo};
}

std::string sweepName(std::size_t i) { return "sweep " + std::to_string(i + 1); }
std::string keyName(std::size_t i) { return "key " + std::to_string(i + 1); }

} // namespace

void validateAnimation(const Turntable& t, const Scene& scene) {
    validateTurntable(t);
    for (std::size_t i = 0; i < t.sweeps.size(); ++i) {
        const HaloSweep& w = t.sweeps[i];
        if (!isSweepParameter(w.parameter)) throw InputError(sweepName(i) + ": " + unknownSweepParameter(w.parameter));
        if (w.halo < 0 || w.halo >= int(scene.halos.size()))
            throw InputError(sweepName(i) + ": halo " + std::to_string(w.halo + 1) + " does not exist (the scene has " +
                             std::to_string(scene.halos.size()) + ")");
        const SweepRange r = sweepRange(w.parameter);
        const int n = w.parameter == "focusPoint" ? 3 : 1;
        for (const glm::dvec3* v : {&w.from, &w.to})
            for (int c = 0; c < n; ++c) {
                const double x = (*v)[c];
                if (!std::isfinite(x) || x > r.hi || (r.openLo ? !(x > r.lo) : x < r.lo))
                    throw InputError(sweepName(i) + ": " + w.parameter + " " + std::to_string(x) + " is out of range " +
                                     (r.openLo ? "(" : "[") + std::to_string(r.lo) + ", " + std::to_string(r.hi) + "]");
            }
    }
    for (std::size_t i = 0; i < t.keys.size(); ++i) {
        const CameraKey& k = t.keys[i];
        if (k.frame < 0 || k.frame >= t.frames)
            throw InputError(keyName(i) + ": frame " + std::to_string(k.frame) + " is not 0 to " + std::to_string(t.frames - 1));
        if (i > 0 && k.frame <= t.keys[i - 1].frame)
            throw InputError(keyName(i) + ": frame " + std::to_string(k.frame) + " does not come after the previous key's (" +
                             std::to_string(t.keys[i - 1].frame) + ")");
        if (k.view.empty() && k.camera.projection != t.keys[0].camera.projection)
            throw InputError(keyName(i) + ": its projection differs from key 1's (keys interpolate one projection)");
    }
}

void resolveKeyViews(Turntable& t, const Scene& scene, const Volume& volume) {
    for (std::size_t i = 0; i < t.keys.size(); ++i) {
        CameraKey& k = t.keys[i];
        if (k.view.empty()) continue;
        StandardView v;
        if (!parseStandardView(k.view, v))
            throw InputError(keyName(i) + ": '" + k.view + "' is not a standard view (anterior, posterior, left, right, superior, inferior)");
        k.camera = scene.camera;
        k.camera.setStandardView(v, volume.extent(), sceneAxes(scene, volume));
        k.view.clear();
    }
}

Camera keyframeCamera(const std::vector<CameraKey>& keys, double f) {
    if (keys.empty()) throw InputError("keyframe camera: no keys");
    if (f <= keys.front().frame) return keys.front().camera;
    if (f >= keys.back().frame) return keys.back().camera;
    std::size_t b = 1;
    while (keys[b].frame < f) ++b;
    const CameraKey& ka = keys[b - 1];
    const CameraKey& kb = keys[b];
    const double u = (f - ka.frame) / double(kb.frame - ka.frame);
    const Camera& a = ka.camera;
    const Camera& c = kb.camera;
    Camera out = a;
    out.rotation = glm::normalize(glm::slerp(a.rotation, glm::dot(a.rotation, c.rotation) < 0 ? -c.rotation : c.rotation, u));
    out.target = glm::mix(a.target, c.target, u);
    out.distance = a.distance * std::pow(c.distance / a.distance, u);
    out.orthoHeight = a.orthoHeight * std::pow(c.orthoHeight / a.orthoHeight, u);
    out.fovYDeg = a.fovYDeg + (c.fovYDeg - a.fovYDeg) * u;
    return out;
}

Scene turntableFrame(const Scene& scene, const Turntable& t, int i) {
    Scene s = scene;
    if (!t.keys.empty()) {
        s.camera = keyframeCamera(t.keys, double(i));
    } else {
        const double angle = glm::radians(t.degrees * double(i) / double(std::max(1, t.frames)));
        const glm::dquat q = glm::angleAxis(angle, turntableAxis(t, scene));
        s.camera.rotation = glm::normalize(q * scene.camera.rotation);
    }
    const double u = t.frames > 1 ? double(i) / double(t.frames - 1) : 0.0;
    for (const HaloSweep& w : t.sweeps) {
        if (w.halo < 0 || w.halo >= int(s.halos.size())) continue;  // validateAnimation reports it
        HaloParams& h = s.halos[std::size_t(w.halo)];
        const glm::dvec3 v = glm::mix(w.from, w.to, u);
        if (w.parameter == "opacity") h.opacityScale = v.x;
        else if (w.parameter == "spread") h.spread = v.x;
        else if (w.parameter == "focusRadius") h.focus.radius = v.x;
        else if (w.parameter == "focusPoint") { h.focus.point = v; h.focus.enabled = true; }
    }
    return s;
}

std::string turntableJson(const Turntable& t) {
    json a = {{"frames", t.frames}, {"axis", t.axis}, {"degrees", t.degrees}, {"fps", t.fps}};
    if (!t.sweeps.empty()) {
        json sw = json::array();
        for (const HaloSweep& w : t.sweeps) {
            json e = {{"halo", w.halo + 1}, {"parameter", w.parameter}};
            if (w.parameter == "focusPoint") {
                e["from"] = vecJson<3>(w.from);
                e["to"] = vecJson<3>(w.to);
            } else {
                e["from"] = w.from.x;
                e["to"] = w.to.x;
            }
            sw.push_back(e);
        }
        a["sweeps"] = sw;
    }
    if (!t.keys.empty()) {
        json ks = json::array();
        for (const CameraKey& k : t.keys) {
            json e = {{"frame", k.frame}};
            if (k.view.empty()) e["camera"] = writeCamera(k.camera);
            else e["view"] = k.view;
            ks.push_back(e);
        }
        a["keys"] = ks;
    }
    return json{{"format", kAnimationFormat}, {"version", kAnimationVersion}, {"turntable", a}}.dump();
}

Turntable animationFromJson(const std::string& text, const std::string& origin) {
    ReadReport report;
    const Ctx c{origin, &report};
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(origin + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    Turntable t;
    Obj root(doc, "$", c);
    if (root.string("format", "") != kAnimationFormat)
        c.fail("$.format", std::string("expected \"") + kAnimationFormat + "\"");
    const int version = root.integer("version", 0, 1, 1 << 30);
    if (version > kAnimationVersion)
        c.fail("$.version", "version " + std::to_string(version) + " is newer than this program reads (" +
                                std::to_string(kAnimationVersion) + ")");
    static const json kEmpty = json::object();
    Obj a(root.has("turntable") ? root.at("turntable") : kEmpty, "$.turntable", c);
    t.frames = a.integer("frames", t.frames, 1, 100000);
    t.fps = a.integer("fps", t.fps, 1, 240);
    t.degrees = a.number("degrees", t.degrees, -3600, 3600);
    t.axis = a.string("axis", t.axis);
    try {
        validateTurntable(t);
    } catch (const InputError& e) {
        c.fail("$.turntable", e.what());
    }
    if (a.has("sweeps")) {
        const json& arr = arrayAt(a, "sweeps");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            const std::string path = a.sub("sweeps") + "[" + std::to_string(i) + "]";
            Obj o(arr[i], path, c);
            HaloSweep w;
            w.halo = o.integer("halo", 1, 1, kMaxHalos) - 1;
            w.parameter = o.string("parameter", w.parameter);
            if (!isSweepParameter(w.parameter)) c.fail(o.sub("parameter"), unknownSweepParameter(w.parameter));
            const SweepRange r = sweepRange(w.parameter);
            for (const char* k : {"from", "to"}) {
                if (!o.has(k)) c.fail(o.sub(k), "missing");
                glm::dvec3& v = std::string(k) == "from" ? w.from : w.to;
                if (w.parameter == "focusPoint") v = o.checkVec<3>(o.at(k), o.sub(k), r.lo, r.hi);
                else v = glm::dvec3(o.number(k, 0, r.lo, r.hi, r.openLo), 0, 0);
            }
            t.sweeps.push_back(w);
        }
    }
    if (a.has("keys")) {
        const json& arr = arrayAt(a, "keys");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            const std::string path = a.sub("keys") + "[" + std::to_string(i) + "]";
            Obj o(arr[i], path, c);
            CameraKey k;
            if (!o.has("frame")) c.fail(o.sub("frame"), "missing");
            k.frame = o.integer("frame", 0, 0, t.frames - 1);
            if (i > 0 && k.frame <= t.keys.back().frame)
                c.fail(o.sub("frame"), std::to_string(k.frame) + " does not come after the previous key's frame (" +
                                           std::to_string(t.keys.back().frame) + ")");
            const bool hasCam = o.has("camera"), hasView = o.has("view");
            if (hasCam == hasView) c.fail(path, "needs a \"camera\" or a \"view\" (one of them)");
            if (hasView) {
                k.view = o.string("view", "");
                StandardView sv;
                if (!parseStandardView(k.view, sv))
                    c.fail(o.sub("view"), "'" + k.view + "' is not a standard view (anterior, posterior, left, right, superior, inferior)");
            } else {
                Obj cam(o.at("camera"), o.sub("camera"), c);
                ReadReport local;
                readCamera(cam, k.camera, local);
                if (!local.standardView.empty()) c.fail(o.sub("camera.view"), "give the key's \"view\" beside its camera, not in it");
            }
            t.keys.push_back(k);
        }
    }
    return t;
}

Turntable readAnimationFile(const std::string& path) { return animationFromJson(readTextFile(path), path); }

} // namespace halo
