// Figure sheets rendered: each panel goes through the same steps as a standalone halo-render of
// its scene (read or base scene, preset, overrides, load, completeScene, Renderer::render), so a
// panel is that render, pixel for pixel; the sheet only adds gutters, letters and captions.
#include "halo/SheetRender.h"

#include "halo/AnnotatedRender.h"
#include "halo/Callouts.h"
#include "halo/Error.h"
#include "halo/Picking.h"
#include "halo/Renderer.h"
#include "halo/SceneSetup.h"
#include "halo/TiledRender.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace halo {

namespace {

struct ResolvedPanel {
    Scene scene;
    ReadReport report;
    std::string what;
};

std::string panelPath(int i) { return "$.panels[" + std::to_string(i) + "]"; }

// The panel's scene before completeScene, as halo-render would have it after its options:
// --preset, then --no-halos, --size and --view (applyOverrides' meaning of each).
ResolvedPanel resolvePanel(const SheetPanel& p, int i, const std::string& origin, const SheetBase* base,
                           const SheetLayout& layout, const std::function<void(const std::string&)>& warn) {
    ResolvedPanel r;
    const std::string path = panelPath(i);
    if (!p.scene.empty()) {
        try {
            r.scene = readSceneFile(p.scene, &r.report);
        } catch (const InputError& e) {
            throw InputError(origin + ": " + path + ".scene: " + e.what());
        }
        for (const auto& w : r.report.warnings)
            if (warn) warn(w);
        r.what = p.scene;
    } else {
        if (!base) throw InputError(origin + ": " + path + ": has no \"scene\" and there is no base scene");
        r.scene = base->scene;
        r.report = base->report;
        r.what = "the base scene";
    }
    if (!p.preset.empty()) {
        try {
            applyPreset(r.scene, loadPreset(p.preset));
        } catch (const InputError& e) {
            throw InputError(origin + ": " + path + ".preset: " + e.what());
        }
        r.what += ", " + p.preset;
    }
    if (p.noHalos) {
        r.scene.halos.clear();
        r.what += ", no halos";
    }
    if (!p.view.empty()) {
        r.report.standardView = p.view;
        r.report.hasRotation = false;
        r.what += ", " + p.view + " view";
    }
    r.scene.width = layout.panelWidth;
    r.scene.height = layout.panelHeight;
    return r;
}

// Straight luminance of a panel's pixels in a top-down box, over the sheet's background.
double boxLuminance(const Image& panel, glm::dvec2 lo, glm::dvec2 hi, glm::dvec3 bg) {
    const int x0 = std::clamp(int(std::floor(lo.x)), 0, panel.width - 1);
    const int x1 = std::clamp(int(std::ceil(hi.x)), x0 + 1, panel.width);
    const int y0 = std::clamp(int(std::floor(lo.y)), 0, panel.height - 1);
    const int y1 = std::clamp(int(std::ceil(hi.y)), y0 + 1, panel.height);
    double sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const float* p = panel.at(x, panel.height - 1 - y);
            const glm::dvec3 c = glm::dvec3(p[0], p[1], p[2]) + (1.0 - p[3]) * bg;
            sum += 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
        }
    return sum / ((x1 - x0) * (y1 - y0));
}

// A caption wider than its panel is set smaller (text sizes are whole pixels, at least 4), and
// what still does not fit is cut with an ellipsis: it never runs into the next panel.
void fitCaption(PlacedText& t, double px, double maxWidth) {
    t.sizePx = px;
    t.extent = measureText(t.text, px);
    while (t.extent.width > maxWidth && t.sizePx > 4) {
        t.sizePx = std::max(4.0, std::min(std::round(t.sizePx) - 1, t.sizePx * maxWidth / t.extent.width));
        t.extent = measureText(t.text, t.sizePx);
    }
    const std::string ellipsis = "\u2026";
    while (t.extent.width > maxWidth && t.text.size() > ellipsis.size()) {
        std::string body = t.text.ends_with(ellipsis) ? t.text.substr(0, t.text.size() - ellipsis.size()) : t.text;
        do body.pop_back();  // one UTF-8 character: its continuation bytes and its lead byte
        while (!body.empty() && (static_cast<unsigned char>(body.back()) & 0xC0) == 0x80);
        if (!body.empty() && (static_cast<unsigned char>(body.back()) & 0xC0) == 0xC0) body.pop_back();
        t.text = body + ellipsis;
        t.extent = measureText(t.text, t.sizePx);
        if (body.empty()) break;
    }
}

