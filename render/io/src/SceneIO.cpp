// Versioned JSON for scenes and halo presets. The reader walks the document with its JSON path,
// checks type and range of every value, reports unknown keys, and builds a fresh Scene that is
// only returned when all of it validated.
#include "halo/SceneIO.h"

#include "halo/Error.h"
#include "JsonFields.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

namespace halo::detail {
const std::map<std::string, std::string>& embeddedPresets();
const std::map<std::string, std::string>& embeddedScenes();
}

namespace halo {

namespace fs = std::filesystem;
using nlohmann::json;

using namespace sceneio;

namespace sceneio {

void readCamera(Obj& o, Camera& cam, ReadReport& local) {
    const Ctx& c = o.ctx();
    const std::string proj = o.string("projection", "orthographic");
    if (proj == "orthographic") cam.projection = Projection::Orthographic;
    else if (proj == "perspective") cam.projection = Projection::Perspective;
    else c.fail(o.sub("projection"), "'" + proj + "' is not 'orthographic' or 'perspective'");
    if (o.has("view")) {
        const std::string vn = o.string("view", "");
        StandardView sv;
        if (!parseStandardView(vn, sv)) c.fail(o.sub("view"), "'" + vn + "' is not a standard view (anterior, posterior, left, right, superior, inferior)");
        local.standardView = vn;
    }
    cam.target = o.vec<3>("target", cam.target, -1e6, 1e6);
    if (o.has("rotation")) {
        const glm::dvec4 q = o.checkVec<4>(o.at("rotation"), o.sub("rotation"), -1e6, 1e6);
        const double len = glm::length(q);
        if (!(len > 1e-9)) c.fail(o.sub("rotation"), "a zero quaternion is not a rotation");
        // A unit quaternion (every one the studio writes) is kept as written: dividing by a
        // length one rounding off 1 moved the camera by an ulp on every save and reload.
        const double k = std::fabs(len - 1) < 1e-12 ? 1.0 : len;
        cam.rotation = glm::dquat(q.x / k, q.y / k, q.z / k, q.w / k);
        local.hasRotation = true;
    }
    cam.distance = o.number("distance", cam.distance, 0, 1e7, true);
    cam.fovYDeg = o.number("fovY", cam.fovYDeg, 0.1, 170);
    cam.orthoHeight = o.number("orthoHeight", cam.orthoHeight, 0, 1e7, true);
    local.hasCameraSize = o.has("distance") || o.has("orthoHeight");
}

json writeCamera(const Camera& c) {
    return {{"projection", c.projection == Projection::Perspective ? "perspective" : "orthographic"},
            {"target", vecJson<3>(c.target)},
            {"rotation", {c.rotation.w, c.rotation.x, c.rotation.y, c.rotation.z}},
            {"distance", c.distance},
            {"fovY", c.fovYDeg},
            {"orthoHeight", c.orthoHeight}};
}

} // namespace sceneio

namespace {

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


// legacyReferenceSize: what an older file without "referenceSize" meant (its widths were in
// frame pixels, so at its saved output size; a preset of version 1: the default size).
HaloSharedSettings readHaloSettings(Obj& parent, int legacyReferenceSize) {
    HaloSharedSettings s;
    s.referenceSize = legacyReferenceSize;
    if (!parent.has("haloSettings")) return s;
    Obj o(parent.at("haloSettings"), parent.sub("haloSettings"), parent.ctx());
    s.slicesPerGeneration = o.integer("M", s.slicesPerGeneration, 1, 100000);
    s.spreadingPasses = o.integer("N", s.spreadingPasses, 0, 12);
    s.depthWindow = o.number("depthWindow", s.depthWindow, 0, 1000);
    const std::string res = o.string("resolution", "full");
    if (res != "full" && res != "half") o.ctx().fail(o.sub("resolution"), "'" + res + "' is not 'full' or 'half'");
    s.halfResolution = res == "half";
    s.referenceSize = o.integer("referenceSize", s.referenceSize, 0, 65536);
    return s;
}

// The exponent on the gradient magnitude of a halo without "alpha" in files before scene version
// 12 (preset version 6), the default then.
constexpr double kAlphaBeforeVersion12 = 0.125;

HaloParams readHalo(const json& j, const std::string& path, const Ctx& c, bool alphaOne) {
    Obj o(j, path, c);
    HaloParams h;
    if (!alphaOne) h.alpha = kAlphaBeforeVersion12;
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
            a.centerDeg = r.number("center", 0, -720, 720);
            a.widthDeg = r.number("width", a.widthDeg, 0, 360);
            a.softnessDeg = r.number("softness", a.softnessDeg, 0, 360);
            h.directionalInfluence.ranges.push_back(a);
        }
    }
    if (o.has("focus")) {
        Obj f(o.at("focus"), o.sub("focus"), c);
        h.focus.enabled = f.boolean("enabled", true);
        h.focus.point = f.vec<3>("point", h.focus.point, -1e6, 1e6);
        h.focus.radius = f.number("radius", h.focus.radius, 0, 1e6);
        h.focus.transition = f.number("transition", h.focus.transition, 0, 1e6);
    }
    h.alpha = o.number("alpha", h.alpha, 0, 1e4);
    h.beta = o.number("beta", h.beta, 0, 1e4);
    if (o.has("gradientScale")) {
        const json& g = o.at("gradientScale");
        if (g.is_string()) {
            if (g.get<std::string>() != "auto") c.fail(o.sub("gradientScale"), "expected a number or \"auto\"");
            h.gradientScale = 0;
        } else {
            h.gradientScale = o.checkNumber(g, o.sub("gradientScale"), 0, 1e6, true);
        }
    }
    h.spread = o.number("spread", h.spread, 0, 1);
    h.profile = readRamp(o, "profile", ColorRamp({{0.0, {0, 0, 0, 0}}, {1.0, {0, 0, 0, 1}}}));
    h.opacityScale = o.number("opacityScale", h.opacityScale, 0, 100);
    if (o.has("labelInfluence")) h.labelInfluence = readLabelInfluence(o);
    if (o.has("depthFade")) {  // scene version 6, preset version 4
        Obj f(o.at("depthFade"), o.sub("depthFade"), c);
        DepthFade& d = h.depthFade;
        d.enabled = f.boolean("enabled", true);
        d.nearDepth = f.number("near", d.nearDepth, 0, 1);
        d.farDepth = f.number("far", d.farDepth, 0, 1);
        if (d.farDepth < d.nearDepth)
            c.fail(f.sub("far"), "the far depth " + std::to_string(d.farDepth) + " lies in front of the near depth " +
                                     std::to_string(d.nearDepth));
        d.farStrength = f.number("farStrength", d.farStrength, 0, 1);
        d.farColor = f.vec<3>("farColor", d.farColor, 0, 1);
        d.colorAmount = f.number("colorAmount", d.colorAmount, 0, 1);
    }
    return h;
}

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

