#pragma once
// The main window: the view in the centre, one dock per editor (stable object names, layout kept
// with QSettings), menus for files, templates and views, autosave. It wires the docks to the
// model; the docks know nothing of it.
#include <QMainWindow>
#include <QPointF>
#include <QTimer>

#include "DocumentIO.h"
#include "ExportDialog.h"
#include "RenderService.h"
#include "SheetDialog.h"
#include "TurntableDialog.h"

class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;

namespace studio {

class HaloView;
class OrientationDialog;
class SceneModel;

struct StartOptions {
    QString file;              ///< volume, scene or figure to open
    QString screenshot;        ///< save the window once the first full frame is drawn, then quit
    QString dock;              ///< dock to raise (object name or short name)
    QString templateName;      ///< built-in template name or preset file applied at start
    QString labels;            ///< label map opened at start, for the volume
    QString orient;            ///< orientation code given at start (--orient), for a scan that stores none
    int demoSize = 192;
    QSize windowSize;          ///< empty: the saved geometry or a default
    int halo = -1;             ///< halo to select
    QPointF focusClick{-1, -1};///< place the focus at this fraction of the view at start
    bool focusTool = false;
    bool restoreLayout = true;
    bool offerRestore = true;  ///< ask to restore an autosave
    bool quietErrors = false;  ///< errors to stderr instead of dialogs (tests, screenshots)
    QString exportPath;        ///< export the figure through Export figure's path, then quit
    QSize exportSize;          ///< its size; empty: the scene's output size
    double exportDpi = 0;      ///< its print resolution (dots per inch); 0 writes none
    int autosaveMs = 0;        ///< autosave interval; 0: every minute (the kill test uses a short one)
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const StartOptions& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    SceneModel* model() const { return model_; }
    HaloView* view() const { return view_; }
    /// Finds a dock by object name ("HalosDock") or short name ("halos").
    QDockWidget* dock(const QString& name) const;

    /// Opens a volume, scene, figure or preset; false (and a message) when it cannot.
    bool openPath(const QString& path);
    /// Loads a label map for the current volume and records it in the scene (one undo step);
    /// false (and a message naming the file and the problem) when it cannot.
    bool openLabels(const QString& path);
    bool saveSceneTo(const QString& path);
    /// Applies a built-in template or a preset file as one undo step.
    bool applyTemplate(const QString& nameOrFile);
    /// After a template: says what it needs that the scan lacks and offers the step (a label map
    /// to open; the focus, placed at the view's centre, to move with the focus tool).
    /// `kept`: what the template kept of an imported transfer function (keptByTemplate), said
    /// in the status line with the steps' messages.
    void offerTemplateSteps(const QString& templateName, bool focusPlaced, const QString& kept);
    /// Renders the figure and writes it with the scene in its metadata.
    bool exportFigure(const ExportOptions& o, QString* error = nullptr);
    /// Renders a turntable of the scene (MainWindowTurntable.cpp) with progress and cancel.
    bool exportTurntable(const TurntableOptions& o, QString* error = nullptr);
    /// Renders a figure sheet of the current scene and writes it (MainWindowSheet.cpp).
    bool exportSheet(const SheetOptions& o, QString* error = nullptr);
    /// Imports a transfer function from 3D Slicer or ParaView (MainWindowTransferFunction.cpp) as
    /// one undo step: `presetName`, or the only preset, or the one picked from a list of names.
    /// False (and a message naming the file, preset and field) when it cannot, or is cancelled.
    bool importTransferFunction(const QString& path, const QString& presetName = {});
    /// Writes the transfer function in the scan's units: .vp.json (Slicer 5) or .json (ParaView).
    bool exportTransferFunction(const QString& path);
    QString documentPath() const { return documentPath_; }

