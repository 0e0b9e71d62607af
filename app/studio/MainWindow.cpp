#include "MainWindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QVBoxLayout>
#include <QTextBrowser>
#include <QDialogButtonBox>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUndoView>

#include <iostream>

#include "ClippingPanel.h"
#include "DirectionPanel.h"
#include "FocusPanel.h"
#include "HaloView.h"
#include "RenderService.h"
#include "HalosPanel.h"
#include "ProfilePanel.h"
#include "RenderSettingsPanel.h"
#include "SceneModel.h"
#include "TransferFunctionPanel.h"
#include "ValueInfluencePanel.h"
#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/VolumeIO.h"

namespace studio {

namespace {
constexpr int kLayoutVersion = 1;

// The folder a file dialog of one kind ("open", "scene", "figure", "preset") opened last; the
// home folder before the first use.
QString lastFolder(const char* kind) {
    const QString d = QSettings().value(QString("lastDir/") + kind).toString();
    return !d.isEmpty() && QFileInfo(d).isDir() ? d : QDir::homePath();
}
void rememberFolder(const char* kind, const QString& fileOrDir) {
    const QFileInfo fi(fileOrDir);
    QSettings().setValue(QString("lastDir/") + kind, fi.isDir() ? fi.absoluteFilePath() : fi.absolutePath());
}
constexpr int kMaxRecent = 8;
constexpr int kAutosaveMs = 60 * 1000;

struct DockName { const char* object; const char* shortName; };
constexpr DockName kDockNames[] = {
    {"TransferFunctionDock", "transfer-function"}, {"HalosDock", "halos"},
    {"ValueInfluenceDock", "value-influence"},     {"DirectionDock", "direction"},
    {"ProfileDock", "profile"},                    {"FocusDock", "focus"},
    {"RenderSettingsDock", "render"},              {"HistoryDock", "history"},
    {"ClippingDock", "clipping"},
};
} // namespace

MainWindow::MainWindow(const StartOptions& options, QWidget* parent)
    : QMainWindow(parent), opt_(options), model_(new SceneModel(this)), view_(new HaloView(model_, this)),
      frameLabel_(new QLabel(this)), progress_(new QProgressBar(this)), cancel_(new QToolButton(this)) {
    setObjectName("HaloStudioMainWindow");
    setAcceptDrops(true);
    setCentralWidget(view_);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    buildDocks();
    buildMenus();

    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(160);
    progress_->setTextVisible(false);
    progress_->hide();
    cancel_->setText(tr("Cancel"));
    cancel_->setToolTip(tr("Stop the full-resolution frame (Esc)"));
    cancel_->hide();
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    statusBar()->addPermanentWidget(frameLabel_);
    connect(cancel_, &QToolButton::clicked, view_, &HaloView::cancelRefine);
    connect(view_, &HaloView::frameInfo, frameLabel_, &QLabel::setText);
    connect(view_, &HaloView::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 5000); });
    connect(view_, &HaloView::errorOccurred, this, &MainWindow::showError);
    connect(view_, &HaloView::refineProgress, this, [this](double f) {
        progress_->setVisible(f >= 0);
        cancel_->setVisible(f >= 0);
        if (f >= 0) progress_->setValue(int(f * 1000));
    });
    connect(model_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    // A hint in the empty status bar until the user has opened a file or picked a template.
    connect(statusBar(), &QStatusBar::messageChanged, this, [this](const QString& m) {
        if (m.isEmpty() && showHint_) QTimer::singleShot(0, this, [this] {
            if (showHint_ && statusBar()->currentMessage().isEmpty()) statusBar()->showMessage(startHint());
        });
    });

    autosave_.setInterval(kAutosaveMs);
    connect(&autosave_, &QTimer::timeout, this, &MainWindow::writeAutosave);
    autosave_.start();

    QSettings settings;
    if (opt_.windowSize.isValid()) resize(opt_.windowSize);
    else if (!opt_.restoreLayout || !restoreGeometry(settings.value("geometry").toByteArray())) resize(1400, 900);
    if (opt_.restoreLayout) restoreState(settings.value("windowState").toByteArray(), kLayoutVersion);
    rebuildRecentMenu();
    QTimer::singleShot(0, this, &MainWindow::startup);
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& objectName, const QString& title,
                                 Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(objectName);
    d->setWidget(panel);
    addDockWidget(area, d);
    docks_ << d;
    return d;
}

