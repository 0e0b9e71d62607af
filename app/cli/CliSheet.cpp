// halo-render --sheet: every input is read and checked (exit 3) before anything renders; the
// panels render on one GL context, one after another (exit 4 if that or the write fails).
#include "CliSheet.h"

#include "halo/Context.h"
#include "halo/Error.h"
#include "halo/Renderer.h"
#include "halo/SceneIO.h"
#include "halo/SheetRender.h"
#include "halo/VolumeIO.h"

#include <filesystem>
#include <iostream>

namespace cli {

namespace {

bool isTiff(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    return ext == ".tif" || ext == ".tiff" || ext == ".TIF" || ext == ".TIFF";
}

// The scene panels without their own start from: what a plain run would render, before its
// volume is loaded (halo_render.cpp's input steps, without the output size).
halo::SheetBase baseScene(const Args& a) {
    halo::SheetBase b;
    if (!a.scene.empty()) b.scene = halo::readSceneFile(a.scene, &b.report);
    else if (a.volume.empty()) b.scene = halo::builtinScene("demo", &b.report);
    for (const auto& w : b.report.warnings) std::cerr << "halo-render: warning: " << w << "\n";
    b.report.warnings.clear();
    if (!a.volume.empty()) {
        b.scene.volume.builtin.clear();
        b.scene.volume.path = a.volume;
        b.scene.volume.series.clear();
        b.report.hasTransferFunction = false;
    }
    if (!a.series.empty()) {
        if (b.scene.volume.path.empty()) throw halo::InputError("--series needs DICOM data (--volume or the scene's)");
        b.scene.volume.series = halo::pickDicomSeries(b.scene.volume.path, a.series);
    }
    if (!a.preset.empty()) halo::applyPreset(b.scene, halo::loadPreset(a.preset));
    applyOverrides(a, b.scene, b.report);
    return b;
}

} // namespace

int runSheet(const Args& a, halo::ImageWriteOptions write) {
    auto log = [&](const std::string& s) { if (!a.quiet) std::cerr << s << "\n"; };
    auto warn = [](const std::string& s) { std::cerr << "halo-render: warning: " << s << "\n"; };
    halo::FigureSheet sheet;
    halo::SheetLayout layout;
    std::vector<halo::SheetPanelInput> panels;
    try {
        halo::ReadReport report;
        sheet = halo::readSheetFile(a.sheet, &report);
        for (const auto& w : report.warnings) warn(w);
        if (!sheet.cmykProfile.empty() && !isTiff(a.out))
            throw halo::InputError(a.sheet + ": $.print.cmykProfile: a CMYK separation is written to TIFF only, not '" + a.out + "'");
        layout = halo::layoutSheet(sheet);
        const halo::SheetBase base = baseScene(a);
        panels = halo::prepareSheetPanels(sheet, a.sheet, &base, layout, log, warn);
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kInput;
    }
    try {
        auto ctx = halo::createHeadlessContext(a.context);
        log("context: " + ctx->description());
        halo::Renderer r(ctx->loader());
        halo::SheetRender s;
        try {
            s = halo::renderSheet(r, sheet, layout, panels, [&](int i, int n) {
                log("panel " + std::to_string(i + 1) + " of " + std::to_string(n) + " " +
                    halo::panelLetter(i, halo::LetterStyle::Parenthesised) + ": " + panels[i].what + ", " +
                    std::to_string(layout.panelWidth) + "x" + std::to_string(layout.panelHeight));
            }, warn);
        } catch (const halo::InputError& e) {  // a panel's scale bar that does not fit
            std::cerr << "halo-render: " << a.sheet << ": " << e.what() << "\n";
            return kInput;
        }
        halo::applySheetPrint(sheet, write);
        halo::writeImage(a.out, s.image, write);
        log("wrote " + a.out + " (" + std::to_string(layout.width) + "x" + std::to_string(layout.height) + ", " +
            std::to_string(layout.columns) + "x" + std::to_string(layout.rows) + " panels)");
    } catch (const halo::Error& e) {
        std::cerr << "halo-render: " << e.what() << "\n";
        return kRender;
    }
    return 0;
}

} // namespace cli