glm::dvec4 inkFor(double luminance) { return luminance > 0.5 ? glm::dvec4(0, 0, 0, 1) : glm::dvec4(1, 1, 1, 1); }

} // namespace

std::vector<SheetPanelInput> prepareSheetPanels(const FigureSheet& sheet, const std::string& origin,
                                                const SheetBase* base, const SheetLayout& layout,
                                                const std::function<void(const std::string&)>& log,
                                                const std::function<void(const std::string&)>& warn) {
    // Every file is read and checked before the first volume is loaded.
    std::vector<ResolvedPanel> resolved;
    for (int i = 0; i < int(sheet.panels.size()); ++i)
        resolved.push_back(resolvePanel(sheet.panels[i], i, origin, base, layout, warn));

    std::vector<std::pair<VolumeSource, std::shared_ptr<const Volume>>> volumes;  // loaded once a source
    if (base && base->volume) volumes.emplace_back(base->scene.volume, base->volume);
    std::vector<SheetPanelInput> out;
    for (int i = 0; i < int(resolved.size()); ++i) try {
        ResolvedPanel& r = resolved[i];
        SheetPanelInput in;
        const auto it = std::find_if(volumes.begin(), volumes.end(), [&](const auto& v) { return v.first == r.scene.volume; });
        if (it != volumes.end()) {
            in.volume = it->second;
        } else {
            if (log) log(r.scene.volume.path.empty() ? "loading the built-in demo volume (" + std::to_string(r.scene.volume.demoSize) + "^3)"
                                                     : "loading " + r.scene.volume.path);
            std::string notes;
            in.volume = loadSceneVolume(r.scene.volume, {}, &notes);
            if (!notes.empty() && log) log(notes);
            volumes.emplace_back(r.scene.volume, in.volume);
        }
        if (base && base->labels && in.volume == base->volume && r.scene.labels.path == base->scene.labels.path &&
            r.scene.labels.tables == base->scene.labels.tables)
            in.labels = base->labels;
        else if (r.scene.labels.any()) in.labels = loadSceneLabels(r.scene.labels, *in.volume);
        if (warn)
            for (const auto& w : labelWarnings(r.scene, in.labels.get())) warn(panelPath(i) + ": " + w);
        completeScene(r.scene, r.report, *in.volume);
        // A panel's template focus starts on what its view shows, as halo-render's --preset.
        if (!sheet.panels[i].preset.empty()) placeFocusAtViewCentre(r.scene, *in.volume);
        in.scene = std::move(r.scene);
        in.what = std::move(r.what);
        out.push_back(std::move(in));
    } catch (const InputError& e) {
        throw InputError(origin + ": " + panelPath(i) + ": " + e.what());  // names the panel and the file
    }
    return out;
}

SheetRender renderSheet(Renderer& r, const FigureSheet& sheet, const SheetLayout& layout,
                        const std::vector<SheetPanelInput>& panels, const std::function<void(int, int)>& onPanel,
                        const std::function<void(const std::string&)>& warn) {
    std::vector<Image> images;
    const int w = layout.panelWidth, h = layout.panelHeight;
    for (int i = 0; i < int(panels.size()); ++i) {
        if (onPanel) onPanel(i, int(panels.size()));
        const SheetPanelInput& p = panels[i];
        // Uploaded when it changes: panels of one volume share its textures.
        if (i == 0 || p.volume != panels[i - 1].volume) r.setVolume(p.volume);
        if (i == 0 || p.labels != panels[i - 1].labels) r.setLabels(p.labels);
        // The scene's own annotations (scale bar, letters, callouts), laid out for the panel as
        // halo-render lays them out for a figure of that size.
        std::optional<AnnotationLayout> ann;
        if (p.scene.annotations.any()) {
            try {
                ann = planAnnotations(r, p.scene, w, h, sceneOrientationKnown(p.scene, *p.volume));
            } catch (const InputError& e) {
                throw InputError(panelPath(i) + ": " + e.what());
            }
            std::vector<std::string> notes;
            if (!p.scene.annotations.callouts.empty()) {
                if (p.labels) {
                    Scene anchored = p.scene;  // anchors found for this panel's view, as a standalone render finds them
                    placeAndLayoutCallouts(anchored, *p.volume, *p.labels, *ann, notes);
                } else {
                    notes.push_back("the scene's callouts are left out: no label map is loaded");
                }
            }
            notes.insert(notes.end(), ann->notes.begin(), ann->notes.end());  // the layout's, callouts' included
            if (warn)
                for (const auto& n : notes) warn(panelPath(i) + ": " + n);
        }
        // A sheet is an export: auto reconstruction as halo-render resolves it (Scene.h).
        Scene scene = p.scene;
        scene.render.reconstruction =
            resolveExportReconstruction(scene.render.reconstruction, *p.volume, voxelPixels(scene.camera, *p.volume, w, h));
        // And a halo panel below the reference size supersamples, as halo-render's figure does.
        RenderOptions ro;
        ro.supersample = untiledSupersample(scene, w, h, exportSupersample(scene, w, h), kDefaultMaxTile);
        r.render(scene, w, h, ro);
        images.push_back(r.readImage());
        if (ann) {
            Canvas c(images.back());
            drawAnnotations(c, *ann);
        }
    }
    return composeSheet(sheet, layout, images);
}