// Files before scene version 7 (preset version 5) were written with at most four halos.
constexpr int kMaxHalosBeforeGroups = 4;

std::vector<HaloParams> readHalos(Obj& o, bool groups, bool alphaOne) {
    std::vector<HaloParams> out;
    if (!o.has("halos")) return out;
    const json& arr = arrayAt(o, "halos");
    const int most = groups ? kMaxHalos : kMaxHalosBeforeGroups;
    if (arr.size() > std::size_t(most))
        o.ctx().fail(o.sub("halos"), std::to_string(arr.size()) + " halos; at most " + std::to_string(most) +
                                         (groups ? "" : " in a file of this version"));
    for (std::size_t i = 0; i < arr.size(); ++i)
        out.push_back(readHalo(arr[i], o.sub("halos") + "[" + std::to_string(i) + "]", o.ctx(), alphaOne));
    return out;
}

json parse(const std::string& text, const std::string& origin) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(origin + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

void checkFormat(Obj& root, const char* format, int maxVersion, int& version) {
    const Ctx& c = root.ctx();
    if (!root.has("format")) c.fail("$.format", "missing; expected \"" + std::string(format) + "\"");
    const std::string f = root.string("format", "");
    if (f != format) c.fail("$.format", "\"" + f + "\" is not \"" + std::string(format) + "\"");
    if (!root.has("version")) c.fail("$.version", "missing");
    version = root.integer("version", 0, 1, 1 << 30);
    if (version > maxVersion)
        c.fail("$.version", "version " + std::to_string(version) + " is newer than this program reads (" +
                                std::to_string(maxVersion) + "); update Halo Studio");
}

} // namespace

