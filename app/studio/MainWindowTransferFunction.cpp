// File > Import transfer function… and Export transfer function…: 3D Slicer's and ParaView's
// transfer functions in and out (halo/TransferFunctionIO.h, docs/transfer-functions.md).
#include "MainWindow.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QStatusBar>

#include <cstring>

#include "SceneModel.h"
#include "StudioSettings.h"
#include "halo/Error.h"
#include "halo/TransferFunctionIO.h"
#include "halo/Volume.h"

namespace studio {

namespace {
const char* kImportFilter = "Transfer functions (*.xml *.vp *.vp.json *.json);;Slicer presets (*.xml);;"
                            "Slicer volume property (*.vp *.vp.json);;ParaView colour maps (*.json)";
} // namespace

void MainWindow::importTransferFunctionInteractive() {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import transfer function"), lastFolder("transfer-function"),
                                                   tr(kImportFilter));
    if (p.isEmpty()) return;
    rememberFolder("transfer-function", p);
    importTransferFunction(p);
}

bool MainWindow::importTransferFunction(const QString& path, const QString& presetName) {
    const auto& v = model_->volume();
    if (!v) return false;
    try {
        const auto presets = halo::readTransferFunctionFile(path.toStdString());
        QString name = presetName;
        if (name.isEmpty() && presets.size() > 1) {
            // A file of several presets (Slicer's presets.xml holds dozens): pick one by name.
            QStringList names;
            for (const auto& p : presets) names << QString::fromStdString(p.name);
            bool ok = false;
            name = QInputDialog::getItem(this, tr("Import transfer function"),
                                         tr("%1 holds %2 presets; import:").arg(QFileInfo(path).fileName()).arg(names.size()),
                                         names, 0, false, &ok);
            if (!ok) return false;
        }
        const auto& tf = halo::pickTransferFunction(presets, name.toStdString(), path.toStdString());
        std::vector<std::string> notes;
        model_->edit(tr("Import transfer function %1").arg(QString::fromStdString(tf.name)),
                     [&](halo::Scene& s) { halo::applyTransferFunction(tf, *v, s, &notes, path.toStdString()); });
        QStringList text;
        for (const auto& n : notes) text << QString::fromStdString(n);
        statusBar()->showMessage(tr("Transfer function '%1' imported").arg(QString::fromStdString(tf.name)) +
                                     (text.isEmpty() ? QString() : "; " + text.join("; ")),
                                 15000);
        return true;
    } catch (const halo::Error& e) {
        showError(tr("Import transfer function"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::exportTransferFunctionInteractive() {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export transfer function"),
                                                   lastFolder("transfer-function") + "/transfer-function.vp.json",
                                                   tr("Slicer 5 volume property (*.vp.json);;ParaView colour map (*.json)"));
    if (p.isEmpty()) return;
    rememberFolder("transfer-function", p);
    exportTransferFunction(p);
}

bool MainWindow::exportTransferFunction(const QString& path) {
    const auto& v = model_->volume();
    if (!v) return false;
    QString name = QFileInfo(path).fileName();
    for (const char* ext : {".vp.json", ".json"})
        if (name.endsWith(ext)) name.chop(int(std::strlen(ext)));
    try {
        // In the scan's units: the ramp's normalised positions through the volume's range.
        const auto preset = halo::presetFromScene(model_->scene(), v->minValue(), v->maxValue(), name.toStdString());
        halo::writeTransferFunctionFile(path.toStdString(), preset);
        statusBar()->showMessage(tr("Transfer function written to %1").arg(path), 8000);
        return true;
    } catch (const halo::Error& e) {
        showError(tr("Export transfer function"), QString::fromStdString(e.what()));
        return false;
    }
}

} // namespace studio