SheetRender composeSheet(const FigureSheet& sheet, const SheetLayout& layout, const std::vector<Image>& panelImages) {
    if (panelImages.size() != layout.origins.size())
        throw RenderError("figure sheet: " + std::to_string(panelImages.size()) + " panel images for " +
                          std::to_string(layout.origins.size()) + " panels");
    SheetRender s;
    s.layout = layout;
    s.image = Image(layout.width, layout.height);
    const glm::dvec3 bg = sheet.background;
    for (int y = 0; y < layout.height; ++y)
        for (int x = 0; x < layout.width; ++x) {
            float* q = s.image.at(x, y);
            q[0] = float(bg.r), q[1] = float(bg.g), q[2] = float(bg.b), q[3] = 1.0f;
        }
    const int pw = layout.panelWidth, ph = layout.panelHeight;
    for (std::size_t i = 0; i < panelImages.size(); ++i) {
        const Image& p = panelImages[i];
        if (p.width != pw || p.height != ph)
            throw RenderError("figure sheet: panel " + std::to_string(i) + " is " + std::to_string(p.width) + "x" +
                              std::to_string(p.height) + ", not " + std::to_string(pw) + "x" + std::to_string(ph));
        const glm::ivec2 o = layout.origins[i];
        for (int y = 0; y < ph; ++y)  // panel row y (bottom-up) is the sheet's top-down row o.y + ph-1-y
            for (int x = 0; x < pw; ++x) {
                const float* a = p.at(x, y);
                float* q = s.image.at(o.x + x, layout.height - 1 - (o.y + ph - 1 - y));
                // Over the sheet's background: an opaque panel is copied as it is.
                for (int c = 0; c < 3; ++c) q[c] = a[c] + (1.0f - a[3]) * float(bg[c]);
                q[3] = 1.0f;
            }
    }
    Canvas canvas(s.image);
    const double px = layout.textPx;
    const double inset = std::max(2.0, std::round(0.35 * px));
    for (std::size_t i = 0; i < panelImages.size() && sheet.letters; ++i) {
        PlacedText t;
        t.text = panelLetter(int(i), sheet.letterStyle);
        t.sizePx = px;
        t.bold = true;
        t.extent = measureText(t.text, px, true);
        const glm::dvec2 o(layout.origins[i]);
        t.pos = {o.x + inset, o.y + inset + t.extent.ascent};
        // The tone is chosen against what lies under the letter in the panel itself.
        const double lum = boxLuminance(panelImages[i], t.boxLo() - o, t.boxHi() - o, bg);
        canvas.text(t.text, t.pos, px, inkFor(lum), true);
        s.letters.push_back(t);
    }
    const double bgLum = 0.2126 * bg.r + 0.7152 * bg.g + 0.0722 * bg.b;
    for (std::size_t i = 0; i < sheet.panels.size() && layout.captionHeight > 0; ++i) {
        if (sheet.panels[i].caption.empty()) continue;
        PlacedText t;
        t.text = sheet.panels[i].caption;
        fitCaption(t, px, 0.96 * pw);
        const glm::dvec2 o(layout.origins[i]);
        const double left = o.x + std::max(0.0, (pw - t.extent.width) / 2);
        t.pos = {left, o.y + ph + (layout.captionHeight + t.extent.ascent - t.extent.descent) / 2};
        canvas.text(t.text, t.pos, t.sizePx, inkFor(bgLum));
        s.captions.push_back(t);
    }
    return s;
}

} // namespace halo
