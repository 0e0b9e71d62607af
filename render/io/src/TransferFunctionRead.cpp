// Readers of Slicer's and ParaView's transfer function files (TransferFunctionIO.h). Formats as
// Slicer documents and writes them (Modules/Loadable/VolumeRendering: vtkMRMLVolumePropertyNode's
// counted number lists, vtkMRMLVolumePropertyStorageNode's .vp lines, the volume property JSON
// schema v1.0.0) and ParaView's colour map JSON (RGBPoints, Points, ColorSpace, NanColor); the
// code is our own. Every error names the file, the preset and the field.
#include "halo/TransferFunctionIO.h"

#include "halo/Error.h"
#include "halo/SceneIO.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

namespace halo {

namespace {

using nlohmann::json;

// Where an error is: "presets.xml: VolumeProperty 'CT-Bone': " and then the field.
struct Where {
    std::string prefix;
    [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
        throw InputError(prefix + field + ": " + msg);
    }
};

double parseNumber(const std::string& tok, const Where& w, const std::string& field) {
    const char* s = tok.c_str();
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (tok.empty() || end != s + tok.size() || !std::isfinite(v)) w.fail(field, "'" + tok + "' is not a number");
    return v;
}

// A vtkMRMLVolumePropertyNode number list: the count of numbers, then that many numbers, which
// come in groups of `group` (x y for opacity, x r g b for colour).
std::vector<double> countedList(const std::string& text, int group, const Where& w, const std::string& field) {
    std::istringstream in(text);
    std::string tok;
    if (!(in >> tok)) w.fail(field, "empty (expected the count of numbers, then the numbers)");
    const double c = parseNumber(tok, w, field);
    if (c < 0 || c != std::floor(c) || c > 1e6) w.fail(field, "the count '" + tok + "' is not a whole number of values");
    const auto count = std::size_t(c);
    std::vector<double> v;
    while (in >> tok) v.push_back(parseNumber(tok, w, field));
    if (v.size() != count)
        w.fail(field, std::to_string(v.size()) + " numbers after the count " + std::to_string(count));
    if (count == 0 || count % std::size_t(group) != 0)
        w.fail(field, "the count " + std::to_string(count) + " is not a positive multiple of " + std::to_string(group) +
                          (group == 2 ? " (x, opacity per point)" : " (x, r, g, b per point)"));
    return v;
}

void checkUnit(double v, const Where& w, const std::string& field) {
    if (v < 0 || v > 1) w.fail(field, std::to_string(v) + " is outside [0, 1]");
}

std::vector<DataOpacityPoint> opacityFromList(const std::vector<double>& v, const Where& w, const std::string& field) {
    std::vector<DataOpacityPoint> pts;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
        checkUnit(v[i + 1], w, field + " point " + std::to_string(i / 2 + 1) + " opacity");
        pts.push_back({v[i], v[i + 1]});
    }
    std::stable_sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x < b.x; });
    return pts;
}

std::vector<DataColorPoint> colorFromList(const std::vector<double>& v, const Where& w, const std::string& field) {
    std::vector<DataColorPoint> pts;
    for (std::size_t i = 0; i + 3 < v.size(); i += 4) {
        for (int k = 1; k <= 3; ++k) checkUnit(v[i + k], w, field + " point " + std::to_string(i / 4 + 1) + " colour");
        pts.push_back({v[i], {v[i + 1], v[i + 2], v[i + 3]}});
    }
    std::stable_sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x < b.x; });
    return pts;
}

// Gradient opacity scales a sample's opacity by a function of its gradient magnitude; we have
// none, so a curve that is not 1 everywhere is reported as left out.
void noteGradientOpacity(const std::vector<double>& xy, TransferFunctionPreset& p) {
    for (std::size_t i = 1; i < xy.size(); i += 2)
        if (xy[i] != 1.0) {
            p.notes.push_back("gradient opacity is left out (Halo Studio has none): the preset's looks sharper in Slicer where gradients are weak");
            return;
        }
}

void noteInterpolation(double interpolation, TransferFunctionPreset& p) {
    if (interpolation == 0) p.notes.push_back("nearest-neighbour interpolation is rendered linear");
}