Scene sceneFromJson(const std::string& text, const std::string& origin, const std::string& baseDir,
                    ReadReport* report) {
    ReadReport local;
    Ctx c{origin, &local};
    const json doc = parse(text, origin);
    Scene s;
    {
        Obj root(doc, "$", c);
        int version = 0;
        checkFormat(root, kSceneFormat, kSceneVersion, version);
        if (root.has("volume")) {
            Obj v(root.at("volume"), "$.volume", c);
            const bool hasPath = v.has("path"), hasBuiltin = v.has("builtin");
            if (hasPath && hasBuiltin) c.fail("$.volume", "give either \"path\" or \"builtin\", not both");
            if (hasPath) {
                s.volume.builtin.clear();
                s.volume.path = v.string("path", "");
                if (s.volume.path.empty()) c.fail("$.volume.path", "empty");
                s.volume.path = pathFromFile(s.volume.path, baseDir);
                s.volume.series = v.string("series", "");  // version 5
                s.volume.downsample = v.integer("downsample", 1, 1, kMaxSceneDownsample);  // version 14
            } else {
                s.volume.builtin = v.string("builtin", "demo");
                if (s.volume.builtin != "demo") c.fail("$.volume.builtin", "\"" + s.volume.builtin + "\" is not a built-in volume (only \"demo\")");
                s.volume.demoSize = v.integer("size", s.volume.demoSize, 8, 1024);
            }
            if (v.has("colorScalar")) {  // version 8
                const std::string cs = v.string("colorScalar", "luminance");
                if (!parseColorScalar(cs, s.volume.colorScalar))
                    c.fail("$.volume.colorScalar", "\"" + cs + "\" is not one of \"luminance\", \"red\", \"green\", \"blue\"");
            }
            if (v.has("orientation")) {
                s.volume.orientation = v.string("orientation", "");
                glm::dmat3 m;
                if (!s.volume.orientation.empty() && !parseOrientation(s.volume.orientation, m))
                    c.fail("$.volume.orientation", "\"" + s.volume.orientation +
                                                       "\" is not an orientation code (three letters naming where i, j, k point, one of L/R, P/A, S/I each, e.g. \"LPI\")");
            }
        }
        if (root.has("transferFunction")) {
            Obj t(root.at("transferFunction"), "$.transferFunction", c);
            s.transferFunction = readRamp(t, "points", {});
            if (s.transferFunction.points().empty()) c.fail("$.transferFunction.points", "needs at least one point");
            local.hasTransferFunction = true;
        }
        if (root.has("camera")) {
            Obj o(root.at("camera"), "$.camera", c);
            local.hasCamera = true;
            readCamera(o, s.camera, local);
        }
        // Before version 11 a figure had no surface sub-samples unless its file says so.
        if (version < 11) s.render.surfaceSubsamples = 1;
        // Before version 15 every figure was trilinear: an older file exports as it did.
        if (version < 15) s.render.reconstruction = Reconstruction::Linear;
        if (root.has("render")) {
            Obj r(root.at("render"), "$.render", c);
            s.render.sampleDistance = r.number("sampleDistance", s.render.sampleDistance, 0.01, 16);
            s.render.shading = r.boolean("shading", s.render.shading);
            if (r.has("lighting")) {
                Obj l(r.at("lighting"), "$.render.lighting", c);
                s.render.lighting.ambient = l.number("ambient", s.render.lighting.ambient, 0, 10);
                s.render.lighting.diffuse = l.number("diffuse", s.render.lighting.diffuse, 0, 10);
                s.render.lighting.specular = l.number("specular", s.render.lighting.specular, 0, 10);
                s.render.lighting.shininess = l.number("shininess", s.render.lighting.shininess, 0, 1e4);
            }
            s.render.background = r.vec<4>("background", s.render.background, 0, 1);
            s.render.transparentBackground = r.boolean("transparentBackground", s.render.transparentBackground);
            s.render.earlyTermination = r.number("earlyTermination", s.render.earlyTermination, 0.5, 1);
            s.render.precomputedGradients = r.boolean("precomputedGradients", s.render.precomputedGradients);
            s.render.seedSubsteps = r.integer("seedSubsteps", s.render.seedSubsteps, 1, kMaxSeedSubsteps);
            if (version < 9 && s.render.seedSubsteps == 3) s.render.seedSubsteps = 1;  // see kSceneVersion
            s.render.seedCrossings = r.boolean("seedCrossings", s.render.seedCrossings);  // version 9
            s.render.surfaceSubsamples = r.integer("surfaceSubsamples", s.render.surfaceSubsamples, 1, kMaxSurfaceSubsamples);  // version 10; 4 from 11
            s.render.profileFilter = r.boolean("profileFilter", s.render.profileFilter);
            s.render.volumeColors = r.boolean("volumeColors", s.render.volumeColors);  // version 8
            if (r.has("reconstruction")) {  // version 15
                const std::string rec = r.string("reconstruction", "auto");
                if (!parseReconstruction(rec, s.render.reconstruction))
                    c.fail("$.render.reconstruction", "expected \"auto\", \"linear\" or \"cubic-slices\", found \"" + rec + "\"");
            }
            if (r.has("gradientSmoothing")) {  // version 5; older files: automatic
                const json& g = r.at("gradientSmoothing");
                if (g.is_string()) {
                    if (g.get<std::string>() != "auto")
                        c.fail("$.render.gradientSmoothing", "expected \"auto\" or a sigma in mm, found \"" + g.get<std::string>() + "\"");
                    s.render.gradientSmoothing = kAutoGradientSmoothing;
                } else {
                    s.render.gradientSmoothing = r.checkNumber(g, "$.render.gradientSmoothing", 0, kMaxGradientSmoothing);
                }
            }
        }
        if (root.has("clipping")) {
            Obj cl(root.at("clipping"), "$.clipping", c);
            if (cl.has("crop")) {
                Obj cr(cl.at("crop"), "$.clipping.crop", c);
                s.clipping.cropLo = cr.vec<3>("lo", s.clipping.cropLo, 0, 1);
                s.clipping.cropHi = cr.vec<3>("hi", s.clipping.cropHi, 0, 1);
                for (int a = 0; a < 3; ++a)
                    if (!(s.clipping.cropLo[a] < s.clipping.cropHi[a]))
                        c.fail("$.clipping.crop", "lo must be below hi on every axis (axis " + std::to_string(a) + ": " +
                                                      std::to_string(s.clipping.cropLo[a]) + " >= " + std::to_string(s.clipping.cropHi[a]) + ")");
            }
            if (cl.has("planes")) {
                const json& arr = arrayAt(cl, "planes");
                if (arr.size() > std::size_t(kMaxClipPlanes))
                    c.fail("$.clipping.planes", std::to_string(arr.size()) + " planes; at most " + std::to_string(kMaxClipPlanes));
                for (std::size_t i = 0; i < arr.size(); ++i) {
                    const std::string path = "$.clipping.planes[" + std::to_string(i) + "]";
                    Obj po(arr[i], path, c);
                    ClipPlane pl;
                    pl.point = po.vec<3>("point", pl.point, -1e6, 1e6);
                    if (!po.has("normal")) c.fail(path + ".normal", "missing");
                    pl.normal = po.vec<3>("normal", pl.normal, -1e6, 1e6);
                    if (!(glm::length(pl.normal) > 1e-9)) c.fail(path + ".normal", "must not be zero");
                    // A unit normal (the studio writes only those) is kept as written, so a cut
                    // reloads exactly; normalising it again moved it by an ulp (issue 41, seed 4).
                    if (!(std::fabs(glm::length(pl.normal) - 1) < 1e-12)) pl.normal = glm::normalize(pl.normal);
                    pl.enabled = po.boolean("enabled", true);
                    s.clipping.planes.push_back(pl);
                }
            }
            s.clipping.cutFaceHalos = cl.boolean("cutFaceHalos", s.clipping.cutFaceHalos);
        }
        if (root.has("output")) {
            Obj o(root.at("output"), "$.output", c);
            s.width = o.integer("width", s.width, 1, 16384);
            s.height = o.integer("height", s.height, 1, 16384);
        }
        if (version >= 2) {
            // Version 2 put halo widths in frame pixels unless it said otherwise: at the saved
            // output size the look is the same, and other sizes now scale it (version 3).
            s.haloSettings = readHaloSettings(root, version >= 3 ? kDefaultReferenceSize : std::min(s.width, s.height));
            s.halos = readHalos(root, version >= 7, version >= 12);
        }
        readLabelSettings(root, s.labels, baseDir, true);  // version 4; older files have none
        readAnnotations(root, s.annotations);               // version 13
        // Version 1 has no halos: any "halos" key is reported as unknown by Obj.
    }
    if (report) *report = local;
    return s;
}