    /// Where the autosave lives, and writing it now (the timer does it every minute).
    static QString autosavePath();
    void writeAutosave();
    /// Loads the autosave: the scene keeps the file name it had and is marked modified.
    bool restoreAutosave();
    /// Help > User guide: docs/studio.md, bundled, in a window beside the work.
    void showUserGuide();
    /// What the status bar says while nothing else is said, until a file is opened.
    QString startHint() const;
    /// The bar above the view that says the scan stores no orientation (MainWindowOrientation.cpp);
    /// visible while the scene's orientation is not known (halo::sceneOrientationKnown).
    QWidget* orientationNotice() const { return orientationNotice_; }
    /// Set orientation…: opens the dialog (window-modal, not blocking); its OK sets the scene's
    /// orientation as one undo step. Null without a volume.
    OrientationDialog* openOrientationDialog();

    /// The style a newly opened scan takes from `current`: the scan start template when `current`
    /// is the built-in demo as it came (`untouched`), else `current` itself.
    static halo::Scene styleForNewScan(const halo::Scene& current, bool untouched);
    static constexpr const char* kScanStartTemplate = "dark-depth-halo";

protected:
    void closeEvent(QCloseEvent*) override;
    void dragEnterEvent(QDragEnterEvent*) override;
    void dropEvent(QDropEvent*) override;

private:
    void buildDocks();
    void buildMenus();  // MainWindowMenus.cpp
    void buildFileMenu();
    void buildEditMenu();
    void buildTemplatesMenu();
    void buildViewMenu();
    void buildOrientationMenu(QMenu* menu);
    /// Makes the central widget: the orientation notice above the view.
    void buildOrientationNotice();
    void updateOrientationNotice();
    void buildHelpMenu();
    /// The questions opening a file may put to the user (none in the export and screenshot modes).
    OpenQuestions openQuestions();
    /// Opens `path` of `kind` (not a preset) with `style`'s halos for a volume; the document
    /// changes only when it succeeds.
    bool openAs(const QString& path, FileKind kind, const halo::Scene& style);
    QDockWidget* addDock(QWidget* panel, const QString& objectName, const QString& title, Qt::DockWidgetArea area);
    void setDocument(Document d, const QString& path);
    bool loadWithProgress(const QString& title, const std::function<Document(const Progress&)>& load, Document& out);
    /// Runs `work` with a progress dialog and Cancel; false (and the error shown) when it fails.
    bool runWithProgress(const QString& title, const std::function<void(const Progress&)>& work);
    void showError(const QString& title, const QString& message);
    void updateTitle();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    bool maybeSave();
    void saveScene(bool saveAs);
    void exportFigureInteractive();
    void exportTurntableInteractive();
    void exportSheetInteractive();
    /// Waits for export `id` on the render worker with a progress dialog whose Cancel stops it
    /// (MainWindowExport.cpp). The window's editors are disabled meanwhile, but the window is not
    /// blocked by a modal dialog, so closing it asks whether to cancel the export.
    FrameResultPtr waitForExport(quint64 id, const QString& label);
    void askToCancelExportAndClose();
    void importPreset();
    void importTransferFunctionInteractive();
    void exportTransferFunctionInteractive();
    void openLabelsInteractive();
    void exportPreset();
    void standardView(int view);
    void resetView();
    void startup();  // MainWindowStartup.cpp, with takeScreenshot
    void offerAutosaveRestore();
    /// `refined`: called for a full frame on screen (exit 0), else for a failure (exit 1).
    void takeScreenshot(bool refined);

    StartOptions opt_;
    SceneModel* model_;
    HaloView* view_;
    QString documentPath_;
    QList<QDockWidget*> docks_;
    QMenu* recentMenu_ = nullptr;
    QLabel* frameLabel_;
    QProgressBar* progress_;
    QToolButton* cancel_;
    QTimer autosave_;
    ExportOptions lastExport_;
    TurntableOptions lastTurntable_;
    bool exporting_ = false;          // waitForExport is running
    bool closeAfterExport_ = false;   // the user chose to cancel the export and close
    SheetOptions lastSheet_;
    bool screenshotTaken_ = false;
    bool showHint_ = true;
    QWidget* orientationNotice_ = nullptr;
    QLabel* orientationText_ = nullptr;
};

} // namespace studio