std::string stemOf(const std::string& path) {
    std::string n = std::filesystem::path(path).filename().string();
    for (const char* ext : {".vp.json", ".json", ".vp", ".xml"})
        if (n.size() > std::strlen(ext) && n.compare(n.size() - std::strlen(ext), std::strlen(ext), ext) == 0)
            return n.substr(0, n.size() - std::strlen(ext));
    return n;
}

// --- presets.xml -------------------------------------------------------------------------------

void collectVolumeProperties(const tinyxml2::XMLElement* e, std::vector<const tinyxml2::XMLElement*>& out) {
    for (; e; e = e->NextSiblingElement()) {
        if (std::string(e->Name()) == "VolumeProperty") out.push_back(e);
        collectVolumeProperties(e->FirstChildElement(), out);
    }
}

double xmlNumber(const tinyxml2::XMLElement* e, const char* attr, double def, const Where& w) {
    const char* s = e->Attribute(attr);
    return s ? parseNumber(s, w, attr) : def;
}

std::vector<TransferFunctionPreset> readPresetsXml(const std::string& text, const std::string& origin) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(origin + ": not XML (line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorStr() + ")");
    std::vector<const tinyxml2::XMLElement*> nodes;
    collectVolumeProperties(doc.FirstChildElement(), nodes);
    if (nodes.empty()) throw InputError(origin + ": no VolumeProperty element (a Slicer presets.xml holds VolumeProperty nodes)");
    std::vector<TransferFunctionPreset> out;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const auto* e = nodes[i];
        TransferFunctionPreset p;
        const char* name = e->Attribute("name");
        p.name = name && *name ? name : "VolumeProperty " + std::to_string(i + 1);
        const Where w{origin + ": VolumeProperty '" + p.name + "': "};
        for (const char* req : {"scalarOpacity", "colorTransfer"})
            if (!e->Attribute(req)) w.fail(req, "missing (the attribute is required)");
        p.opacity = opacityFromList(countedList(e->Attribute("scalarOpacity"), 2, w, "scalarOpacity"), w, "scalarOpacity");
        p.color = colorFromList(countedList(e->Attribute("colorTransfer"), 4, w, "colorTransfer"), w, "colorTransfer");
        if (const char* g = e->Attribute("gradientOpacity")) noteGradientOpacity(countedList(g, 2, w, "gradientOpacity"), p);
        // Slicer's defaults (vtkVolumeProperty) where an attribute is absent.
        Lighting l;
        l.ambient = xmlNumber(e, "ambient", 0.0, w);
        l.diffuse = xmlNumber(e, "diffuse", 1.0, w);
        l.specular = xmlNumber(e, "specular", 0.0, w);
        l.shininess = xmlNumber(e, "specularPower", 10.0, w);
        p.lighting = l;
        p.shade = xmlNumber(e, "shade", 0, w) != 0;
        noteInterpolation(xmlNumber(e, "interpolation", 1, w), p);
        out.push_back(std::move(p));
    }
    return out;
}

// --- .vp ---------------------------------------------------------------------------------------

std::vector<TransferFunctionPreset> readVp(const std::string& text, const std::string& origin) {
    // Nine lines: interpolation, shade, diffuse, ambient, specular, specularPower, then the
    // scalar opacity, gradient opacity and colour lists.
    static const char* kLines[] = {"interpolation", "shade", "diffuse", "ambient", "specular", "specularPower",
                                   "scalarOpacity", "gradientOpacity", "colorTransfer"};
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        lines.push_back(l);
    }
    TransferFunctionPreset p;
    p.name = stemOf(origin);
    const Where w{origin + ": "};
    auto field = [&](int i) { return "line " + std::to_string(i + 1) + " (" + kLines[i] + ")"; };
    if (lines.size() < 9) w.fail(field(int(lines.size())), "missing (a .vp file has 9 lines)");
    double s[6];
    for (int i = 0; i < 6; ++i) {
        std::istringstream ls(lines[i]);
        std::string tok, extra;
        if (!(ls >> tok)) w.fail(field(i), "missing");
        if (ls >> extra) w.fail(field(i), "expected one number, found more");
        s[i] = parseNumber(tok, w, field(i));
    }
    noteInterpolation(s[0], p);
    p.shade = s[1] != 0;
    p.lighting = Lighting{s[3], s[2], s[4], s[5]};
    p.opacity = opacityFromList(countedList(lines[6], 2, w, field(6)), w, field(6));
    noteGradientOpacity(countedList(lines[7], 2, w, field(7)), p);
    p.color = colorFromList(countedList(lines[8], 4, w, field(8)), w, field(8));
    return {p};
}