void MainWindow::buildDocks() {
    auto* halos = addDock(new HalosPanel(model_), "HalosDock", tr("Halos"), Qt::LeftDockWidgetArea);
    auto* focusPanel = new FocusPanel(model_);
    auto* focus = addDock(focusPanel, "FocusDock", tr("Focus"), Qt::LeftDockWidgetArea);
    auto* render = addDock(new RenderSettingsPanel(model_), "RenderSettingsDock", tr("Render settings"), Qt::LeftDockWidgetArea);
    auto* history = addDock(new QUndoView(model_->undoStack()), "HistoryDock", tr("History"), Qt::LeftDockWidgetArea);
    auto* clipping = addDock(new ClippingPanel(model_), "ClippingDock", tr("Clipping"), Qt::LeftDockWidgetArea);
    auto* tf = addDock(new TransferFunctionPanel(model_), "TransferFunctionDock", tr("Transfer function"), Qt::RightDockWidgetArea);
    auto* profile = addDock(new ProfilePanel(model_), "ProfileDock", tr("Profile"), Qt::RightDockWidgetArea);
    auto* value = addDock(new ValueInfluencePanel(model_), "ValueInfluenceDock", tr("Value influence"), Qt::RightDockWidgetArea);
    auto* direction = addDock(new DirectionPanel(model_), "DirectionDock", tr("Direction"), Qt::RightDockWidgetArea);
    tabifyDockWidget(focus, render);
    tabifyDockWidget(render, history);
    tabifyDockWidget(history, clipping);
    focus->raise();
    tabifyDockWidget(profile, value);
    tabifyDockWidget(value, direction);
    profile->raise();
    resizeDocks({halos, focus}, {420, 380}, Qt::Vertical);
    resizeDocks({tf, profile}, {330, 470}, Qt::Vertical);
    resizeDocks({halos, tf}, {330, 400}, Qt::Horizontal);

    connect(focusPanel, &FocusPanel::pickModeToggled, this, [this](bool on) {
        view_->setTool(on ? HaloView::Tool::Focus : HaloView::Tool::Navigate);
    });
    connect(view_, &HaloView::toolChanged, focusPanel,
            [focusPanel](HaloView::Tool t) { focusPanel->setPickMode(t == HaloView::Tool::Focus); });
}

QDockWidget* MainWindow::dock(const QString& name) const {
    QString object = name;
    for (const auto& n : kDockNames)
        if (name.compare(n.shortName, Qt::CaseInsensitive) == 0) object = n.object;
    for (QDockWidget* d : docks_)
        if (d->objectName() == object) return d;
    return nullptr;
}

void MainWindow::buildMenus() {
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
    recentMenu_ = file->addMenu(tr("Open &recent"));
    file->addSeparator();
    file->addAction(tr("&Save scene"), QKeySequence::Save, this, [this] { saveScene(false); });
    file->addAction(tr("Save scene &as…"), QKeySequence::SaveAs, this, [this] { saveScene(true); });
    file->addSeparator();
    file->addAction(tr("&Import halo preset…"), this, &MainWindow::importPreset);
    file->addAction(tr("Export halo &preset…"), this, &MainWindow::exportPreset);
    file->addSeparator();
    file->addAction(tr("&Export figure…"), QKeySequence(tr("Ctrl+E")), this, &MainWindow::exportFigureInteractive);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = model_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = model_->undoStack()->createRedoAction(this, tr("&Redo"));
    // Ctrl+Shift+Z and Ctrl+Y on every platform.
    redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
    edit->addAction(undo);
    edit->addAction(redo);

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

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("&Reset view"), QKeySequence(tr("R")), this, &MainWindow::resetView);
    const char* names[] = {"&Anterior", "&Posterior", "&Left", "Ri&ght", "&Superior", "&Inferior"};
    for (int i = 0; i < 6; ++i)
        view->addAction(tr(names[i]), QKeySequence(QString("Ctrl+%1").arg(i + 1)), this, [this, i] { standardView(i); });
    // Orientation: for files that carry none (or a wrong one), flip or set where i, j, k point.
    QMenu* orient = view->addMenu(tr("&Orientation"));
    auto flip = [this](int patientAxis, const QString& what) {
        const auto& v = model_->volume();
        if (!v) return;
        model_->edit(what, [&](halo::Scene& s) {
            glm::dmat3 m = halo::sceneAxes(s, *v);
            for (int c = 0; c < 3; ++c) m[c][patientAxis] = -m[c][patientAxis];
            s.volume.orientation = halo::orientationCode(m);
        });
    };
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
    for (QAction* a : {nav, pick}) {
        a->setCheckable(true);
        tools->addAction(a);
    }
    nav->setChecked(true);
    pick->setShortcut(QKeySequence(tr("F")));
    connect(nav, &QAction::triggered, this, [this] { view_->setTool(HaloView::Tool::Navigate); });
    connect(pick, &QAction::triggered, this, [this] { view_->setTool(HaloView::Tool::Focus); });
    connect(view_, &HaloView::toolChanged, this,
            [nav, pick](HaloView::Tool t) { (t == HaloView::Tool::Focus ? pick : nav)->setChecked(true); });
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

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User guide"), QKeySequence::HelpContents, this, &MainWindow::showUserGuide);
    help->addAction(tr("&About Halo Studio"), this, [this] {
        QMessageBox::about(this, tr("About Halo Studio"),
                           tr("<b>Halo Studio</b> %1<br>Figures from CT and MRI volumes with flexible volumetric "
                              "halos (Bruckner &amp; Gröller 2007).").arg(QApplication::applicationVersion()));
    });
}

