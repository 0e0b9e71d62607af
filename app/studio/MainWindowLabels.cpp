// The main window's label map: File > Open label map, the Labels dock's Open, --labels at start.
#include "MainWindow.h"

#include "SceneModel.h"
#include "StudioSettings.h"

#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QStatusBar>

#include "halo/Error.h"

namespace studio {

bool MainWindow::openLabels(const QString& path) {
    const auto& vol = model_->volume();
    if (!vol) return false;
    std::shared_ptr<halo::LabelMap> labels;
    if (!runWithProgress(tr("Opening %1").arg(QFileInfo(path).fileName()),
                         [&](const Progress& progress) { labels = loadLabelDocument(path, *vol, progress); }))
        return false;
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