// --- JSON helpers --------------------------------------------------------------------------------

const json& member(const json& o, const std::string& k, const Where& w, const std::string& path) {
    if (!o.is_object()) w.fail(path, std::string("expected an object, found ") + o.type_name());
    if (!o.contains(k)) w.fail(path + "." + k, "missing");
    return o.at(k);
}

double jsonNumber(const json& v, const Where& w, const std::string& path) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
        w.fail(path, std::string("expected a number, found ") + (v.is_string() ? "'" + v.get<std::string>() + "'" : v.type_name()));
    return v.get<double>();
}

double optNumber(const json& o, const std::string& k, double def, const Where& w, const std::string& path) {
    return o.contains(k) ? jsonNumber(o.at(k), w, path + "." + k) : def;
}

const json& jsonArray(const json& v, const Where& w, const std::string& path) {
    if (!v.is_array()) w.fail(path, std::string("expected an array, found ") + v.type_name());
    return v;
}

bool nonLinear(double midpoint, double sharpness) { return midpoint != 0.5 || sharpness != 0.0; }
const char* kNonLinearNote = "midpoints or sharpness other than 0.5 and 0 are rendered as straight lines between points";

// --- .vp.json ----------------------------------------------------------------------------------

void readVpJsonComponent(const json& c, const Where& w, const std::string& at, TransferFunctionPreset& p) {
    if (c.contains("shade")) {
        if (!c["shade"].is_boolean()) w.fail(at + ".shade", "expected true or false");
        p.shade = c["shade"].get<bool>();
    }
    if (c.contains("lighting")) {
        const json& l = c["lighting"];
        const std::string lp = at + ".lighting";
        p.lighting = Lighting{jsonNumber(member(l, "ambient", w, lp), w, lp + ".ambient"),
                              jsonNumber(member(l, "diffuse", w, lp), w, lp + ".diffuse"),
                              jsonNumber(member(l, "specular", w, lp), w, lp + ".specular"),
                              jsonNumber(member(l, "specularPower", w, lp), w, lp + ".specularPower")};
    }
    bool curved = false;
    const std::string op = at + ".scalarOpacity.points";
    const json& ops = jsonArray(member(member(c, "scalarOpacity", w, at), "points", w, at + ".scalarOpacity"), w, op);
    for (std::size_t i = 0; i < ops.size(); ++i) {
        const std::string pp = op + "[" + std::to_string(i) + "]";
        const double y = jsonNumber(member(ops[i], "y", w, pp), w, pp + ".y");
        checkUnit(y, w, pp + ".y");
        p.opacity.push_back({jsonNumber(member(ops[i], "x", w, pp), w, pp + ".x"), y});
        curved |= nonLinear(optNumber(ops[i], "midpoint", 0.5, w, pp), optNumber(ops[i], "sharpness", 0, w, pp));
    }
    const std::string cp = at + ".rgbTransferFunction.points";
    const json& cps = jsonArray(member(member(c, "rgbTransferFunction", w, at), "points", w, at + ".rgbTransferFunction"), w, cp);
    for (std::size_t i = 0; i < cps.size(); ++i) {
        const std::string pp = cp + "[" + std::to_string(i) + "]";
        const json& col = jsonArray(member(cps[i], "color", w, pp), w, pp + ".color");
        if (col.size() != 3) w.fail(pp + ".color", std::to_string(col.size()) + " numbers (expected r, g, b)");
        glm::dvec3 rgb;
        for (int k = 0; k < 3; ++k) {
            rgb[k] = jsonNumber(col[k], w, pp + ".color[" + std::to_string(k) + "]");
            checkUnit(rgb[k], w, pp + ".color[" + std::to_string(k) + "]");
        }
        p.color.push_back({jsonNumber(member(cps[i], "x", w, pp), w, pp + ".x"), rgb});
        curved |= nonLinear(optNumber(cps[i], "midpoint", 0.5, w, pp), optNumber(cps[i], "sharpness", 0, w, pp));
    }
    if (p.opacity.empty()) w.fail(op, "no points");
    if (p.color.empty()) w.fail(cp, "no points");
    if (curved) p.notes.push_back(kNonLinearNote);
    const bool gradientOff = c.contains("disableGradientOpacity") && c["disableGradientOpacity"].is_boolean() &&
                             c["disableGradientOpacity"].get<bool>();
    if (c.contains("gradientOpacity") && !gradientOff) {
        std::vector<double> ys;
        const std::string gp = at + ".gradientOpacity.points";
        const json& gs = jsonArray(member(c["gradientOpacity"], "points", w, at + ".gradientOpacity"), w, gp);
        for (std::size_t i = 0; i < gs.size(); ++i) {
            ys.push_back(0);
            ys.push_back(jsonNumber(member(gs[i], "y", w, gp + "[" + std::to_string(i) + "]"), w, gp + "[" + std::to_string(i) + "].y"));
        }
        noteGradientOpacity(ys, p);
    }
}