QString MainWindow::startHint() const {
    return tr("Open a scan (Ctrl+O or drop a file), pick a template from the Templates menu, then press F "
              "and click the image to place a focus.");
}

void MainWindow::startup() {
    Document d;
    bool ok = false;
    if (!opt_.file.isEmpty()) {
        const QString path = opt_.file;
        const FileKind kind = classifyFile(path);
        if (kind == FileKind::Preset) opt_.templateName = path;
        else {
            ok = loadWithProgress(tr("Opening %1").arg(QFileInfo(path).fileName()), [&](const Progress& p) {
                return kind == FileKind::Volume ? loadVolumeDocument(path, demoDocument(8).scene, p)
                                                : loadSceneDocument(path, p);
            }, d);
            if (ok) {
                setDocument(std::move(d), kind == FileKind::Scene ? QFileInfo(path).absoluteFilePath() : QString());
                addRecent(QFileInfo(path).absoluteFilePath());
            }
        }
    }
    if (!ok) {
        try {
            setDocument(demoDocument(opt_.demoSize), {});
        } catch (const halo::Error& e) {
            showError(tr("Demo"), QString::fromStdString(e.what()));
        }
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
            ex.transparent = model_->scene().render.transparentBackground;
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

void MainWindow::showError(const QString& title, const QString& message) {
    if (opt_.quietErrors || !opt_.screenshot.isEmpty()) {
        std::cerr << "halo-studio: " << title.toStdString() << ": " << message.toStdString() << "\n";
        return;
    }
    QMessageBox::critical(this, title, message);
}

bool MainWindow::loadWithProgress(const QString& title, const std::function<Document(const Progress&)>& load,
                                  Document& out) {
    QProgressDialog dlg(title, tr("Cancel"), 0, 1000, this);
    dlg.setWindowModality(Qt::WindowModal);
    dlg.setMinimumDuration(400);
    const Progress progress = [&](double f) {
        dlg.setValue(int(f * 1000));
        QCoreApplication::processEvents();
        return !dlg.wasCanceled();
    };
    QString failure;
    try {
        out = load(progress);
    } catch (const halo::Cancelled&) {
        statusBar()->showMessage(tr("Cancelled"), 4000);
        return false;
    } catch (const std::exception& e) {
        failure = QString::fromStdString(e.what());
    }
    // The progress dialog goes before any message box: no modal dialog sits under another.
    dlg.reset();
    dlg.close();
    if (!failure.isEmpty()) {
        showError(title, failure);
        return false;
    }
    return true;
}

void MainWindow::setDocument(Document d, const QString& path) {
    QString err;
    if (!view_->uploadVolume(d.volume, &err)) {
        showError(tr("Volume"), err);
        return;
    }
    model_->setDocument(d.scene, d.volume);
    documentPath_ = path;
    updateTitle();
    if (!d.warnings.isEmpty()) statusBar()->showMessage(d.warnings.join("; "), 10000);
}

bool MainWindow::openPath(const QString& path) {
    const FileKind kind = classifyFile(path);
    if (kind == FileKind::Preset) return applyTemplate(path);
    if (!maybeSave()) return false;
    Document d;
    const halo::Scene style = model_->scene();
    halo::LoadOptions options;
    // A folder of DICOM files holding several series: let the user pick one.
    if (kind == FileKind::Volume && !opt_.quietErrors && opt_.screenshot.isEmpty() && (QFileInfo(path).isDir() || path.endsWith(".dcm", Qt::CaseInsensitive))) {
        std::vector<halo::DicomSeriesInfo> series;
        try {
            series = halo::listDicomSeries(path.toStdString());
        } catch (const halo::Error&) {
            // Not DICOM after all: the reader says why when it loads.
        }
        if (series.size() > 1) {
            QStringList items;
            for (const auto& s : series)
                items << tr("%1 %2 — %3 slices of %4×%5")
                             .arg(QString::fromStdString(s.modality), QString::fromStdString(s.description))
                             .arg(s.slices).arg(s.size.x).arg(s.size.y);
            bool picked = false;
            const QString item = QInputDialog::getItem(this, tr("Open DICOM"), tr("This folder holds %1 series:").arg(series.size()),
                                                       items, 0, false, &picked);
            if (!picked) return false;
            options.dicomSeries = series[std::size_t(items.indexOf(item))].uid;
        }
    }
    const bool ok = loadWithProgress(tr("Opening %1").arg(QFileInfo(path).fileName()), [&](const Progress& p) {
        return kind == FileKind::Volume ? loadVolumeDocument(path, style, p, options) : loadSceneDocument(path, p);
    }, d);
    if (!ok) return false;
    // Too large for this GPU's 3D textures or memory: offer a downsampled load instead of failing.
    if (kind == FileKind::Volume && !view_->canUpload(d.volume)) {
        int factor = 2;
        try {
            factor = std::max(2, halo::suggestDownsample(halo::probeVolume(path.toStdString(), options),
                                                         view_->maxTextureSize(), std::size_t(4) << 30));
        } catch (const halo::Error&) {}
        const auto dm = d.volume->dims();
        const QString question = tr("The volume (%1×%2×%3) is too large for this GPU. Load it downsampled by %4 "
                                    "(%5×%6×%7)?").arg(dm.x).arg(dm.y).arg(dm.z).arg(factor)
                                     .arg((dm.x + factor - 1) / factor).arg((dm.y + factor - 1) / factor).arg((dm.z + factor - 1) / factor);
        if (opt_.quietErrors || !opt_.screenshot.isEmpty() || QMessageBox::question(this, tr("Open volume"), question) != QMessageBox::Yes) {
            showError(tr("Volume"), tr("%1 is too large for this GPU's 3D textures.").arg(path));
            return false;
        }
        options.downsample = factor;
        d = Document{};
        if (!loadWithProgress(tr("Opening %1 downsampled").arg(QFileInfo(path).fileName()), [&](const Progress& p) {
                return loadVolumeDocument(path, style, p, options);
            }, d))
            return false;
    }
    setDocument(std::move(d), kind == FileKind::Scene ? QFileInfo(path).absoluteFilePath() : QString());
    addRecent(QFileInfo(path).absoluteFilePath());
    showHint_ = false;
    return true;
}

bool MainWindow::applyTemplate(const QString& nameOrFile) {
    showHint_ = false;
    halo::HaloPreset p;
    try {
        const bool isFile = nameOrFile.contains('/') || nameOrFile.endsWith(".json");
        p = isFile ? halo::readPresetFile(nameOrFile.toStdString()) : halo::builtinPreset(nameOrFile.toStdString());
    } catch (const halo::Error& e) {
        showError(tr("Halo preset"), QString::fromStdString(e.what()));
        return false;
    }
    model_->edit(tr("Template: %1").arg(QString::fromStdString(p.name)), [&](halo::Scene& s) {
        halo::applyPreset(s, p);
        if (p.hasShading) s.render.shading = p.shading;
    });
    model_->setCurrentHalo(model_->scene().halos.empty() ? -1 : 0);
    return true;
}

bool MainWindow::saveSceneTo(const QString& path) {
    try {
        halo::writeSceneFile(path.toStdString(), model_->scene());
    } catch (const halo::Error& e) {
        showError(tr("Save scene"), QString::fromStdString(e.what()));
        return false;
    }
    documentPath_ = QFileInfo(path).absoluteFilePath();
    model_->undoStack()->setClean();
    QFile::remove(autosavePath());
    addRecent(documentPath_);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
    return true;
}

void MainWindow::saveScene(bool saveAs) {
    QString path = documentPath_;
    if (saveAs || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save scene"),
                                            path.isEmpty() ? lastFolder("scene") + "/figure.json" : path,
                                            tr("Scenes (*.json)"));
        if (path.isEmpty()) return;
        rememberFolder("scene", path);
        if (!path.endsWith(".json")) path += ".json";
    }
    saveSceneTo(path);
}

bool MainWindow::exportFigure(const ExportOptions& o, QString* error) {
    halo::Scene s = model_->scene();
    s.width = o.width;
    s.height = o.height;
    s.render.transparentBackground = o.transparent;
    auto fail = [&](const QString& m) {
        if (error) *error = m;
        else showError(tr("Export figure"), m);
        return false;
    };
    if (!view_->ready()) return fail(view_->contextError());
    if (!model_->volume()) return fail(tr("there is no volume to render"));
    // The figure renders on the render worker at its own size, whatever the window's; the view
    // keeps showing its last frame meanwhile.
    RenderService* rs = view_->service();
    QProgressDialog dlg(tr("Rendering the figure (%1×%2)").arg(o.width).arg(o.height), tr("Cancel"), 0, 1000, this);
    dlg.setWindowModality(Qt::WindowModal);
    dlg.setMinimumDuration(500);
    dlg.setAutoReset(false);
    dlg.setAutoClose(false);
    QEventLoop loop;
    FrameResultPtr result;
    const quint64 id = rs->requestExport(s, o.width, o.height);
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
    if (result->cancelled) return fail(tr("Cancelled"));
    if (!result->error.isEmpty()) return fail(result->error);
    try {
        halo::ImageWriteOptions w;
        w.bits = o.bits;
        w.alpha = o.transparent;
        w.sceneJson = halo::sceneToJson(s, QFileInfo(o.path).absolutePath().toStdString());
        halo::writeImage(o.path.toStdString(), result->image, w);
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
    ExportDialog dlg(o, view_->aspect(), this);
    if (dlg.exec() != QDialog::Accepted) return;
    o = dlg.options();
    lastExport_ = o;
    rememberFolder("figure", o.path);
    if (o.width != s.width || o.height != s.height) {
        model_->edit(tr("Figure size"), [&](halo::Scene& sc) {
            sc.width = o.width;
            sc.height = o.height;
        });
    }
    exportFigure(o);
}

void MainWindow::importPreset() {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import halo preset"), lastFolder("preset"),
                                                   tr("Halo presets (*.json)"));
    if (p.isEmpty()) return;
    rememberFolder("preset", p);
    applyTemplate(p);
}

void MainWindow::exportPreset() {
    QString p = QFileDialog::getSaveFileName(this, tr("Export halo preset"), lastFolder("preset") + "/halos.json",
                                             tr("Halo presets (*.json)"));
    if (p.isEmpty()) return;
    rememberFolder("preset", p);
    halo::HaloPreset preset;
    preset.name = QFileInfo(p).completeBaseName().toStdString();
    preset.description = "Exported from Halo Studio";
    preset.halos = model_->scene().halos;
    preset.settings = model_->scene().haloSettings;
    try {
        halo::writePresetFile(p.toStdString(), preset);
    } catch (const halo::Error& e) {
        showError(tr("Export halo preset"), QString::fromStdString(e.what()));
    }
}

void MainWindow::standardView(int v) {
    if (!model_->volume()) return;
    const halo::Volume& vol = *model_->volume();
    model_->edit(tr("Standard view"), [&](halo::Scene& s) {
        const halo::Projection p = s.camera.projection;
        s.camera.setStandardView(static_cast<halo::StandardView>(v), vol.extent(), halo::sceneAxes(s, vol));
        s.camera.projection = p;
        halo::frameVisibleContent(s, vol);
    });
}

void MainWindow::resetView() {
    if (!model_->volume()) return;
    const halo::Volume& vol = *model_->volume();
    model_->edit(tr("Reset view"), [&](halo::Scene& s) { halo::frameVisibleContent(s, vol); });
}

void MainWindow::updateTitle() {
    const QString name = documentPath_.isEmpty() ? tr("untitled") : QFileInfo(documentPath_).fileName();
    setWindowTitle(tr("%1[*] — Halo Studio").arg(name));
    setWindowModified(!model_->undoStack()->isClean());
}

void MainWindow::addRecent(const QString& path) {
    QSettings s;
    QStringList list = s.value("recentFiles").toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent) list.removeLast();
    s.setValue("recentFiles", list);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    if (!recentMenu_) return;
    recentMenu_->clear();
    const QStringList list = QSettings().value("recentFiles").toStringList();
    for (const QString& p : list) recentMenu_->addAction(p, this, [this, p] { openPath(p); });
    recentMenu_->setEnabled(!list.isEmpty());
    if (!list.isEmpty()) {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("Clear"), this, [this] {
            QSettings().remove("recentFiles");
            rebuildRecentMenu();
        });
    }
}

