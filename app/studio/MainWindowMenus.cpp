// The main window's menus: File, Edit, Templates, View (with Orientation) and Help.
#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QUndoStack>

#include "HaloView.h"
#include "SceneModel.h"
#include "StudioSettings.h"
#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"

namespace studio {

namespace {
// The platform's keys for a standard action and `extra` where the platform lacks them: each
// sequence once, since a sequence held twice in one window is an "ambiguous shortcut" that
// triggers nothing (on Linux QKeySequence::Redo already holds Ctrl+Shift+Z), and some
// platforms have no QKeySequence::SaveAs at all.
QList<QKeySequence> keys(QKeySequence::StandardKey standard, const QList<QKeySequence>& extra) {
    QList<QKeySequence> list = QKeySequence::keyBindings(standard);
    for (const QKeySequence& k : extra)
        if (!list.contains(k)) list << k;
    return list;
}
} // namespace

void MainWindow::buildMenus() {
    buildFileMenu();
    buildEditMenu();
    buildTemplatesMenu();
    buildViewMenu();
    buildHelpMenu();
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New (demo volume)"), QKeySequence::New, this, [this] {
        if (!maybeSave()) return;
        Document d;
        if (loadWithProgress(tr("Making the demo"), [this](const Progress&) { return demoDocument(opt_.demoSize); }, d))
            setDocument(std::move(d), {});
    });
    file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        const QString p = QFileDialog::getOpenFileName(this, tr("Open a volume, scene or figure"), lastFolder("open"),
                                                       openFileFilter());
        if (p.isEmpty()) return;
        rememberFolder("open", p);
        openPath(p);
    });
    file->addAction(tr("Open &DICOM folder…"), this, [this] {
        const QString p = QFileDialog::getExistingDirectory(this, tr("Open a DICOM or TIFF folder"), lastFolder("open"));
        if (p.isEmpty()) return;
        rememberFolder("open", QFileInfo(p).absolutePath());
        openPath(p);
    });
    file->addAction(tr("Open &label map…"), this, &MainWindow::openLabelsInteractive);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    file->addAction(tr("&Save scene"), QKeySequence::Save, this, [this] { saveScene(false); });
    QAction* saveAs = file->addAction(tr("Save scene &as…"), this, [this] { saveScene(true); });
    saveAs->setObjectName("SaveSceneAs");
    saveAs->setShortcuts(keys(QKeySequence::SaveAs, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}));
    file->addSeparator();
    file->addAction(tr("&Import halo preset…"), this, &MainWindow::importPreset);
    file->addAction(tr("Export halo &preset…"), this, &MainWindow::exportPreset);
    file->addAction(tr("Import transfer f&unction…"), this, &MainWindow::importTransferFunctionInteractive)
        ->setObjectName("ImportTransferFunction");
    file->addAction(tr("Export transfer fu&nction…"), this, &MainWindow::exportTransferFunctionInteractive)
        ->setObjectName("ExportTransferFunction");
    file->addSeparator();
    file->addAction(tr("&Export figure…"), QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportFigureInteractive)
        ->setObjectName("ExportFigure");
    file->addAction(tr("Export &turntable…"), this, &MainWindow::exportTurntableInteractive);
    file->addAction(tr("Export figure s&heet…"), this, &MainWindow::exportSheetInteractive);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = model_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = model_->undoStack()->createRedoAction(this, tr("&Redo"));
    // Ctrl+Shift+Z and Ctrl+Y on every platform.
    redo->setShortcuts(keys(QKeySequence::Redo, {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}));
    undo->setObjectName("Undo");
    redo->setObjectName("Redo");
    edit->addAction(undo);
    edit->addAction(redo);
}

void MainWindow::buildTemplatesMenu() {
    QMenu* templates = menuBar()->addMenu(tr("&Templates"));
    for (const std::string& n : halo::builtinPresetNames()) {
        const QString name = QString::fromStdString(n);
        QString label = name;
        try {
            label = QString::fromStdString(halo::builtinPreset(n).name);
            QAction* a = templates->addAction(label, this, [this, name] { applyTemplate(name); });
            a->setToolTip(QString::fromStdString(halo::builtinPreset(n).description));
        } catch (const halo::Error&) {
        }
    }
    templates->setToolTipsVisible(true);
}

void MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Reset view"), QKeySequence(tr("R")), this, &MainWindow::resetView);
    const char* names[] = {"&Anterior", "&Posterior", "&Left", "Ri&ght", "&Superior", "&Inferior"};
    for (int i = 0; i < 6; ++i)
        view->addAction(tr(names[i]), QKeySequence(QString("Ctrl+%1").arg(i + 1)), this, [this, i] { standardView(i); });
    buildOrientationMenu(view->addMenu(tr("&Orientation")));
    QAction* marker = view->addAction(tr("Orientation &marker"));
    marker->setCheckable(true);
    marker->setChecked(QSettings().value("view/orientationMarker", true).toBool());
    view_->setOrientationMarker(marker->isChecked());
    connect(marker, &QAction::toggled, this, [this](bool on) {
        QSettings().setValue("view/orientationMarker", on);
        view_->setOrientationMarker(on);
    });
    view->addSeparator();
    auto* tools = new QActionGroup(this);
    QAction* nav = view->addAction(tr("&Navigate tool"));
    QAction* pick = view->addAction(tr("&Focus tool (click to place the focus)"));
    QAction* cut = view->addAction(tr("&Cut tool (drag the crop box's faces and the cuts)"));
    for (QAction* a : {nav, pick, cut}) {
        a->setCheckable(true);
        tools->addAction(a);
    }
    nav->setChecked(true);
    pick->setShortcut(QKeySequence(tr("F")));
    cut->setShortcut(QKeySequence(tr("C")));
    connect(cut, &QAction::triggered, this, [this] { view_->setTool(HaloView::Tool::Cut); });
    connect(nav, &QAction::triggered, this, [this] { view_->setTool(HaloView::Tool::Navigate); });
    connect(pick, &QAction::triggered, this, [this] { view_->setTool(HaloView::Tool::Focus); });
    connect(view_, &HaloView::toolChanged, this,
            [nav, pick, cut](HaloView::Tool t) {
                (t == HaloView::Tool::Focus ? pick : t == HaloView::Tool::Cut ? cut : nav)->setChecked(true);
            });
    QMenu* quality = view->addMenu(tr("Preview &resolution"));
    auto* qg = new QActionGroup(this);
    for (int d : {2, 4, 8}) {
        QAction* a = quality->addAction(tr("1/%1 while editing").arg(d), this, [this, d] { view_->setPreviewDivisor(d); });
        a->setCheckable(true);
        a->setChecked(d == view_->previewDivisor());
        qg->addAction(a);
    }
    view->addSeparator();
    QMenu* docks = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : docks_) docks->addAction(d->toggleViewAction());
    view->addAction(tr("Reset &layout"), this, [this] {
        QSettings().remove("windowState");
        QMessageBox::information(this, tr("Layout"), tr("The default layout is used from the next start."));
    });
}

// For files that carry no orientation (or a wrong one): flip or set where i, j, k point.
void MainWindow::buildOrientationMenu(QMenu* orient) {
    auto flip = [this](int patientAxis, const QString& what) {
        const auto& v = model_->volume();
        if (!v) return;
        model_->edit(what, [&](halo::Scene& s) {
            glm::dmat3 m = halo::sceneAxes(s, *v);
            for (int c = 0; c < 3; ++c) m[c][patientAxis] = -m[c][patientAxis];
            s.volume.orientation = halo::orientationCode(m);
        });
    };
    orient->addAction(tr("Set from the &views…"), this, [this] { openOrientationDialog(); });
    orient->addAction(tr("Flip &left–right"), this, [flip, this] { flip(0, tr("Flip left–right")); });
    orient->addAction(tr("Flip &front–back"), this, [flip, this] { flip(1, tr("Flip front–back")); });
    orient->addAction(tr("Flip &head–foot"), this, [flip, this] { flip(2, tr("Flip head–foot")); });
    orient->addAction(tr("&Set…"), this, [this] {
        const auto& v = model_->volume();
        if (!v) return;
        bool ok = false;
        const QString code = QInputDialog::getText(
            this, tr("Orientation"),
            tr("Where the volume's index axes i, j, k point, as three letters of L/R, P/A, S/I\n"
               "(for example LPI when the slices run from head to toe):"),
            QLineEdit::Normal, QString::fromStdString(halo::orientationCode(halo::sceneAxes(model_->scene(), *v))), &ok);
        if (!ok) return;
        glm::dmat3 m;
        if (!halo::parseOrientation(code.trimmed().toStdString(), m)) {
            showError(tr("Orientation"), tr("'%1' is not an orientation code: give three letters, one of L/R, P/A and S/I each.").arg(code));
            return;
        }
        model_->edit(tr("Orientation %1").arg(code.trimmed().toUpper()),
                     [&](halo::Scene& s) { s.volume.orientation = code.trimmed().toUpper().toStdString(); });
    });
    orient->addAction(tr("&From the file"), this, [this] {
        model_->edit(tr("Orientation from the file"), [](halo::Scene& s) { s.volume.orientation.clear(); });
    });
}

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User guide"), QKeySequence::HelpContents, this, &MainWindow::showUserGuide);
    help->addAction(tr("&About Halo Studio"), this, [this] {
        QMessageBox::about(this, tr("About Halo Studio"),
                           tr("<b>Halo Studio</b> %1<br>Figures from CT and MRI volumes with flexible volumetric "
                              "halos (Bruckner &amp; Gröller 2007).").arg(QApplication::applicationVersion()));
    });
}

} // namespace studio
