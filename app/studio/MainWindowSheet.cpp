// File ▸ Export figure sheet…: the current scene as the base of every panel (as it is, without
// halos, with a template, from a standard view), rendered on the render worker through the same
// steps as halo-render --sheet (halo/SheetRender.h) and written as one image; optionally the
// sheet and the scene beside it, so halo-render --sheet renders the same figure again.
#include "MainWindow.h"

#include <QApplication>
#include <QFileInfo>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

#include "halo/Error.h"
#include "halo/SheetRender.h"

#include "HaloView.h"
#include "SceneModel.h"
#include "StudioSettings.h"

namespace studio {

bool MainWindow::exportSheet(const SheetOptions& o, QString* error) {
    auto fail = [&](const QString& m) {
        if (error) *error = m;
        else showError(tr("Export figure sheet"), m);
        return false;
    };
    if (!view_->ready()) return fail(view_->contextError());
    if (!model_->volume()) return fail(tr("there is no volume to render"));
    halo::SheetBase base;
    base.scene = model_->scene();
    // The current scene is complete: its transfer function and camera are the user's, so a view
    // panel turns the camera and keeps its zoom (as halo-render --view does with a scene file).
    base.report.hasTransferFunction = base.report.hasRotation = base.report.hasCameraSize = true;
    base.volume = model_->volume();
    base.labels = model_->labels();
    halo::SheetLayout layout;
    std::vector<halo::SheetPanelInput> panels;
    try {
        layout = halo::layoutSheet(o.sheet);
        panels = halo::prepareSheetPanels(o.sheet, tr("figure sheet").toStdString(), &base, layout);
    } catch (const halo::Error& e) {
        return fail(QString::fromStdString(e.what()));
    }
    halo::SheetRender sheet;
    QString renderError;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    statusBar()->showMessage(tr("Rendering %1 panels (%2×%3)…").arg(panels.size()).arg(layout.panelWidth).arg(layout.panelHeight));
    const bool rendered = view_->service()->runOnWorker(
        [&](halo::Renderer& r) { sheet = halo::renderSheet(r, o.sheet, layout, panels); }, &renderError);
    QApplication::restoreOverrideCursor();
    if (!rendered) return fail(renderError);
    try {
        halo::ImageWriteOptions wo;
        halo::applySheetPrint(o.sheet, wo);
        halo::writeImage(o.path.toStdString(), sheet.image, wo);
        if (!o.sheetPath.isEmpty()) {
            // The panels name the scene saved beside the sheet: the file stands on its own.
            const std::string scenePath = (o.sheetPath.chopped(5) + "-scene.json").toStdString();
            halo::writeSceneFile(scenePath, model_->scene());
            halo::FigureSheet saved = o.sheet;
            for (halo::SheetPanel& p : saved.panels) p.scene = scenePath;
            halo::writeSheetFile(o.sheetPath.toStdString(), saved);
        }
    } catch (const halo::Error& e) {
        return fail(QString::fromStdString(e.what()));
    }
    statusBar()->showMessage(tr("Exported %1 (%2×%3, %4 panels)").arg(o.path).arg(layout.width).arg(layout.height).arg(panels.size()), 8000);
    return true;
}

void MainWindow::exportSheetInteractive() {
    SheetOptions o = lastSheet_;
    if (o.path.isEmpty()) {
        const QString base = documentPath_.isEmpty() ? lastFolder("figure") + "/figure" : documentPath_.chopped(5);
        o.path = base + "-sheet.png";
        const halo::Scene& s = model_->scene();
        // Panels of the scene's aspect, at most 512 on the longer side.
        const double a = double(s.width) / std::max(1, s.height);
        o.sheet.panelWidth = a >= 1 ? 512 : std::max(16, int(std::lround(512 * a)));
        o.sheet.panelHeight = a >= 1 ? std::max(16, int(std::lround(512 / a))) : 512;
    }
    // The gutters in the scene's background colour: the panels and the space between them match.
    o.sheet.background = glm::dvec3(model_->scene().render.background);
    SheetDialog dlg(o, this);
    if (dlg.exec() != QDialog::Accepted) return;
    o = dlg.options();
    lastSheet_ = o;
    rememberFolder("figure", o.path);
    exportSheet(o);
}

} // namespace studio