Scene readSceneFile(const std::string& path, ReadReport* report) {
    const std::string text = readTextFile(path);
    const std::string base = fs::absolute(fs::path(path)).parent_path().string();
    return sceneFromJson(text, path, base, report);
}

std::string sceneToJson(const Scene& s, const std::string& baseDir) {
    json j;
    j["format"] = kSceneFormat;
    j["version"] = kSceneVersion;
    if (!s.volume.path.empty()) {
        j["volume"] = {{"path", pathForFile(s.volume.path, baseDir)}};
        if (!s.volume.series.empty()) j["volume"]["series"] = s.volume.series;
        j["volume"]["downsample"] = s.volume.downsample;
    } else {
        j["volume"] = {{"builtin", s.volume.builtin.empty() ? "demo" : s.volume.builtin}, {"size", s.volume.demoSize}};
    }
    if (!s.volume.orientation.empty()) j["volume"]["orientation"] = s.volume.orientation;
    if (s.volume.colorScalar != ColorScalar::Luminance) j["volume"]["colorScalar"] = colorScalarName(s.volume.colorScalar);
    if (!s.transferFunction.points().empty())
        j["transferFunction"] = {{"points", writeRamp(s.transferFunction)}};
    j["camera"] = writeCamera(s.camera);
    const RenderSettings& r = s.render;
    j["render"] = {{"sampleDistance", r.sampleDistance},
                   {"shading", r.shading},
                   {"lighting", {{"ambient", r.lighting.ambient}, {"diffuse", r.lighting.diffuse},
                                 {"specular", r.lighting.specular}, {"shininess", r.lighting.shininess}}},
                   {"background", vecJson<4>(r.background)},
                   {"transparentBackground", r.transparentBackground},
                   {"earlyTermination", r.earlyTermination},
                   {"precomputedGradients", r.precomputedGradients},
                   {"seedSubsteps", r.seedSubsteps},
                   {"seedCrossings", r.seedCrossings},
                   {"surfaceSubsamples", r.surfaceSubsamples},
                   {"profileFilter", r.profileFilter},
                   {"volumeColors", r.volumeColors},
                   {"reconstruction", reconstructionName(r.reconstruction)},
                   {"gradientSmoothing", r.gradientSmoothing < 0 ? json("auto") : json(r.gradientSmoothing)}};
    if (s.clipping.cropped() || !s.clipping.planes.empty() || s.clipping.cutFaceHalos) {
        json cl = json::object();
        if (s.clipping.cutFaceHalos) cl["cutFaceHalos"] = true;
        if (s.clipping.cropped()) cl["crop"] = {{"lo", vecJson<3>(s.clipping.cropLo)}, {"hi", vecJson<3>(s.clipping.cropHi)}};
        if (!s.clipping.planes.empty()) {
            json arr = json::array();
            for (const auto& p : s.clipping.planes)
                arr.push_back({{"point", vecJson<3>(p.point)}, {"normal", vecJson<3>(p.normal)}, {"enabled", p.enabled}});
            cl["planes"] = arr;
        }
        j["clipping"] = cl;
    }
    j["output"] = {{"width", s.width}, {"height", s.height}};
    j["haloSettings"] = {{"M", s.haloSettings.slicesPerGeneration}, {"N", s.haloSettings.spreadingPasses},
                         {"depthWindow", s.haloSettings.depthWindow},
                         {"resolution", s.haloSettings.halfResolution ? "half" : "full"},
                         {"referenceSize", s.haloSettings.referenceSize}};
    json halos = json::array();
    for (const auto& h : s.halos) halos.push_back(writeHalo(h));
    j["halos"] = halos;
    if (s.labels.any() || !s.labels.styles.empty() || s.labels.tint > 0)
        j["labels"] = writeLabelSettings(s.labels, baseDir, true);
    if (s.annotations.any() || s.annotations.scaleBarCorner != FigureCorner::Auto)
        j["annotations"] = writeAnnotations(s.annotations);
    return j.dump(2) + "\n";
}

