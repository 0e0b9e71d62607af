// halo-render: renders a scene (or the built-in demo) headless and writes the figure.
// Exit codes: 0 success, 2 usage error, 3 input cannot be read, 4 rendering failure.
#include "halo/SceneSetup.h"

#include "halo/AnnotatedRender.h"
#include "halo/Callouts.h"
#include "halo/Context.h"
#include "halo/CpuReference.h"
#include "halo/Error.h"
#include "halo/FigureSvg.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/Renderer.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/TiledRender.h"
#include "halo/TransferFunctionIO.h"
#include "halo/TurntableRender.h"
#include "halo/VolumeIO.h"

#include "CliAnimation.h"
#include "CliOptions.h"
#include "CliSheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <optional>
#include <string>


namespace {

using namespace cli;

halo::ImageWriteOptions writeOptions(const Args& a, const halo::Scene& scene) {
    halo::ImageWriteOptions wo;
    wo.bits = a.bits;
    wo.alpha = scene.render.transparentBackground;
    wo.sceneJson = halo::sceneToJson(scene);
    wo.dpi = a.print.dpi;  // --dpi, or 300 with a print size; 0: none
    wo.cmykProfile = a.cmyk;
    return wo;
}


// A figure beyond one tile: rendered tile by tile and written band by band, so neither the GL
// targets nor the image ever hold the whole figure. Nothing is left behind if it fails.
int renderTiledToFile(const Args& a, const halo::Scene& scene, halo::Renderer& r, const halo::TileLayout& tl,
                      const std::function<bool(double)>& progress, const halo::AnnotationLayout* annotations) {
    if (!a.quiet)
        std::cerr << "rendering " << scene.width << "x" << scene.height << " in " << tl.columns << "x" << tl.rows
                  << " tiles of " << tl.core << " pixels (+" << tl.margin << " for the halos' reach)\n";
    try {
        halo::ImageWriter w(a.out, scene.width, scene.height, writeOptions(a, scene));
        halo::TileOptions to;
        to.maxTile = a.tile;
        to.progress = progress;
        int bandTop = 0;  // the band's first row from the figure's top, where its annotations start
        halo::renderTiled(r, scene, scene.width, scene.height, to, [&](const halo::Image& band) {
            if (annotations) {
                halo::Image drawn = band;
                halo::Canvas c(drawn, bandTop);
                halo::drawAnnotations(c, *annotations);
                w.writeBand(drawn);
            } else {
                w.writeBand(band);
            }
            bandTop += band.height;
        });
        w.finish();
        if (!a.saveScene.empty()) halo::writeSceneFile(a.saveScene, scene);
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kRender;
    }
    if (!a.quiet) std::cerr << "wrote " << a.out << "\n";
    return 0;
}

// --layers: the figure's layers (Layers.h) in one file.
int renderLayersToFile(const Args& a, const halo::Scene& scene, halo::Renderer& r,
                       const std::function<bool(double)>& progress, const halo::AnnotationLayout* annotations,
                       int supersample) {
    try {
        halo::TileOptions to;
        to.maxTile = a.tile;
        to.progress = progress;
        to.supersample = supersample;  // every layer alike, so they still composite to the flat figure
        std::vector<halo::Layer> layers = halo::renderLayers(r, scene, scene.width, scene.height, to);
        if (annotations) layers.push_back({"Annotations", halo::annotationLayer(*annotations)});
        halo::writeLayeredImage(a.out, layers, halo::sceneToJson(scene), a.print.dpi);
        if (!a.saveScene.empty()) halo::writeSceneFile(a.saveScene, scene);
        if (!a.quiet) {
            std::cerr << "wrote " << a.out << ":";
            for (const auto& l : layers) std::cerr << " [" << l.name << "]";
            std::cerr << "\n";
        }
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kRender;
    }
    return 0;
}


// --callouts: the named (or visible) labels' callouts replace the scene's; a label the scene
// already anchors keeps its anchor (a re-render after a camera change keeps it on the structure).
void setCallouts(halo::Scene& scene, const std::string& list, const halo::Volume& v, const halo::LabelMap& labels) {
    std::vector<halo::Callout> cs = halo::calloutsFor(list, v, scene, labels);
    if (cs.empty()) std::cerr << "halo-render: warning: --callouts visible: no label shows in this view\n";
    for (halo::Callout& c : cs)
        for (const halo::Callout& old : scene.annotations.callouts)
            if (old.anchored && halo::resolveLabel(labels, old.name, old.value) == labels.indexOfValue(c.value)) c = old;
    scene.annotations.callouts = cs;
}

// The scene's callouts placed and laid out into `l` (after layoutAnnotations), notes printed.
void addCallouts(halo::Scene& scene, const halo::Volume& v, const halo::LabelMap* labels, halo::AnnotationLayout& l) {
    std::vector<std::string> notes;
    if (labels && !scene.annotations.callouts.empty()) halo::placeAndLayoutCallouts(scene, v, *labels, l, notes);
    else if (!scene.annotations.callouts.empty()) notes.push_back("the scene's callouts are left out: no label map is loaded");
    notes.insert(notes.end(), l.notes.begin(), l.notes.end());
    for (const auto& n : notes) std::cerr << "halo-render: warning: " << n << "\n";
}


// --info and --label-info: print what a file holds.
int printInfo(const Args& a) {
    try {
        if (!a.listSeries.empty()) {
            std::vector<std::string> notes;
            const auto list = halo::listDicomSeries(a.listSeries, &notes);
            std::cout << a.listSeries << ": " << list.size() << " series\n" << halo::formatDicomSeries(list);
            for (const auto& n : notes) std::cout << "note: " << n << "\n";
        } else if (!a.labelInfo.empty()) {
            halo::LabelLoadOptions lo;
            lo.tables = a.labelTables;
            std::cout << halo::formatLabelInfo(halo::loadLabelMap(a.labelInfo, lo));
        } else {
            halo::VolumeInfo info;
            const halo::Volume v = halo::loadVolume(a.info, {}, &info);
            std::cout << halo::formatVolumeInfo(v, info);
        }
        return 0;
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kInput;
    }
}


// A guessed orientation says so once: a mirrored figure would otherwise look as certain as one
// from a DICOM series (not with --orient, nor for a scene that sets "orientation").
void warnIfOrientationAssumed(const halo::Scene& scene, const halo::Volume& volume) {
    if (halo::sceneOrientationKnown(scene, volume)) return;
    std::cerr << "halo-render: warning: " << std::filesystem::path(scene.volume.path).filename().string()
              << " stores no orientation; " << halo::orientationCode(halo::sceneAxes(scene, volume))
              << " assumed, so left/right and front/back may be mirrored: give --orient (e.g. --orient LPI) "
                 "or set it in the studio\n";
}


// --turntable: the frames to an MP4 or an image sequence, each as the still of its pose.
int renderTurntableToFile(const Args& a, const halo::Scene& scene, halo::Renderer& r, const halo::Turntable& t,
                          int supersample) {
    halo::TurntableOutput out;
    out.supersample = halo::untiledSupersample(scene, scene.width, scene.height, supersample, a.tile);
    out.path = a.out;
    out.image = writeOptions(a, scene);
    out.progress = [&](int done, int n) {
        if (!a.quiet) std::cerr << "  frame " << done << " of " << n << "\r" << std::flush;
        return true;
    };
    try {
        if (!halo::isVideoPath(a.out)) std::filesystem::create_directories(std::filesystem::path(a.out).parent_path());
        halo::renderTurntable(r, scene, t, out);
        if (!a.saveScene.empty()) halo::writeSceneFile(a.saveScene, scene);
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kRender;
    } catch (const std::filesystem::filesystem_error& e) {
        std::cerr << "halo-render: " << a.out << ": " << e.what() << "\n";
        return kRender;
    }
    if (!a.quiet) {
        std::cerr << "wrote " << t.frames << " frames (";
        if (t.keys.empty()) std::cerr << t.degrees << " degrees about " << t.axis;
        else std::cerr << t.keys.size() << " camera keys";
        if (!t.sweeps.empty()) std::cerr << ", " << t.sweeps.size() << " halo sweep" << (t.sweeps.size() > 1 ? "s" : "");
        std::cerr << ") to " << a.out << "\n";
    }
    return 0;
}


// The figure (flat, tiled, layers or turntable) of a scene whose inputs are loaded; its
// annotations laid out and drawn, the SVG beside it (--svg).
int renderFigure(const Args& a, halo::Scene& scene, const std::shared_ptr<halo::Volume>& volume,
                 const std::shared_ptr<halo::LabelMap>& labels, const halo::Turntable& animation) {
    auto log = [&](const std::string& s) { if (!a.quiet) std::cerr << s << "\n"; };
    // A figure is an export: auto reconstruction becomes smooth on thick slices and where a voxel
    // spans a few pixels (Scene.h).
    scene.render.reconstruction = halo::resolveExportReconstruction(
        scene.render.reconstruction, *volume, halo::voxelPixels(scene.camera, *volume, scene.width, scene.height));
    // And halo figures below the reference size render at twice the size, box-downsampled: the
    // halo lines as smooth as in a large export (exportSupersample, Scene.h).
    const int supersample = a.supersample > 0 ? a.supersample : halo::exportSupersample(scene, scene.width, scene.height);
    try {
        halo::Image img;
        int lastTenth = -1;
        auto progress = [&](double f) {
            const int tenth = int(f * 10);
            if (!a.quiet && tenth != lastTenth) {
                std::cerr << "  rendering " << tenth * 10 << "%\r" << std::flush;
                lastTenth = tenth;
            }
            return true;
        };
        if (a.cpu) {
            log("rendering with the CPU reference (double precision)");
            halo::CpuRenderOptions o;
            o.progress = progress;
            o.labels = labels.get();
            o.supersample = supersample;
            img = halo::renderCpuReference(*volume, scene, scene.width, scene.height, o);
            if (scene.annotations.any() || !a.svg.empty()) {
                halo::AnnotationInputs in;
                in.orientationKnown = halo::sceneOrientationKnown(scene, *volume);
                in.preview = &img;
                halo::AnnotationLayout l = halo::layoutAnnotations(scene, scene.width, scene.height, in);
                addCallouts(scene, *volume, labels.get(), l);
                if (!a.svg.empty()) halo::writeFigureSvg(a.svg, img, l, writeOptions(a, scene));
                halo::Canvas c(img);
                halo::drawAnnotations(c, l);
            }
        } else {
            auto ctx = halo::createHeadlessContext(a.context);
            log("context: " + ctx->description());
            halo::Renderer r(ctx->loader());
            int lastUpload = -1;
            if (!a.quiet)  // a large volume takes seconds to convert and upload, its gradients more
                r.setUploadProgress([&](const char* what, double f) {
                    const int tenth = int(f * 10) + (std::string(what) == "gradients" ? 100 : 0);
                    if (tenth != lastUpload) std::cerr << "  " << what << " " << int(f * 100) << "%\r" << std::flush;
                    lastUpload = tenth;
                });
            r.setVolume(volume);
            if (r.volumeBricks() > 1)
                log("volume held as " + std::to_string(r.volumeBricks()) + " textures of each kind (GL limit " +
                    std::to_string(r.max3DTextureSize()) + " per axis, HALO_TEXTURE_BUDGET_MB for the budget)");
            r.setLabels(labels);
            if (a.turntable) {
                if (scene.annotations.any()) std::cerr << "halo-render: warning: animation frames carry no annotations (scale bar, letters, callouts)\n";
                return renderTurntableToFile(a, scene, r, animation, supersample);
            }
            std::optional<halo::AnnotationLayout> ann;
            if (scene.annotations.any() || !a.svg.empty()) {
                try {
                    ann = halo::planAnnotations(r, scene, scene.width, scene.height, halo::sceneOrientationKnown(scene, *volume));
                } catch (const halo::InputError& e) {
                    std::cerr << "halo-render: " << e.what() << "\n";
                    return kUsage;
                }
                addCallouts(scene, *volume, labels.get(), *ann);
            }
            const halo::AnnotationLayout* annotations = ann ? &*ann : nullptr;
            if (a.layers) return renderLayersToFile(a, scene, r, progress, annotations, supersample);
            const halo::TileLayout tl = halo::tileLayout(scene, scene.width, scene.height, a.tile);
            if (tl.tiled() && !a.svg.empty()) {
                std::cerr << "halo-render: --svg: a figure beyond one tile (--tile " << a.tile << ") is written in bands; render it within one tile\n";
                return kUsage;
            }
            if (tl.tiled()) {
                if (a.supersample > 1) std::cerr << "halo-render: warning: --supersample: a figure beyond one tile is not supersampled\n";
                return renderTiledToFile(a, scene, r, tl, progress, annotations);
            }
            halo::RenderOptions o;
            o.progress = progress;
            o.supersample = halo::untiledSupersample(scene, scene.width, scene.height, supersample, a.tile);
            const halo::FrameStats st = r.render(scene, scene.width, scene.height, o);
            log("rendered " + std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                (st.supersample > 1 ? " (supersampled " + std::to_string(st.supersample) + "x)" : std::string()) + ": " +
                std::to_string(st.slices) + " slices, " + std::to_string(st.generations - st.skippedGenerations) +
                " halo generations (" + std::to_string(st.skippedGenerations) + " skipped: seeds unchanged), " +
                std::to_string(int(st.milliseconds)) + " ms");
            img = r.readImage();
            if (!a.svg.empty()) halo::writeFigureSvg(a.svg, img, *annotations, writeOptions(a, scene));
            if (annotations) {
                halo::Canvas c(img);
                halo::drawAnnotations(c, *annotations);
            }
        }
        try {
            halo::writeImage(a.out, img, writeOptions(a, scene));
            if (!a.saveScene.empty()) halo::writeSceneFile(a.saveScene, scene);
        } catch (const halo::InputError& e) {
            std::cerr << "halo-render: " << e.what() << "\n";
            return kRender;
        }
        log("wrote " + a.out + (a.svg.empty() ? "" : " and " + a.svg));
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kRender;
    }
    return 0;
}


} // namespace


