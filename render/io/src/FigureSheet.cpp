// Figure sheets: the "halo-studio-sheet" JSON, read with the scene reader's checks (JsonFields.h)
// so a bad field fails with its JSON path and nothing of a failing file is returned, and the
// layout's geometry.
#include "halo/FigureSheet.h"

#include "halo/Camera.h"
#include "halo/Error.h"
#include "JsonFields.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace halo {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sceneio;

namespace {

const char* kStyleNames[] = {"(a)", "a", "A"};

// A preset given as a file (as loadPreset tells them apart) is resolved against the sheet's
// folder; a template's name is kept.
bool presetIsFile(const std::string& p) { return p.find('/') != std::string::npos || p.ends_with(".json"); }

int readIntegerIn(const Obj& o, const json& v, const std::string& path, int lo, int hi) {
    if (!v.is_number_integer()) o.ctx().fail(path, "expected an integer, found " + typeName(v));
    const auto x = v.get<long long>();
    if (x < lo || x > hi)
        o.ctx().fail(path, std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return int(x);
}

SheetPanel readPanel(const json& j, const std::string& path, const Ctx& c, const std::string& baseDir) {
    Obj o(j, path, c);
    SheetPanel p;
    if (o.has("scene")) {
        p.scene = o.string("scene", "");
        if (p.scene.empty()) c.fail(o.sub("scene"), "empty (leave the key out for the base scene)");
        p.scene = pathFromFile(p.scene, baseDir);
    }
    p.noHalos = o.boolean("noHalos", false);
    if (o.has("preset")) {
        p.preset = o.string("preset", "");
        if (p.preset.empty()) c.fail(o.sub("preset"), "empty");
        if (p.noHalos) c.fail(o.sub("preset"), "a panel has either \"noHalos\" or a \"preset\", not both");
        if (presetIsFile(p.preset)) p.preset = pathFromFile(p.preset, baseDir);
    }
    if (o.has("view")) {
        p.view = o.string("view", "");
        StandardView sv;
        if (!parseStandardView(p.view, sv))
            c.fail(o.sub("view"), "'" + p.view + "' is not a view (anterior, posterior, left, right, superior, inferior)");
    }
    p.caption = o.string("caption", "");
    return p;
}

void readPrint(Obj& root, FigureSheet& s, const std::string& baseDir) {
    if (!root.has("print")) return;
    Obj o(root.at("print"), "$.print", root.ctx());
    PrintSize& p = s.print;
    p.widthMm = o.number("widthMm", 0, 1, 5000);
    p.heightMm = o.number("heightMm", 0, 1, 5000);
    if (p.any() && !o.has("dpi")) o.ctx().fail(o.sub("dpi"), "missing (the resolution the print size is at)");
    p.dpi = o.number("dpi", 0, 1, 10000);
    s.srgbProfile = o.boolean("srgbProfile", true);
    if (o.has("cmykProfile")) {
        s.cmykProfile = o.string("cmykProfile", "");
        if (s.cmykProfile.empty()) o.ctx().fail(o.sub("cmykProfile"), "empty");
        s.cmykProfile = pathFromFile(s.cmykProfile, baseDir);
    }
}

} // namespace

FigureSheet sheetFromJson(const std::string& text, const std::string& origin, const std::string& baseDir,
                          ReadReport* report) {
    ReadReport local;
    Ctx c{origin, &local};
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(origin + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    FigureSheet s;
    {
        Obj root(doc, "$", c);
        if (!root.has("format")) c.fail("$.format", "missing; expected \"" + std::string(kSheetFormat) + "\"");
        const std::string f = root.string("format", "");
        if (f != kSheetFormat) c.fail("$.format", "\"" + f + "\" is not \"" + std::string(kSheetFormat) + "\"");
        if (!root.has("version")) c.fail("$.version", "missing");
        const int version = root.integer("version", 0, 1, 1 << 30);
        if (version > kSheetVersion)
            c.fail("$.version", "version " + std::to_string(version) + " is newer than this program reads (" +
                                    std::to_string(kSheetVersion) + "); update Halo Studio");
        if (!root.has("panels")) c.fail("$.panels", "missing (an array of panels)");
        const json& arr = arrayAt(root, "panels");
        if (arr.empty() || arr.size() > std::size_t(kMaxSheetPanels))
            c.fail("$.panels", std::to_string(arr.size()) + " panels; a sheet has 1 to " + std::to_string(kMaxSheetPanels));
        for (std::size_t i = 0; i < arr.size(); ++i)
            s.panels.push_back(readPanel(arr[i], "$.panels[" + std::to_string(i) + "]", c, baseDir));
        s.columns = root.integer("columns", 0, 1, kMaxSheetPanels);
        if (root.has("panelSize")) {
            const json& v = root.at("panelSize");
            if (!v.is_array() || v.size() != 2)
                c.fail("$.panelSize", "expected [width, height] in pixels, found " + typeName(v));
            s.panelWidth = readIntegerIn(root, v[0], "$.panelSize[0]", 16, kMaxSheetPanelSide);
            s.panelHeight = readIntegerIn(root, v[1], "$.panelSize[1]", 16, kMaxSheetPanelSide);
        }
        s.gutter = root.integer("gutter", s.gutter, 0, 1024);
        s.letters = root.boolean("letters", s.letters);
        if (root.has("letterStyle")) {
            const std::string st = root.string("letterStyle", "");
            const auto it = std::find(std::begin(kStyleNames), std::end(kStyleNames), st);
            if (it == std::end(kStyleNames)) c.fail("$.letterStyle", "'" + st + "' is not \"(a)\", \"a\" or \"A\"");
            s.letterStyle = LetterStyle(it - std::begin(kStyleNames));
        }
        s.background = root.vec<3>("background", s.background, 0, 1);
        readPrint(root, s, baseDir);
    }
    if (report) *report = local;
    return s;
}

FigureSheet readSheetFile(const std::string& path, ReadReport* report) {
    const std::string text = readTextFile(path);
    return sheetFromJson(text, path, fs::absolute(fs::path(path)).parent_path().string(), report);
}

std::string sheetToJson(const FigureSheet& s, const std::string& baseDir) {
    json j;
    j["format"] = kSheetFormat;
    j["version"] = kSheetVersion;
    if (s.columns > 0) j["columns"] = s.columns;
    j["panelSize"] = {s.panelWidth, s.panelHeight};
    j["gutter"] = s.gutter;
    j["letters"] = s.letters;
    j["letterStyle"] = kStyleNames[int(s.letterStyle)];
    j["background"] = vecJson<3>(s.background);
    json p = json::object();
    if (s.print.dpi > 0) p["dpi"] = s.print.dpi;
    if (s.print.widthMm > 0) p["widthMm"] = s.print.widthMm;
    if (s.print.heightMm > 0) p["heightMm"] = s.print.heightMm;
    if (!s.srgbProfile) p["srgbProfile"] = false;
    if (!s.cmykProfile.empty()) p["cmykProfile"] = pathForFile(s.cmykProfile, baseDir);
    if (!p.empty()) j["print"] = p;
    json panels = json::array();
    for (const SheetPanel& p : s.panels) {
        json o = json::object();
        if (!p.scene.empty()) o["scene"] = pathForFile(p.scene, baseDir);
        if (p.noHalos) o["noHalos"] = true;
        if (!p.preset.empty()) o["preset"] = presetIsFile(p.preset) ? pathForFile(p.preset, baseDir) : p.preset;
        if (!p.view.empty()) o["view"] = p.view;
        if (!p.caption.empty()) o["caption"] = p.caption;
        panels.push_back(o);
    }
    j["panels"] = panels;
    return j.dump(2) + "\n";
}

void writeSheetFile(const std::string& path, const FigureSheet& s) {
    writeFileAtomic(path, sheetToJson(s, fs::absolute(fs::path(path)).parent_path().string()));
}

void applySheetPrint(const FigureSheet& s, ImageWriteOptions& o) {
    o.alpha = false;
    o.sceneJson.clear();
    if (s.print.dpi > 0) o.dpi = s.print.dpi;
    if (!s.srgbProfile) o.srgbProfile = false;
    if (!s.cmykProfile.empty()) o.cmykProfile = s.cmykProfile;
}

std::string panelLetter(int index, LetterStyle style) {
    const char lower = char('a' + index % 26);
    switch (style) {
    case LetterStyle::Lower: return std::string(1, lower);
    case LetterStyle::Upper: return std::string(1, char('A' + index % 26));
    default: return "(" + std::string(1, lower) + ")";
    }
}

SheetLayout layoutSheet(const FigureSheet& s) {
    SheetLayout l;
    const int n = int(s.panels.size());
    l.columns = std::clamp(s.columns > 0 ? s.columns : n, 1, std::max(1, n));
    l.rows = (n + l.columns - 1) / l.columns;
    l.panelWidth = s.panelWidth;
    l.panelHeight = s.panelHeight;
    const int gutters = s.gutter * (l.columns - 1), gutterRows = s.gutter * (l.rows - 1);
    const bool captions = std::any_of(s.panels.begin(), s.panels.end(), [](const SheetPanel& p) { return !p.caption.empty(); });
    auto captionBand = [&](int pw, int ph) { return captions ? int(std::ceil(1.8 * std::min(pw, ph) * kSheetTextFraction)) : 0; };
    int fixedWidth = 0;
    if (s.print.any()) {
        // The sheet's natural size gives the aspect for a side the print size leaves open; the
        // panels are then sized to fill the printed width (or height) with the same gutters.
        const int natW = l.columns * s.panelWidth + gutters;
        const int natH = l.rows * (s.panelHeight + captionBand(s.panelWidth, s.panelHeight)) + gutterRows;
        const auto [pw, ph] = printSizePixels(s.print, natW, natH);
        const double aspect = double(s.panelHeight) / s.panelWidth;
        const double byWidth = double(pw - gutters) / l.columns;
        const double byHeight = (double(ph - gutterRows) / l.rows) / (aspect * (1 + (captions ? 1.8 * kSheetTextFraction : 0)));
        l.panelWidth = int(std::floor(s.print.widthMm > 0 ? byWidth : byHeight));
        l.panelHeight = int(std::lround(l.panelWidth * aspect));
        if (l.panelWidth < 16 || l.panelHeight < 16 || l.panelWidth > kMaxSheetPanelSide || l.panelHeight > kMaxSheetPanelSide)
            throw InputError("the print size gives panels of " + std::to_string(l.panelWidth) + "x" +
                             std::to_string(l.panelHeight) + " pixels; they must be 16 to " +
                             std::to_string(kMaxSheetPanelSide) + " a side");
        if (s.print.widthMm > 0) fixedWidth = pw;  // the rounding's few pixels go to the right edge
    }
    l.captionHeight = captionBand(l.panelWidth, l.panelHeight);
    l.textPx = std::min(l.panelWidth, l.panelHeight) * kSheetTextFraction;
    l.width = std::max(fixedWidth, l.columns * l.panelWidth + gutters);
    l.height = l.rows * (l.panelHeight + l.captionHeight) + gutterRows;
    for (int i = 0; i < n; ++i) {
        const int c = i % l.columns, r = i / l.columns;
        l.origins.push_back({c * (l.panelWidth + s.gutter), r * (l.panelHeight + l.captionHeight + s.gutter)});
    }
    return l;
}

} // namespace halo