std::vector<TransferFunctionPreset> readVpJson(const json& doc, const std::string& origin) {
    const Where top{origin + ": "};
    const json& vps = jsonArray(member(doc, "volumeProperties", top, "(top)"), top, "volumeProperties");
    if (vps.empty()) top.fail("volumeProperties", "empty");
    std::vector<TransferFunctionPreset> out;
    for (std::size_t i = 0; i < vps.size(); ++i) {
        TransferFunctionPreset p;
        const std::string at = "volumeProperties[" + std::to_string(i) + "]";
        // The schema has no name; ours (and other tools') may add one.
        p.name = vps[i].is_object() && vps[i].contains("name") && vps[i]["name"].is_string()
                     ? vps[i]["name"].get<std::string>()
                     : vps.size() == 1 ? stemOf(origin) : stemOf(origin) + " " + std::to_string(i + 1);
        const Where w{origin + ": volume property '" + p.name + "': "};
        const json& comps = jsonArray(member(vps[i], "components", w, at), w, at + ".components");
        if (comps.empty()) w.fail(at + ".components", "empty");
        if (comps.size() > 1) p.notes.push_back("only the first of " + std::to_string(comps.size()) + " components is used");
        readVpJsonComponent(comps[0], w, at + ".components[0]", p);
        if (vps[i].contains("interpolationType") && vps[i]["interpolationType"] == "nearest") noteInterpolation(0, p);
        std::stable_sort(p.opacity.begin(), p.opacity.end(), [](auto& a, auto& b) { return a.x < b.x; });
        std::stable_sort(p.color.begin(), p.color.end(), [](auto& a, auto& b) { return a.x < b.x; });
        out.push_back(std::move(p));
    }
    return out;
}

// --- ParaView ----------------------------------------------------------------------------------

std::vector<double> flatNumbers(const json& m, const std::string& key, int group, const Where& w) {
    const json& a = jsonArray(member(m, key, w, "(map)"), w, key);
    if (a.empty() || a.size() % std::size_t(group) != 0)
        w.fail(key, std::to_string(a.size()) + " numbers, not a positive multiple of " + std::to_string(group) +
                        (group == 4 && key == "RGBPoints" ? " (x, r, g, b per point)" : " (x, opacity, midpoint, sharpness per point)"));
    std::vector<double> v;
    for (std::size_t i = 0; i < a.size(); ++i) v.push_back(jsonNumber(a[i], w, key + "[" + std::to_string(i) + "]"));
    return v;
}