void writeSceneFile(const std::string& path, const Scene& s) {
    writeFileAtomic(path, sceneToJson(s, fs::absolute(fs::path(path)).parent_path().string()));
}

HaloPreset presetFromJson(const std::string& text, const std::string& origin, ReadReport* report) {
    ReadReport local;
    Ctx c{origin, &local};
    const json doc = parse(text, origin);
    HaloPreset p;
    {
        Obj root(doc, "$", c);
        int version = 0;
        checkFormat(root, kPresetFormat, kPresetVersion, version);
        p.name = root.string("name", "");
        p.description = root.string("description", "");
        p.settings = readHaloSettings(root, kDefaultReferenceSize);  // version 1: made at the default size
        p.halos = readHalos(root, version >= 5, version >= 6);
        if (p.halos.empty()) c.fail("$.halos", "a preset needs at least one halo");
        if (root.has("render")) {
            Obj r(root.at("render"), "$.render", c);
            if (r.has("shading")) { p.hasShading = true; p.shading = r.boolean("shading", true); }
        }
        if (root.has("labels")) {
            p.hasLabelStyles = true;
            readLabelSettings(root, p.labelStyles, "", false);
        }
    }
    if (report) *report = local;
    return p;
}

HaloPreset readPresetFile(const std::string& path, ReadReport* report) {
    return presetFromJson(readTextFile(path), path, report);
}

