// The main window's start: the file, template, dock and tool given on the command line, the
// export and screenshot modes (--export, --screenshot), and the offer to restore an autosave.
#include "MainWindow.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QPixmap>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <iostream>

#include "HaloView.h"
#include "SceneModel.h"
#include "halo/Error.h"
#include "halo/Scene.h"
#include "halo/VolumeIO.h"

namespace studio {

QString MainWindow::startHint() const {
    return tr("Open a scan (Ctrl+O or drop a file), pick a template from the Templates menu, then press F "
              "and click the image to place a focus.");
}

void MainWindow::startup() {
    bool ok = false;
    if (!opt_.file.isEmpty()) {
        const QString path = opt_.file;
        const FileKind kind = classifyFile(path);
        if (kind == FileKind::Preset) opt_.templateName = path;
        else ok = openAs(path, kind, styleForNewScan(demoDocument(8).scene, true));
    }
    if (!ok) {
        try {
            setDocument(demoDocument(opt_.demoSize), {});
        } catch (const halo::Error& e) {
            showError(tr("Demo"), QString::fromStdString(e.what()));
        }
    }
    if (ok && !opt_.orient.isEmpty()) {
        const std::string code = opt_.orient.toStdString();
        model_->edit(tr("Orientation %1").arg(opt_.orient), [&](halo::Scene& s) { s.volume.orientation = code; });
        model_->undoStack()->setClean();
    }
    if (!opt_.labels.isEmpty()) {
        openLabels(opt_.labels);
        model_->undoStack()->setClean();
    }
    if (!opt_.templateName.isEmpty()) {
        applyTemplate(opt_.templateName);
        model_->undoStack()->setClean();
    }
    if (opt_.halo >= 0) model_->setCurrentHalo(opt_.halo);
    if (opt_.focusTool) view_->setTool(HaloView::Tool::Focus);
    if (!opt_.dock.isEmpty()) {
        if (QDockWidget* d = dock(opt_.dock)) {
            d->show();
            d->raise();
        } else {
            showError(tr("Dock"), tr("There is no dock named '%1'.").arg(opt_.dock));
        }
    }
    if (opt_.focusClick.x() >= 0) {
        // Needs the view's final size: after the layout has settled.
        QTimer::singleShot(50, this, [this] {
            view_->placeFocusAt({opt_.focusClick.x() * view_->width(), opt_.focusClick.y() * view_->height()});
            model_->undoStack()->setClean();
        });
    }
    if (ok) showHint_ = false;  // a file opened from the command line: the user knows how to start
    if (showHint_) statusBar()->showMessage(startHint());
    if (!opt_.exportPath.isEmpty()) {
        QTimer::singleShot(0, this, [this] {
            ExportOptions ex;
            ex.path = opt_.exportPath;
            ex.width = opt_.exportSize.isValid() ? opt_.exportSize.width() : model_->scene().width;
            ex.height = opt_.exportSize.isValid() ? opt_.exportSize.height() : model_->scene().height;
            ex.bits = 8;
            ex.dpi = opt_.exportDpi;
            ex.transparent = model_->scene().render.transparentBackground;
            // Scripted, nobody sees the view's notice: say it where the script's output goes.
            const auto& v = model_->volume();
            if (v && !halo::sceneOrientationKnown(model_->scene(), *v))
                std::cerr << "halo-studio: warning: " << model_->scene().volume.path
                          << " stores no orientation; "
                          << halo::orientationCode(halo::sceneAxes(model_->scene(), *v))
                          << " was assumed and the figure may be mirrored (give --orient, e.g. LPI)\n";
            QString err;
            const bool ok = exportFigure(ex, &err);
            if (!ok) std::cerr << "halo-studio: export: " << err.toStdString() << "\n";
            else std::cerr << "halo-studio: exported " << ex.path.toStdString() << " (" << ex.width << "x" << ex.height << ")\n";
            model_->undoStack()->setClean();  // quit without asking
            QApplication::exit(ok ? 0 : 1);
        });
    } else if (!opt_.screenshot.isEmpty()) {
        connect(view_, &HaloView::refinedFrameShown, this, [this] {
            if (!model_->interacting()) QTimer::singleShot(300, this, [this] { takeScreenshot(true); });
        });
        // A frame that fails, or never comes: save what there is and report it in the exit code.
        connect(view_, &HaloView::errorOccurred, this, [this] { QTimer::singleShot(300, this, [this] { takeScreenshot(false); }); });
        QTimer::singleShot(240 * 1000, this, [this] { takeScreenshot(false); });
    } else if (opt_.offerRestore) {
        offerAutosaveRestore();
    }
}

void MainWindow::takeScreenshot(bool refined) {
    if (screenshotTaken_) return;
    if (refined && (!view_->refined() || view_->busy())) return;  // a newer edit came in between
    screenshotTaken_ = true;
    const QPixmap shot = grab();
    const bool ok = shot.save(opt_.screenshot);
    if (!ok) std::cerr << "halo-studio: cannot write the screenshot " << opt_.screenshot.toStdString() << "\n";
    if (!refined) std::cerr << "halo-studio: the screenshot shows no full frame\n";
    else std::cerr << "halo-studio: screenshot of the frame " << frameLabel_->text().toStdString() << "\n";
    model_->undoStack()->setClean();  // quit without asking
    QApplication::exit(ok && refined ? 0 : 1);
}

} // namespace studio