bool MainWindow::maybeSave() {
    if (model_->undoStack()->isClean()) return true;
    if (opt_.quietErrors) return true;
    const auto b = QMessageBox::warning(this, tr("Unsaved changes"), tr("The scene has unsaved changes. Save them?"),
                                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (b == QMessageBox::Cancel) return false;
    if (b == QMessageBox::Save) {
        saveScene(false);
        return model_->undoStack()->isClean();
    }
    return true;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    view_->cancelRefine();
    if (opt_.restoreLayout && opt_.screenshot.isEmpty()) {
        QSettings s;
        s.setValue("geometry", saveGeometry());
        s.setValue("windowState", saveState(kLayoutVersion));
    }
    QFile::remove(autosavePath());
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    const QList<QUrl> urls = e->mimeData()->urls();
    if (urls.isEmpty() || !urls.first().isLocalFile()) return;
    e->acceptProposedAction();
    const QString path = urls.first().toLocalFile();
    // Leave the drag-and-drop handler before a dialog may open.
    QTimer::singleShot(0, this, [this, path] { openPath(path); });
}

QString MainWindow::autosavePath() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
    QDir().mkpath(dir);
    return dir + "/autosave.json";
}

void MainWindow::writeAutosave() {
    if (model_->undoStack()->isClean() || !model_->volume()) return;
    try {
        halo::writeSceneFile(autosavePath().toStdString(), model_->scene());
        QSettings().setValue("autosave/document", documentPath_);  // restored with the scene
    } catch (const halo::Error& e) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromStdString(e.what())), 8000);
    }
}