HaloPreset loadPreset(const std::string& nameOrFile) {
    const bool isFile = nameOrFile.find('/') != std::string::npos || nameOrFile.ends_with(".json");
    return isFile ? readPresetFile(nameOrFile) : builtinPreset(nameOrFile);
}

bool isPresetFile(const std::string& path) {
    try {
        return readTextFile(path, 1 << 20).find(kPresetFormat) != std::string::npos;
    } catch (const Error&) {
        return false;
    }
}

std::string presetToJson(const HaloPreset& p) {
    json j;
    j["format"] = kPresetFormat;
    j["version"] = kPresetVersion;
    j["name"] = p.name;
    j["description"] = p.description;
    j["haloSettings"] = {{"M", p.settings.slicesPerGeneration}, {"N", p.settings.spreadingPasses},
                         {"depthWindow", p.settings.depthWindow},
                         {"resolution", p.settings.halfResolution ? "half" : "full"},
                         {"referenceSize", p.settings.referenceSize}};
    json halos = json::array();
    for (const auto& h : p.halos) halos.push_back(writeHalo(h));
    j["halos"] = halos;
    if (p.hasShading) j["render"] = {{"shading", p.shading}};
    if (p.hasLabelStyles) j["labels"] = writeLabelSettings(p.labelStyles, "", false);
    return j.dump(2) + "\n";
}

void writePresetFile(const std::string& path, const HaloPreset& p) { writeFileAtomic(path, presetToJson(p)); }

void applyPreset(Scene& s, const HaloPreset& p) {
    // Everything a template's look depends on is set, to the template's or to the default: a
    // template applied after another (Cartoon turns shading off, an atlas template fades labels)
    // looks as it does on a fresh scene.
    s.halos = p.halos;
    s.haloSettings = p.settings;
    s.render.shading = p.hasShading ? p.shading : RenderSettings{}.shading;
    const LabelSettings none;
    s.labels.tint = p.hasLabelStyles ? p.labelStyles.tint : none.tint;
    s.labels.styles = p.hasLabelStyles ? p.labelStyles.styles : none.styles;
}

namespace {
std::vector<std::string> embeddedNames(const std::map<std::string, std::string>& all) {
    std::vector<std::string> names;
    for (const auto& [file, text] : all) names.push_back(fs::path(file).stem().string());
    return names;
}

// The embedded file `name`.json; InputError listing the known names when there is none.
const std::string& embeddedText(const std::map<std::string, std::string>& all, const std::string& name,
                                const char* kind) {
    const auto it = all.find(name + ".json");
    if (it != all.end()) return it->second;
    std::string list;
    for (const auto& n : embeddedNames(all)) list += (list.empty() ? "" : ", ") + n;
    throw InputError("no built-in " + std::string(kind) + " named '" + name + "' (known: " + list + ")");
}
} // namespace

std::vector<std::string> builtinPresetNames() { return embeddedNames(detail::embeddedPresets()); }

HaloPreset builtinPreset(const std::string& name) {
    return presetFromJson(embeddedText(detail::embeddedPresets(), name, "preset"), "built-in preset " + name);
}

} // namespace halo

namespace halo {

std::vector<std::string> builtinSceneNames() { return embeddedNames(detail::embeddedScenes()); }

Scene builtinScene(const std::string& name, ReadReport* report) {
    return sceneFromJson(embeddedText(detail::embeddedScenes(), name, "scene"), "built-in scene " + name, "", report);
}

} // namespace halo
