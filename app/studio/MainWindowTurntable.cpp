// File ▸ Export turntable…: the scene turned frame by frame on the render worker, into an MP4 or
// a frame sequence (halo/TurntableRender.h), with progress and cancel.
#include "MainWindow.h"

#include <QFileInfo>
#include <QStatusBar>

#include "HaloView.h"
#include "SceneModel.h"
#include "StudioSettings.h"

namespace studio {

bool MainWindow::exportTurntable(const TurntableOptions& o, QString* error) {
    halo::Scene s = model_->scene();
    s.width = o.width;
    s.height = o.height;
    auto fail = [&](const QString& m) {
        if (error) *error = m;
        else if (!closeAfterExport_) showError(tr("Export turntable"), m);  // no message while closing
        return false;
    };
    if (!view_->ready()) return fail(view_->contextError());
    if (!model_->volume()) return fail(tr("there is no volume to render"));
    try {
        halo::validateAnimation(o.turntable, s);
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
    const FrameResultPtr result = waitForExport(view_->service()->requestTurntable(s, o.turntable, o.path),
                                                tr("Rendering %1 frames (%2×%3)").arg(o.turntable.frames).arg(o.width).arg(o.height));
    if (result->cancelled) return fail(tr("Cancelled (the frames written so far stay; an unfinished video is removed)"));
    if (!result->error.isEmpty()) return fail(result->error);
    statusBar()->showMessage(tr("Exported %1 (%2 frames, %3 s)").arg(o.path).arg(o.turntable.frames)
                                 .arg(result->stats.milliseconds / 1000.0, 0, 'f', 1), 8000);
    return true;
}

void MainWindow::exportTurntableInteractive() {
    TurntableOptions o = lastTurntable_;
    const halo::Scene& s = model_->scene();
    if (o.path.isEmpty()) {
        const QString base = documentPath_.isEmpty() ? lastFolder("figure") + "/turntable" : documentPath_.chopped(5) + "-turntable";
        o.path = base + ".mp4";
        o.width = (s.width + 1) / 2 * 2;  // even, as H.264 needs
        o.height = (s.height + 1) / 2 * 2;
    }
    o.camera = s.camera;  // a key added now is this view
    o.haloNames.clear();
    for (const halo::HaloParams& h : s.halos) o.haloNames << QString::fromStdString(h.name);
    TurntableDialog dlg(o, this);
    const bool accepted = dlg.exec() == QDialog::Accepted;
    o = dlg.options();
    if (!accepted) {
        lastTurntable_ = o;  // the keys added and the settings typed stay for the next time
        return;
    }
    lastTurntable_ = o;
    rememberFolder("figure", o.path);
    exportTurntable(o);
}

} // namespace studio