int main(int argc, char** argv) {
    Args a;
    try {
        a = parseArgs(argc, argv);
    } catch (const UsageError& e) {
        std::cerr << "halo-render: " << e.msg << "\n";
        return kUsage;
    }
    if (a.help) { std::cout << helpText(); return 0; }
    auto log = [&](const std::string& s) { if (!a.quiet) std::cerr << s << "\n"; };
    if (a.listParameters) { std::cout << halo::parametersMarkdown(); return 0; }
    if (a.listPresets) {
        for (const auto& n : halo::builtinPresetNames()) {
            const auto p = halo::builtinPreset(n);
            std::cout << n << "\t" << p.description << "\n";
        }
        return 0;
    }
    if (!a.info.empty() || !a.labelInfo.empty() || !a.listSeries.empty()) return printInfo(a);
    if (!a.sheet.empty()) return runSheet(a, writeOptions(a, halo::Scene{}));

    // Inputs: everything is read and validated before any rendering starts.
    halo::Scene scene;
    halo::ReadReport report;
    std::shared_ptr<halo::Volume> volume;
    std::shared_ptr<halo::LabelMap> labels;
    halo::Turntable animation;  // with --turntable or --animation: checked against the scene
    std::optional<halo::TransferFunctionPreset> tf;  // --tf-import
    try {
        if (!a.scene.empty()) scene = halo::readSceneFile(a.scene, &report);
        else if (a.volume.empty()) scene = halo::builtinScene("demo", &report);  // the demo figure
        for (const auto& w : report.warnings) std::cerr << "halo-render: warning: " << w << "\n";
        if (!a.volume.empty()) {
            scene.volume.builtin.clear();
            scene.volume.path = a.volume;
            scene.volume.series.clear();  // the scene's pick was in its own data
            scene.volume.downsample = 1;  // likewise its downsampling; --downsample sets one
            report.hasTransferFunction = false;
        }
        if (!a.series.empty()) {
            if (scene.volume.path.empty()) throw halo::InputError("--series needs DICOM data (--volume or the scene's)");
            scene.volume.series = halo::pickDicomSeries(scene.volume.path, a.series);
        }
        if (!a.preset.empty()) {
            halo::applyPreset(scene, halo::loadPreset(a.preset));
        }
        applyOverrides(a, scene, report);
        if (!a.tfImport.empty())  // read and picked before the volume loads, applied through its range after
            tf = halo::pickTransferFunction(halo::readTransferFunctionFile(a.tfImport), a.tfPreset, a.tfImport);
        if (!a.cmyk.empty()) halo::checkCmykProfile(a.cmyk);  // before rendering, not after
        log(scene.volume.path.empty() ? "loading the built-in demo volume (" + std::to_string(scene.volume.demoSize) + "^3)"
                                      : "loading " + scene.volume.path);
        std::string notes;
        int lastPct = -1;
        volume = halo::loadSceneVolume(scene.volume, [&](double f) {
            const int pct = int(f * 100);
            if (!a.quiet && pct / 10 != lastPct / 10) { std::cerr << "  loading " << pct << "%\r" << std::flush; lastPct = pct; }
            return true;
        }, &notes);
        if (!notes.empty()) log(notes);
        if (scene.labels.any()) {
            log("loading labels " + scene.labels.path);
            std::string labelNotes;
            labels = halo::loadSceneLabels(scene.labels, *volume, {}, &labelNotes);
            if (!labelNotes.empty()) log(labelNotes);
        }
        for (const auto& w : halo::labelWarnings(scene, labels.get())) std::cerr << "halo-render: warning: " << w << "\n";
        halo::completeScene(scene, report, *volume);
        if (tf) {  // after the scene and the template: the user's import stays
            std::vector<std::string> tfNotes;
            halo::applyTransferFunction(*tf, *volume, scene, &tfNotes, a.tfImport);
            log("transfer function '" + tf->name + "' from " + a.tfImport);
            for (const auto& n : tfNotes) log("  note: " + n);
        }
        // A template's focus (at the volume's centre) starts on what the view shows, as in the studio.
        if (!a.preset.empty() && halo::placeFocusAtViewCentre(scene, *volume)) log("focus placed on the structure at the view's centre");
        warnIfOrientationAssumed(scene, *volume);
        if (!a.callouts.empty() && !labels) {
            std::cerr << "halo-render: --callouts needs labels: " << (a.scene.empty() ? "--labels FILE" : a.scene + " has no label map; give --labels FILE") << "\n";
            return kUsage;
        }
        if (!a.callouts.empty()) setCallouts(scene, a.callouts, *volume, *labels);
        if (a.turntable) animation = animationForRun(*a.turntable, a.animation, a.sweeps, scene, *volume);
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kInput;
    }

    return renderFigure(a, scene, volume, labels, animation);
}
