// The main window and a scan whose file stores no orientation: a slim bar above the view says so
// while it is not known (a figure of it may be mirrored), with Set orientation…, which opens the
// OrientationDialog; its result is one undoable edit of the scene's orientation.
#include "MainWindow.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "HaloView.h"
#include "OrientationDialog.h"
#include "SceneModel.h"
#include "halo/Scene.h"
#include "halo/VolumeIO.h"

namespace studio {

void MainWindow::buildOrientationNotice() {
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* bar = new QFrame(central);
    bar->setObjectName("OrientationNotice");
    // A warning's colours, as a slim bar: it stays while the guess does, unlike a status message.
    bar->setStyleSheet("#OrientationNotice { background: #fff1c2; border-bottom: 1px solid #d9b948; }"
                       "#OrientationNotice QLabel { color: #3a2d00; }");
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(8, 3, 8, 3);
    orientationText_ = new QLabel(bar);
    orientationText_->setObjectName("OrientationNoticeText");
    auto* set = new QPushButton(tr("Set orientation…"), bar);
    set->setObjectName("OrientationNoticeButton");
    connect(set, &QPushButton::clicked, this, [this] { openOrientationDialog(); });
    row->addWidget(orientationText_, 1);
    row->addWidget(set);
    layout->addWidget(bar);
    layout->addWidget(view_, 1);
    setCentralWidget(central);
    orientationNotice_ = bar;
    bar->hide();
    connect(model_, &SceneModel::sceneChanged, this, &MainWindow::updateOrientationNotice);
    connect(model_, &SceneModel::volumeChanged, this, &MainWindow::updateOrientationNotice);
}

void MainWindow::updateOrientationNotice() {
    const auto& v = model_->volume();
    const bool guess = v && !halo::sceneOrientationKnown(model_->scene(), *v);
    if (guess) {
        const QString code = QString::fromStdString(halo::orientationCode(halo::sceneAxes(model_->scene(), *v)));
        orientationText_->setText(tr("This scan stores no orientation; %1 was assumed and the figure may be mirrored.").arg(code));
    }
    orientationNotice_->setVisible(guess);
}

OrientationDialog* MainWindow::openOrientationDialog() {
    const auto& v = model_->volume();
    if (!v) return nullptr;
    auto* dlg = new OrientationDialog(model_->scene(), v, view_->service(), this);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    connect(dlg, &QDialog::accepted, this, [this, dlg] {
        if (!dlg->code()) return;
        const std::string code = *dlg->code();
        model_->edit(tr("Orientation %1 (set from the views)").arg(QString::fromStdString(code)),
                     [&](halo::Scene& s) { s.volume.orientation = code; });
    });
    dlg->open();
    return dlg;
}

} // namespace studio