std::vector<TransferFunctionPreset> readParaView(const json& doc, const std::string& origin) {
    const json maps = doc.is_array() ? doc : json::array({doc});
    if (maps.empty()) throw InputError(origin + ": an empty list (a ParaView colour map file holds maps)");
    std::vector<TransferFunctionPreset> out;
    for (std::size_t i = 0; i < maps.size(); ++i) {
        const json& m = maps[i];
        TransferFunctionPreset p;
        p.name = m.is_object() && m.contains("Name") && m["Name"].is_string() ? m["Name"].get<std::string>()
                 : maps.size() == 1 ? stemOf(origin) : stemOf(origin) + " " + std::to_string(i + 1);
        const Where w{origin + ": map '" + p.name + "': "};
        if (!m.is_object()) w.fail("[" + std::to_string(i) + "]", std::string("expected an object, found ") + m.type_name());
        if (!m.contains("RGBPoints"))
            w.fail("RGBPoints", m.contains("IndexedColors") ? "missing (an indexed, categorical map has no curve to import)" : "missing");
        p.color = colorFromList(flatNumbers(m, "RGBPoints", 4, w), w, "RGBPoints");
        if (m.contains("Points")) {
            const auto v = flatNumbers(m, "Points", 4, w);
            bool curved = false;
            for (std::size_t k = 0; k < v.size(); k += 4) {
                checkUnit(v[k + 1], w, "Points[" + std::to_string(k + 1) + "]");
                p.opacity.push_back({v[k], v[k + 1]});
                curved |= nonLinear(v[k + 2], v[k + 3]);
            }
            std::stable_sort(p.opacity.begin(), p.opacity.end(), [](auto& a, auto& b) { return a.x < b.x; });
            if (curved) p.notes.push_back(kNonLinearNote);
        } else {
            // ParaView's own default opacity: a line from 0 to 1 over the colour map's range.
            p.opacity = {{p.color.front().x, 0.0}, {p.color.back().x, 1.0}};
            p.notes.push_back("the map has no opacity (Points): a line from 0 to 1 over its range, as ParaView's default");
        }
        if (m.contains("ColorSpace") && m["ColorSpace"].is_string() && m["ColorSpace"].get<std::string>() != "RGB")
            p.notes.push_back("colour space " + m["ColorSpace"].get<std::string>() + " is interpolated in RGB between the points");
        if (m.contains("NanColor")) {
            const json& n = jsonArray(m["NanColor"], w, "NanColor");
            if (n.size() != 3 && n.size() != 4) w.fail("NanColor", std::to_string(n.size()) + " numbers (expected r, g, b)");
            for (std::size_t k = 0; k < n.size(); ++k) jsonNumber(n[k], w, "NanColor[" + std::to_string(k) + "]");
            p.notes.push_back("NanColor is left out (non-finite voxels take the range's minimum)");
        }
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace

TransferFunctionFormat transferFunctionFormatOf(const std::string& path) {
    std::string n = std::filesystem::path(path).filename().string();
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    auto ends = [&](const std::string& e) { return n.size() >= e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0; };
    if (ends(".vp.json")) return TransferFunctionFormat::SlicerVpJson;
    if (ends(".vp")) return TransferFunctionFormat::SlicerVp;
    if (ends(".xml") || ends(".mrml")) return TransferFunctionFormat::SlicerPresetsXml;
    if (ends(".json")) return TransferFunctionFormat::ParaViewJson;
    throw InputError(path + ": not a transfer function file this reads (Slicer presets.xml, .vp, .vp.json; ParaView .json)");
}

std::vector<TransferFunctionPreset> parseTransferFunctions(const std::string& text, TransferFunctionFormat f,
                                                           const std::string& origin) {
    if (f == TransferFunctionFormat::SlicerPresetsXml) return readPresetsXml(text, origin);
    if (f == TransferFunctionFormat::SlicerVp) return readVp(text, origin);
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {  // a syntax error, or a number beyond a double (out_of_range)
        throw InputError(origin + ": not JSON (" + e.what() + ")");
    }
    if ((doc.is_object() && doc.contains("volumeProperties")) || f == TransferFunctionFormat::SlicerVpJson)
        return readVpJson(doc, origin);  // for a .vp.json without it: names what is missing
    return readParaView(doc, origin);
}

std::vector<TransferFunctionPreset> readTransferFunctionFile(const std::string& path) {
    const auto f = transferFunctionFormatOf(path);
    return parseTransferFunctions(readTextFile(path), f, path);
}

} // namespace halo
