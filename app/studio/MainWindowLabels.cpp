// The main window's label map: File > Open label map, the Labels dock's Open, --labels at start.
#include "MainWindow.h"

#include "SceneModel.h"
#include "StudioSettings.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QProgressDialog>
#include <QStatusBar>

#include "halo/Error.h"

namespace studio {

bool MainWindow::openLabels(const QString& path) {
    const auto& vol = model_->volume();
    if (!vol) return false;
    QProgressDialog dlg(tr("Opening %1").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 1000, this);
    dlg.setWindowModality(Qt::WindowModal);
    dlg.setMinimumDuration(400);
    std::shared_ptr<halo::LabelMap> labels;
    QString failure;
    try {
        labels = loadLabelDocument(path, *vol, [&](double f) {
            dlg.setValue(int(f * 1000));
            QCoreApplication::processEvents();
            return !dlg.wasCanceled();
        });
    } catch (const halo::Cancelled&) {
        statusBar()->showMessage(tr("Cancelled"), 4000);
        return false;
    } catch (const std::exception& e) {
        failure = QString::fromStdString(e.what());
    }
    dlg.reset();
    dlg.close();
    if (!failure.isEmpty()) {
        showError(tr("Label map"), failure);
        return false;
    }
    const std::string p = labels->path;
    model_->setLabels(labels);
    model_->edit(tr("Open label map"), [&](halo::Scene& s) {
        s.labels.path = p;
        s.labels.tables.clear();
    });
    QStringList notes;
    for (const auto& n : labels->notes) notes << QString::fromStdString(n);
    statusBar()->showMessage(tr("%1 labels. %2").arg(labels->entries.size() - 1).arg(notes.join("; ")), 10000);
    if (QDockWidget* d = dock("labels")) {
        d->show();
        d->raise();
    }
    return true;
}

void MainWindow::openLabelsInteractive() {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open a label map"), lastFolder("labels"), labelFileFilter());
    if (p.isEmpty()) return;
    rememberFolder("labels", p);
    openLabels(p);
}

} // namespace studio
