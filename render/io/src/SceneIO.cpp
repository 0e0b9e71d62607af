// Versioned JSON for scenes and halo presets. The reader walks the document with its JSON path,
// checks type and range of every value, reports unknown keys, and builds a fresh Scene that is
// only returned when all of it validated.
#include "halo/SceneIO.h"

#include "halo/Error.h"
#include "JsonFields.h"
#include "halo/SceneMigrations.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <span>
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

json parse(const std::string& text, const std::string& origin) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(origin + ": not valid JSON (" + std::string(e.what()) + ")");
    }
}

// Parses the file, checks its format and version, and upgrades it to the current version
// (SceneMigrations.h), so what follows reads the current version only.
json currentVersion(const std::string& text, const Ctx& c, const char* format, std::span<const migrate::Step> steps) {
    json doc = parse(text, c.origin);
    const int newest = int(steps.size()) + 1;
    int version = 0;
    {
        const Ctx quiet{c.origin, nullptr};  // the reader itself reports the unknown keys
        Obj root(doc, "$", quiet);
        if (!root.has("format")) c.fail("$.format", "missing; expected \"" + std::string(format) + "\"");
        const std::string f = root.string("format", "");
        if (f != format) c.fail("$.format", "\"" + f + "\" is not \"" + std::string(format) + "\"");
        if (!root.has("version")) c.fail("$.version", "missing");
        version = root.integer("version", 0, 1, 1 << 30);
        if (version > newest)
            c.fail("$.version", "version " + std::to_string(version) + " is newer than this program reads (" +
                                    std::to_string(newest) + "); update Halo Studio");
    }
    migrate::upgrade(doc, version, steps, migrate::Upgrade{c.origin, &c.report->warnings});
    return doc;
}

} // namespace

namespace {

void readVolume(Obj& root, VolumeSource& vs, const std::string& baseDir) {
    if (!root.has("volume")) return;
    const Ctx& c = root.ctx();
    Obj v(root.at("volume"), "$.volume", c);
    const bool hasPath = v.has("path"), hasBuiltin = v.has("builtin");
    if (hasPath && hasBuiltin) c.fail("$.volume", "give either \"path\" or \"builtin\", not both");
    if (hasPath) {
        vs.builtin.clear();
        vs.path = v.string("path", "");
        if (vs.path.empty()) c.fail("$.volume.path", "empty");
        vs.path = pathFromFile(vs.path, baseDir);
        vs.series = v.string("series", "");
        vs.downsample = v.integer("downsample", 1, 1, kMaxSceneDownsample);
    } else {
        vs.builtin = v.string("builtin", "demo");
        if (vs.builtin != "demo") c.fail("$.volume.builtin", "\"" + vs.builtin + "\" is not a built-in volume (only \"demo\")");
        vs.demoSize = v.integer("size", vs.demoSize, 8, 1024);
    }
    if (v.has("colorScalar")) {
        const std::string cs = v.string("colorScalar", "luminance");
        if (!parseColorScalar(cs, vs.colorScalar))
            c.fail("$.volume.colorScalar", "\"" + cs + "\" is not one of \"luminance\", \"red\", \"green\", \"blue\"");
    }
    if (v.has("orientation")) {
        vs.orientation = v.string("orientation", "");
        glm::dmat3 m;
        if (!vs.orientation.empty() && !parseOrientation(vs.orientation, m))
            c.fail("$.volume.orientation", "\"" + vs.orientation +
                                               "\" is not an orientation code (three letters naming where i, j, k point, one of L/R, P/A, S/I each, e.g. \"LPI\")");
    }
}

void readRender(Obj& root, RenderSettings& rs) {
    using namespace param;
    if (!root.has("render")) return;
    const Ctx& c = root.ctx();
    Obj r(root.at("render"), "$.render", c);
    rs.sampleDistance = r.number(kSampleDistance, rs.sampleDistance);
    rs.shading = r.boolean(kShading, rs.shading);
    if (r.has("lighting")) {
        Obj l(r.at("lighting"), "$.render.lighting", c);
        rs.lighting.ambient = l.number(kAmbient, rs.lighting.ambient);
        rs.lighting.diffuse = l.number(kDiffuse, rs.lighting.diffuse);
        rs.lighting.specular = l.number(kSpecular, rs.lighting.specular);
        rs.lighting.shininess = l.number(kShininess, rs.lighting.shininess);
    }
    rs.background = r.vec<4>("background", rs.background, 0, 1);
    rs.transparentBackground = r.boolean(kTransparentBackground, rs.transparentBackground);
    rs.earlyTermination = r.number(kEarlyTermination, rs.earlyTermination);
    rs.precomputedGradients = r.boolean(kPrecomputedGradients, rs.precomputedGradients);
    rs.seedSubsteps = r.integer(kSeedSubsteps, rs.seedSubsteps);
    rs.seedCrossings = r.boolean(kSeedCrossings, rs.seedCrossings);
    rs.surfaceSubsamples = r.integer(kSurfaceSubsamples, rs.surfaceSubsamples);
    rs.profileFilter = r.boolean(kProfileFilter, rs.profileFilter);
    rs.volumeColors = r.boolean(kVolumeColors, rs.volumeColors);
    if (r.has(kReconstruction.key)) {
        const std::string rec = r.string(kReconstruction.key, "auto");
        if (!parseReconstruction(rec, rs.reconstruction))
            c.fail("$.render.reconstruction", "expected \"auto\", \"linear\", \"cubic-slices\" or \"smooth\", found \"" + rec + "\"");
    }
    if (r.has(kGradientSmoothing.key)) {
        const json& g = r.at(kGradientSmoothing.key);
        if (g.is_string()) {
            if (g.get<std::string>() != "auto")
                c.fail("$.render.gradientSmoothing", "expected \"auto\" or a sigma in mm, found \"" + g.get<std::string>() + "\"");
            rs.gradientSmoothing = kAutoGradientSmoothing;
        } else {
            rs.gradientSmoothing = r.checkNumber(g, "$.render.gradientSmoothing", kGradientSmoothing.lo, kGradientSmoothing.hi);
        }
    }
}

// transferFunction.imported: the preset's name (required), its file and shading (optional).
void readTransferFunctionImport(Obj& t, TransferFunctionImport& im) {
    const Ctx& c = t.ctx();
    Obj o(t.at("imported"), "$.transferFunction.imported", c);
    if (!o.has("name")) c.fail("$.transferFunction.imported.name", "missing");
    im.name = o.string("name", "");
    if (im.name.empty()) c.fail("$.transferFunction.imported.name", "must not be empty");
    im.file = o.string("file", "");
    if (o.has("shading")) im.shading = o.boolean("shading", true);
}

void readClipping(Obj& root, Clipping& clip) {
    if (!root.has("clipping")) return;
    const Ctx& c = root.ctx();
    Obj cl(root.at("clipping"), "$.clipping", c);
    if (cl.has("crop")) {
        Obj cr(cl.at("crop"), "$.clipping.crop", c);
        clip.cropLo = cr.vec<3>("lo", clip.cropLo, 0, 1);
        clip.cropHi = cr.vec<3>("hi", clip.cropHi, 0, 1);
        for (int a = 0; a < 3; ++a)
            if (!(clip.cropLo[a] < clip.cropHi[a]))
                c.fail("$.clipping.crop", "lo must be below hi on every axis (axis " + std::to_string(a) + ": " +
                                              std::to_string(clip.cropLo[a]) + " >= " + std::to_string(clip.cropHi[a]) + ")");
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
            clip.planes.push_back(pl);
        }
    }
    clip.cutFaceHalos = cl.boolean("cutFaceHalos", clip.cutFaceHalos);
}

} // namespace

