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

#include "AnnotationsPanel.h"
#include "ClippingPanel.h"
#include "DirectionPanel.h"
#include "DepthFadePanel.h"
#include "FocusPanel.h"
#include "HaloView.h"
#include "RenderService.h"
#include "SeriesDialog.h"
#include "HalosPanel.h"
#include "ProfilePanel.h"
#include "RenderSettingsPanel.h"
#include "SceneModel.h"
#include "TransferFunctionPanel.h"
#include "ValueInfluencePanel.h"
#include "halo/Error.h"
#include "halo/Image.h"
#include "halo/SceneIO.h"
#include "halo/Picking.h"
#include "halo/SceneSetup.h"
#include "LabelsPanel.h"
#include "halo/VolumeIO.h"
#include "StudioSettings.h"

namespace studio {

namespace {
constexpr int kLayoutVersion = 1;

constexpr int kMaxRecent = 8;
constexpr int kAutosaveMs = 60 * 1000;

struct DockName { const char* object; const char* shortName; };
constexpr DockName kDockNames[] = {
    {"TransferFunctionDock", "transfer-function"}, {"HalosDock", "halos"},
    {"ValueInfluenceDock", "value-influence"},     {"DirectionDock", "direction"},
    {"ProfileDock", "profile"},                    {"FocusDock", "focus"},
    {"RenderSettingsDock", "render"},              {"HistoryDock", "history"},
    {"ClippingDock", "clipping"},                  {"LabelsDock", "labels"},
    {"DepthFadeDock", "depth-fade"},              {"AnnotationsDock", "annotations"},
};
} // namespace

MainWindow::MainWindow(const StartOptions& options, QWidget* parent)
    : QMainWindow(parent), opt_(options), model_(new SceneModel(this)), view_(new HaloView(model_, this)),
      frameLabel_(new QLabel(this)), progress_(new QProgressBar(this)), cancel_(new QToolButton(this)) {
    setObjectName("HaloStudioMainWindow");
    setAcceptDrops(true);
    buildOrientationNotice();  // the central widget: the view, a notice bar above it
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

    autosave_.setInterval(opt_.autosaveMs > 0 ? opt_.autosaveMs : kAutosaveMs);
    connect(&autosave_, &QTimer::timeout, this, &MainWindow::writeAutosave);
    autosave_.start();

    QSettings settings;
    if (opt_.windowSize.isValid()) resize(opt_.windowSize);
    else if (!opt_.restoreLayout || !restoreGeometry(settings.value("geometry").toByteArray())) resize(1400, 900);
    if (opt_.restoreLayout) restoreState(settings.value("windowState").toByteArray(), kLayoutVersion);
    rebuildRecentMenu();
    QTimer::singleShot(0, this, &MainWindow::startup);
}

MainWindow::~MainWindow() {
    // The children are deleted after this body, by ~QWidget: a signal one sends then (the undo
    // stack's cleanChanged as its destructor drops unsaved steps) would call a slot of a window
    // no longer whole (UBSan: a downcast to MainWindow of a QWidget; found by the monkey's long run).
    for (QObject* c : findChildren<QObject*>()) c->disconnect(this);
}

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
    auto* depthFade = addDock(new DepthFadePanel(model_), "DepthFadeDock", tr("Depth fade"), Qt::LeftDockWidgetArea);
    auto* render = addDock(new RenderSettingsPanel(model_), "RenderSettingsDock", tr("Render settings"), Qt::LeftDockWidgetArea);
    auto* history = addDock(new QUndoView(model_->undoStack()), "HistoryDock", tr("History"), Qt::LeftDockWidgetArea);
    auto* clippingPanel = new ClippingPanel(model_);
    connect(clippingPanel, &ClippingPanel::dragInViewRequested, this, [this] { view_->setTool(HaloView::Tool::Cut); });
    auto* clipping = addDock(clippingPanel, "ClippingDock", tr("Clipping"), Qt::LeftDockWidgetArea);
    auto* annotations = addDock(new AnnotationsPanel(model_), "AnnotationsDock", tr("Annotations"), Qt::LeftDockWidgetArea);
    auto* labelsPanel = new LabelsPanel(model_);
    connect(labelsPanel, &LabelsPanel::openRequested, this, &MainWindow::openLabelsInteractive);
    auto* labels = addDock(labelsPanel, "LabelsDock", tr("Labels"), Qt::RightDockWidgetArea);
    auto* tf = addDock(new TransferFunctionPanel(model_), "TransferFunctionDock", tr("Transfer function"), Qt::RightDockWidgetArea);
    auto* profile = addDock(new ProfilePanel(model_), "ProfileDock", tr("Profile"), Qt::RightDockWidgetArea);
    auto* value = addDock(new ValueInfluencePanel(model_), "ValueInfluenceDock", tr("Value influence"), Qt::RightDockWidgetArea);
    auto* direction = addDock(new DirectionPanel(model_), "DirectionDock", tr("Direction"), Qt::RightDockWidgetArea);
    tabifyDockWidget(focus, depthFade);
    tabifyDockWidget(depthFade, render);
    tabifyDockWidget(render, history);
    tabifyDockWidget(history, clipping);
    tabifyDockWidget(clipping, annotations);
    focus->raise();
    tabifyDockWidget(profile, value);
    tabifyDockWidget(value, direction);
    tabifyDockWidget(direction, labels);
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

void MainWindow::showError(const QString& title, const QString& message) {
    if (opt_.quietErrors || !opt_.screenshot.isEmpty()) {
        std::cerr << "halo-studio: " << title.toStdString() << ": " << message.toStdString() << "\n";
        return;
    }
    QMessageBox::critical(this, title, message);
}

bool MainWindow::loadWithProgress(const QString& title, const std::function<Document(const Progress&)>& load,
                                  Document& out) {
    return runWithProgress(title, [&](const Progress& progress) { out = load(progress); });
}

bool MainWindow::runWithProgress(const QString& title, const std::function<void(const Progress&)>& work) {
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
        work(progress);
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
    model_->setDocument(d.scene, d.volume, d.labels);
    documentPath_ = path;
    updateTitle();
    if (!d.warnings.isEmpty()) statusBar()->showMessage(d.warnings.join("; "), 10000);
}

OpenQuestions MainWindow::openQuestions() {
    OpenQuestions ask;
    if (opt_.quietErrors || !opt_.screenshot.isEmpty()) return ask;  // nobody to ask
    ask.pickSeries = [this](const std::vector<halo::DicomSeriesInfo>& series) { return SeriesDialog::pick(series, this); };
    ask.acceptDownsample = [this](glm::ivec3 dm, int f) {
        const QString question = tr("The volume (%1×%2×%3) is too large for this GPU. Load it downsampled by %4 "
                                    "(%5×%6×%7)?").arg(dm.x).arg(dm.y).arg(dm.z).arg(f)
                                     .arg((dm.x + f - 1) / f).arg((dm.y + f - 1) / f).arg((dm.z + f - 1) / f);
        return QMessageBox::question(this, tr("Open volume"), question) == QMessageBox::Yes;
    };
    return ask;
}

bool MainWindow::openAs(const QString& path, FileKind kind, const halo::Scene& style) {
    const GpuLimits gpu{[this](const std::shared_ptr<const halo::Volume>& v) { return view_->canUpload(v); },
                        view_->maxTextureSize()};
    const LoadRunner run = [this](const QString& title, const std::function<Document(const Progress&)>& load,
                                  Document& out) { return loadWithProgress(title, load, out); };
    Document d;
    QString refusal;
    if (!openDocument(path, kind, style, openQuestions(), gpu, run, d, &refusal)) {
        if (!refusal.isEmpty()) showError(tr("Volume"), refusal);
        return false;
    }
    setDocument(std::move(d), kind == FileKind::Scene ? QFileInfo(path).absoluteFilePath() : QString());
    addRecent(QFileInfo(path).absoluteFilePath());
    return true;
}

halo::Scene MainWindow::styleForNewScan(const halo::Scene& current, bool untouched) {
    // The demo's halos are tuned to the phantom's values (on a CT head they seed in the air's
    // noise and cover it in lines); a scan opened over the demo nobody has changed starts from the
    // general depth template on the page's white instead, as halo-render gives. A scene the user has worked on lends its style as it is.
    if (current.volume.builtin.empty() || !untouched) return current;
    halo::Scene s = current;
    s.render.background = halo::RenderSettings{}.background;  // paper, as halo-render starts; a dark halo shows on it
    try {
        halo::applyPreset(s, halo::builtinPreset(kScanStartTemplate));
    } catch (const halo::Error&) {
        return current;  // a build without the template keeps the demo's look
    }
    return s;
}

bool MainWindow::openPath(const QString& path) {
    const FileKind kind = classifyFile(path);
    if (kind == FileKind::Preset) return applyTemplate(path);
    if (!maybeSave()) return false;
    if (!openAs(path, kind, styleForNewScan(model_->scene(), model_->undoStack()->count() == 0))) return false;
    showHint_ = false;
    return true;
}

bool MainWindow::applyTemplate(const QString& nameOrFile) {
    showHint_ = false;
    halo::HaloPreset p;
    try {
        p = halo::loadPreset(nameOrFile.toStdString());
    } catch (const halo::Error& e) {
        showError(tr("Halo preset"), QString::fromStdString(e.what()));
        return false;
    }
    bool focusPlaced = false;
    const QString kept = QString::fromStdString(halo::keptByTemplate(model_->scene(), p));
    model_->edit(tr("Template: %1").arg(QString::fromStdString(p.name)), [&](halo::Scene& s) {
        halo::applyPreset(s, p);
        // A focus at the template's point (the volume's centre) glows around nothing the view
        // shows: it starts on the structure at the view's centre, in the same undo step.
        if (model_->volume()) focusPlaced = halo::placeFocusAtViewCentre(s, *model_->volume());
    });
    model_->setCurrentHalo(model_->scene().halos.empty() ? -1 : 0);
    offerTemplateSteps(QString::fromStdString(p.name), focusPlaced, kept);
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

void MainWindow::importPreset() {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import halo preset"), lastFolder("preset"),
                                                   tr("Halo presets (*.json)"));
    if (p.isEmpty()) return;
    rememberFolder("preset", p);
    applyTemplate(p);
}

void MainWindow::exportPreset() {
    // A preset needs a halo (halo::presetFromJson refuses one without): a file written now would
    // not import.
    if (model_->scene().halos.empty()) {
        showError(tr("Export halo preset"), tr("The scene has no halos: a preset holds at least one. Add a halo first."));
        return;
    }
    QString p = QFileDialog::getSaveFileName(this, tr("Export halo preset"), lastFolder("preset") + "/halos.json",
                                             tr("Halo presets (*.json)"));
    if (p.isEmpty()) return;
    rememberFolder("preset", p);
    halo::HaloPreset preset;
    preset.name = QFileInfo(p).completeBaseName().toStdString();
    preset.description = "Exported from Halo Studio";
    const halo::Scene& s = model_->scene();
    preset.halos = s.halos;
    preset.settings = s.haloSettings;
    // Also what else applying a preset sets (halo::applyPreset): without them, importing the file
    // back would turn shading on again and drop the label styles, another look than exported.
    preset.hasShading = true;
    preset.shading = s.render.shading;
    preset.hasLabelStyles = s.labels.tint != halo::LabelSettings{}.tint || !s.labels.styles.empty();
    preset.labelStyles.tint = s.labels.tint;
    preset.labelStyles.styles = s.labels.styles;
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
    if (exporting_) {  // the close comes back once the export has ended (MainWindowExport.cpp)
        e->ignore();
        askToCancelExportAndClose();
        return;
    }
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
