// File ▸ Export figure…: the dialog (with the export's frame shown in the view while it is open),
// the render on the worker with progress and Cancel, and closing the window during an export.
// Exporting leaves the scene as it is: no undo step, not marked modified.
#include "MainWindow.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>
#include <cmath>

#include "HaloView.h"
#include "SceneModel.h"
#include "StudioSettings.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/SceneIO.h"

namespace studio {

FrameResultPtr MainWindow::waitForExport(quint64 id, const QString& label) {
    RenderService* rs = view_->service();
    // Not modal: a window blocked by a modal dialog never gets its close request (Qt drops it),
    // so the editors are disabled instead and closeEvent can ask what to do.
    QProgressDialog dlg(label, tr("Cancel"), 0, 1000, this);
    dlg.setWindowModality(Qt::NonModal);
    dlg.setMinimumDuration(500);
    dlg.setAutoReset(false);
    dlg.setAutoClose(false);
    QList<QWidget*> disabled;
    for (QWidget* w : findChildren<QWidget*>(Qt::FindDirectChildrenOnly))
        if (!w->isWindow() && w->isEnabled()) {
            w->setEnabled(false);
            disabled << w;
        }
    exporting_ = true;
    QEventLoop loop;
    FrameResultPtr result;
    const auto c1 = connect(rs, &RenderService::frameReady, &loop, [&](const FrameResultPtr& r) {
        if (r->id != id) return;
        result = r;
        loop.quit();
    });
    const auto c2 = connect(rs, &RenderService::progress, &dlg, [&](quint64 pid, FrameKind, double f) {
        if (pid == id) dlg.setValue(int(f * 1000));
    });
    connect(&dlg, &QProgressDialog::canceled, rs, &RenderService::cancelExport);
    loop.exec();
    disconnect(c1);
    disconnect(c2);
    dlg.close();
    exporting_ = false;
    for (QWidget* w : disabled) w->setEnabled(true);
    if (closeAfterExport_) QTimer::singleShot(0, this, &QWidget::close);  // after the caller has written the file
    return result;
}

void MainWindow::askToCancelExportAndClose() {
    QMessageBox box(QMessageBox::Question, tr("Export running"),
                    tr("A figure is being exported. Cancel the export and close Halo Studio?"), QMessageBox::NoButton, this);
    box.setObjectName("CloseDuringExport");
    QPushButton* cancel = box.addButton(tr("Cancel export and close"), QMessageBox::DestructiveRole);
    QPushButton* keep = box.addButton(tr("Keep exporting"), QMessageBox::RejectRole);
    box.setDefaultButton(keep);
    box.exec();
    if (box.clickedButton() != cancel) return;
    closeAfterExport_ = true;
    // An export that ended while the question was open is written all the same.
    view_->service()->cancelExport();
}

bool MainWindow::exportFigure(const ExportOptions& o, QString* error) {
    halo::Scene s = model_->scene();
    s.width = o.width;
    s.height = o.height;
    s.render.transparentBackground = o.transparent;
    auto fail = [&](const QString& m) {
        if (error) *error = m;
        else if (!closeAfterExport_) showError(tr("Export figure"), m);
        return false;
    };
    if (!view_->ready()) return fail(view_->contextError());
    if (!model_->volume()) return fail(tr("there is no volume to render"));
    // The figure renders on the render worker at its own size, whatever the window's; the view
    // keeps showing its last frame meanwhile.
    RenderService* rs = view_->service();
    const FrameResultPtr result = waitForExport(rs->requestExport(s, o.width, o.height, o.layers),
                                                tr("Rendering the figure (%1×%2)").arg(o.width).arg(o.height));
    if (result->cancelled) return fail(tr("Cancelled"));
    if (!result->error.isEmpty()) return fail(result->error);
    try {
        halo::ImageWriteOptions w;
        w.bits = o.bits;
        w.alpha = o.transparent;
        w.dpi = o.dpi;
        w.sceneJson = halo::sceneToJson(s, QFileInfo(o.path).absolutePath().toStdString());
        if (o.layers) halo::writeLayeredImage(o.path.toStdString(), result->layers, w.sceneJson, w.dpi);
        else halo::writeImage(o.path.toStdString(), result->image, w);
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
    statusBar()->showMessage(tr("Exported %1 (%2×%3, %4 s)").arg(o.path).arg(o.width).arg(o.height)
                                 .arg(result->stats.milliseconds / 1000.0, 0, 'f', 1), 8000);
    return true;
}

void MainWindow::exportFigureInteractive() {
    ExportOptions o = lastExport_;
    const halo::Scene& s = model_->scene();
    // The view's aspect at the last used scale (the longer side of the last export, or of the
    // scene's output size).
    const int longSide = std::max(lastExport_.path.isEmpty() ? std::max(s.width, s.height)
                                                             : std::max(lastExport_.width, lastExport_.height), 16);
    const double a = view_->aspect();
    o.width = a >= 1 ? longSide : std::max(1, int(std::lround(longSide * a)));
    o.height = a >= 1 ? std::max(1, int(std::lround(longSide / a))) : longSide;
    o.transparent = s.render.transparentBackground;
    if (o.path.isEmpty()) {
        const QString base = documentPath_.isEmpty() ? lastFolder("figure") + "/figure" : documentPath_.chopped(5);
        o.path = base + ".png";
    }
    // The print fields carry over from one session to the next.
    QSettings settings;
    o.dpi = settings.value("export/dpi", 300).toDouble();
    o.unit = settings.value("export/unit").toString() == "in" ? PrintUnit::Inches : PrintUnit::Millimetres;
    o.keepAspect = settings.value("export/keepAspect", true).toBool();
    ExportDialog dlg(o, view_->aspect(), this);
    // The view marks what the figure will show, as the size changes.
    connect(&dlg, &ExportDialog::sizeChanged, view_, &HaloView::setExportFrame);
    view_->setExportFrame(dlg.pixelSize());
    const bool accepted = dlg.exec() == QDialog::Accepted;
    view_->setExportFrame({});
    if (!accepted) return;
    o = dlg.options();
    lastExport_ = o;
    rememberFolder("figure", o.path);
    settings.setValue("export/dpi", o.dpi);
    settings.setValue("export/unit", o.unit == PrintUnit::Inches ? "in" : "mm");
    settings.setValue("export/keepAspect", o.keepAspect);
    // The scene's own output size (halo-render's default) stays: an export is no edit.
    exportFigure(o);
}

} // namespace studio