Scene sceneFromJson(const std::string& text, const std::string& origin, const std::string& baseDir,
                    ReadReport* report) {
    ReadReport local;
    Ctx c{origin, &local};
    const json doc = currentVersion(text, c, kSceneFormat, migrate::sceneSteps());
    Scene s;
    {
        Obj root(doc, "$", c);
        root.has("format");
        root.has("version");
        readVolume(root, s.volume, baseDir);
        if (root.has("transferFunction")) {
            Obj t(root.at("transferFunction"), "$.transferFunction", c);
            s.transferFunction = readRamp(t, "points", {});
            if (s.transferFunction.points().empty()) c.fail("$.transferFunction.points", "needs at least one point");
            local.hasTransferFunction = true;
            if (t.has("imported")) readTransferFunctionImport(t, s.transferFunctionImport);
        }
        if (root.has("camera")) {
            Obj o(root.at("camera"), "$.camera", c);
            local.hasCamera = true;
            readCamera(o, s.camera, local);
        }
        readRender(root, s.render);
        readClipping(root, s.clipping);
        if (root.has("output")) {
            Obj o(root.at("output"), "$.output", c);
            s.width = o.integer("width", s.width, 1, 16384);
            s.height = o.integer("height", s.height, 1, 16384);
        }
        s.haloSettings = readHaloSettings(root);
        s.halos = readHalos(root);
        readLabelSettings(root, s.labels, baseDir, true);
        readAnnotations(root, s.annotations);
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
    if (!s.transferFunction.points().empty()) {
        j["transferFunction"] = {{"points", writeRamp(s.transferFunction)}};
        const TransferFunctionImport& im = s.transferFunctionImport;
        if (im.any()) {
            json& o = j["transferFunction"]["imported"] = {{"name", im.name}, {"file", im.file}};
            if (im.shading) o["shading"] = *im.shading;
        }
    }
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
    j["haloSettings"] = writeHaloSettings(s.haloSettings);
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
    const json doc = currentVersion(text, c, kPresetFormat, migrate::presetSteps());
    HaloPreset p;
    {
        Obj root(doc, "$", c);
        root.has("format");
        root.has("version");
        p.name = root.string("name", "");
        p.description = root.string("description", "");
        p.settings = readHaloSettings(root);
        p.halos = readHalos(root);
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
    j["haloSettings"] = writeHaloSettings(p.settings);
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
    // An imported transfer function's shading is the scene's own look, which a template without
    // a shading of its own returns to, as it returns a scene of ours to the default. (No template
    // sets the transfer function or the lighting terms: those of an import stay as they are.)
    s.render.shading = p.hasShading ? p.shading : s.transferFunctionImport.shading.value_or(RenderSettings{}.shading);
    const LabelSettings none;
    s.labels.tint = p.hasLabelStyles ? p.labelStyles.tint : none.tint;
    s.labels.styles = p.hasLabelStyles ? p.labelStyles.styles : none.styles;
}

std::string keptByTemplate(const Scene& s, const HaloPreset& p) {
    const TransferFunctionImport& im = s.transferFunctionImport;
    if (!im.any()) return "";
    const std::string text = "kept the imported transfer function '" + im.name + "'" + (im.file.empty() ? "" : " (" + im.file + ")");
    auto onOff = [](bool b) { return b ? std::string("on") : std::string("off"); };
    // Slicer's formats carry shading and the lighting terms together; ParaView's neither.
    const std::string lit = im.shading ? " and its lighting" : "";
    if (p.hasShading && (!im.shading || *im.shading != p.shading))
        return text + lit + "; shading " + onOff(p.shading) + ", as the template sets it";
    if (im.shading) return text + ", its lighting and its shading (" + onOff(*im.shading) + ")";
    return text;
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