void MainWindow::offerAutosaveRestore() {
    const QString p = autosavePath();
    if (!QFileInfo::exists(p)) return;
    const QString when = QFileInfo(p).lastModified().toString(Qt::TextDate);
    const auto b = QMessageBox::question(this, tr("Restore unsaved work"),
                                         tr("Halo Studio did not close normally. Restore the work autosaved at %1?").arg(when),
                                         QMessageBox::Yes | QMessageBox::No);
    if (b != QMessageBox::Yes) {
        QFile::remove(p);
        return;
    }
    restoreAutosave();
}

bool MainWindow::restoreAutosave() {
    const QString p = autosavePath();
    Document d;
    if (!loadWithProgress(tr("Restoring"), [&](const Progress& pr) { return loadSceneDocument(p, pr); }, d)) return false;
    // The scene keeps its file name (Save writes back to it) and is marked modified.
    const QString doc = QSettings().value("autosave/document").toString();
    setDocument(std::move(d), doc);
    // Restored work is unsaved work: it stays marked as modified until saved.
    model_->undoStack()->resetClean();
    updateTitle();
    return true;
}

void MainWindow::showUserGuide() {
    QFile f(":/docs/studio.md");
    QString text = f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : tr("The user guide is missing from this build.");
    auto* dlg = new QDialog(this);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    dlg->setObjectName("UserGuide");
    dlg->setWindowTitle(tr("Halo Studio user guide"));
    auto* browser = new QTextBrowser(dlg);
    browser->setOpenExternalLinks(true);
    browser->setMarkdown(text);
    auto* layout = new QVBoxLayout(dlg);
    layout->addWidget(browser);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, dlg);
    connect(close, &QDialogButtonBox::rejected, dlg, &QDialog::close);
    layout->addWidget(close);
    dlg->resize(760, 680);
    dlg->show();  // not modal: the guide stays open beside the work
}

} // namespace studio
