// The random-use run's file actions (MonkeyRun.h): through the File menu and its file dialog,
// answered by typing a path into the dialog's name field, as a user does. Opening a scan or a new
// demo replaces the document and its undo history; the run checks the history it ends (undo all
// gives that document's start, redo all its last step) before, and starts a new one after. Halo
// presets and transfer functions are exported to a temporary folder and imported back, and what
// comes back is compared with what went out.
#include "MonkeyRun.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <QThread>
#include <QUndoStack>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>

#include "MainWindow.h"
#include "SceneModel.h"
#include "halo/LabelMap.h"
#include "halo/SceneIO.h"
#include "halo/TransferFunctionIO.h"
#include "halo/Volume.h"

namespace studio::test {

namespace {

/// Small shared scans (HALO_SHARED_DATA, /work/shared/data/README.md); the last lies on the grid
/// of the AAL atlas, the one label map.
const char* kScans[] = {"headsq_quarter/quarter.nhdr", "tooth_ct/tooth_103x94x161_uint8.raw", "nifti_ch2/ch2.nii.gz"};
const char* kAtlasScan = "nifti_ch2/ch2.nii.gz";
const char* kAtlas = "nifti_ch2/aal.nii.gz";

QString shared(const char* rel) { return QFileInfo(QString(HALO_SHARED_DATA) + "/" + rel).absoluteFilePath(); }

/// The halos with the focus points of `like` where the focus is on: an imported preset's focus
/// starts at the structure at the view's centre (MainWindow::applyTemplate), not where it was.
std::vector<halo::HaloParams> focusAsIn(std::vector<halo::HaloParams> halos, const std::vector<halo::HaloParams>& like) {
    for (std::size_t i = 0; i < halos.size() && i < like.size(); ++i)
        if (halos[i].focus.enabled) halos[i].focus.point = like[i].focus.point;
    return halos;
}

/// A ramp's points as "pos:r,g,b,a ...", 17 digits: for the log.
std::string rampText(const halo::ColorRamp& r) {
    std::ostringstream o;
    o.precision(17);
    o << "[";
    for (const auto& p : r.points()) o << " " << p.pos << ":" << p.rgba.r << "," << p.rgba.g << "," << p.rgba.b << "," << p.rgba.a;
    o << " ]";
    return o.str();
}

} // namespace

QAction* Monkey::findMenuAction(const QString& menu, const QString& prefix) {
    for (QAction* m : w_.menuBar()->actions())
        if (m->menu() && QString(m->menu()->title()).remove('&') == menu)
            for (QAction* a : m->menu()->actions())
                if (QString(a->text()).remove('&').startsWith(prefix)) return a;
    return nullptr;
}

void Monkey::watch() {
    if (QWidget* p = QApplication::activePopupWidget()) p->close();
    QWidget* m = QApplication::activeModalWidget();
    if (!m) return;
    if (!answering_) {
        if (auto* d = qobject_cast<QDialog*>(m)) d->reject();
        else m->close();
        return;
    }
    // A file action: its file dialog is answered once its own loop runs (a dialog closed before
    // exec() enters its loop leaves exec() waiting forever); its progress dialog is left to finish.
    auto* d = qobject_cast<QFileDialog*>(m);
    if (!d || answer_.isEmpty() || !d->isVisible() || QThread::currentThread()->loopLevel() <= answerLevel_) return;
    // Qt's dialog may put its first selection back once its folder has loaded (test_export's Save
    // as): the path is typed again until the dialog holds it.
    d->selectFile(answer_);
    if (auto* name = d->findChild<QLineEdit*>("fileNameEdit")) name->setText(answer_);
    if (QFileInfo(d->selectedFiles().value(0)).absoluteFilePath() == answer_) {
        answer_.clear();
        answered_ = true;
        QMetaObject::invokeMethod(d, "accept");
    } else if (++answerTicks_ > 130) {
        answer_.clear();
        d->reject();
    }
}

bool Monkey::answerFileDialog(const QString& actionPrefix, const QString& path) {
    QAction* a = findMenuAction("File", actionPrefix);
    if (!a || !a->isEnabled()) return false;
    answering_ = true;
    answer_ = QFileInfo(path).absoluteFilePath();
    answerLevel_ = QThread::currentThread()->loopLevel();
    answerTicks_ = 0;
    answered_ = false;
    a->trigger();  // the dialog's loop runs in here; so does the file's loading
    answering_ = false;
    answer_.clear();
    return answered_;
}

std::string Monkey::checkSegment() {
    QUndoStack* u = w_.model()->undoStack();
    QAction* undo = w_.findChild<QAction*>("Undo");
    QAction* redo = w_.findChild<QAction*>("Redo");
    const int at = u->index();
    const halo::Scene now = w_.model()->scene();
    // The last scene is the history's last step: the run may be at an undone step.
    while (u->canRedo()) redo->trigger();
    settleEvents();
    if (std::string e = checkScene(true); !e.empty()) return "redoing to the last step: " + e;
    const halo::Scene last = w_.model()->scene();
    const int top = u->index();
    while (u->canUndo()) undo->trigger();
    settleEvents();
    if (!known_.empty() && known_[0] && !(w_.model()->scene() == states_[0]))
        return "undo all does not give the document's starting scene: " + sceneDifference(states_[0], w_.model()->scene());
    while (u->canRedo()) redo->trigger();
    settleEvents();
    if (u->index() < top) return "redo all stops before the last step";
    if (!(w_.model()->scene() == last))
        return "redo all does not give the last scene: " + sceneDifference(last, w_.model()->scene());
    // Back where the user was, so that the check changes nothing the run goes on from.
    while (u->index() > at) undo->trigger();
    settleEvents();
    if (!(w_.model()->scene() == now)) return "undoing back to step " + std::to_string(at) + " gives another scene";
    return {};
}

void Monkey::startSegment() {
    // A new document: a new history, whose start is this scene.
    states_.assign(1, w_.model()->scene());
    known_.assign(1, true);
    prevIndex_ = 0;
    ++segments_;
}

std::string Monkey::replaceDocument(const std::string& what, const std::function<bool()>& open) {
    if (std::string e = checkSegment(); !e.empty()) {
        failure_ = "before " + what + ", the history of the document it replaces: " + e;
        return what;
    }
    const auto volumeBefore = w_.model()->volume();
    if (!open()) {
        failure_ = what + ": no file dialog came, or it did not take the path";
        return what;
    }
    settleEvents();
    QUndoStack* u = w_.model()->undoStack();
    if (w_.model()->volume() == volumeBefore) {
        failure_ = what + ": the document was not replaced (see the error above)";
        return what;
    }
    if (u->count() != 0 || !u->isClean()) failure_ = what + ": the new document's history is not empty and clean";
    startSegment();
    return what + " (document " + std::to_string(segments_) + ")";
}

std::string Monkey::openScan() {
    const char* rel = kScans[randInt(0, int(std::size(kScans)) - 1)];
    // Off unless HALO_MONKEY_SCANS=1 (the long run): a scan makes every frame after it slow, and a
    // seed of the short run that drew one early ran past QtTest's 5 minutes on a loaded machine.
    // fileActions opens two scans in every run.
    const char* scans = std::getenv("HALO_MONKEY_SCANS");
    if (!scans || std::string(scans) != "1") return std::string("open scan ") + rel + ": off (HALO_MONKEY_SCANS)";
    const QString path = shared(rel);
    if (!QFileInfo::exists(path)) return std::string("open scan: ") + rel + " absent (skipped)";
    const std::string what = std::string("open scan ") + rel;
    const std::string done = replaceDocument(what, [&] { return answerFileDialog("Open…", path); });
    if (failure_.empty() && w_.model()->scene().volume.path != path.toStdString())
        failure_ = what + ": the scene names " + w_.model()->scene().volume.path;
    return done;
}

std::string Monkey::newDocument() {
    return replaceDocument("File > New", [&] {
        QAction* a = findMenuAction("File", "New");
        if (!a) return false;
        a->trigger();
        return true;
    });
}

std::string Monkey::openLabelMap() {
    const QString path = shared(kAtlas);
    if (!QFileInfo::exists(path)) return "open label map: absent (skipped)";
    // On its own scan the atlas loads; on another it is refused, the scene left as it was.
    const bool fits = w_.model()->scene().volume.path == shared(kAtlasScan).toStdString();
    const halo::Scene before = w_.model()->scene();
    const int steps = w_.model()->undoStack()->index();
    const std::string what = std::string("open label map ") + kAtlas + (fits ? "" : " on another scan");
    if (!answerFileDialog("Open label map", path)) {
        failure_ = what + ": no file dialog came, or it did not take the path";
        return what;
    }
    settleEvents();
    const SceneModel* m = w_.model();
    if (fits && (!m->activeLabels() || m->scene().labels.path != path.toStdString()))
        failure_ = what + ": the label map is not the scene's active one (scene names '" + m->scene().labels.path + "')";
    if (!fits && (!(m->scene() == before) || m->undoStack()->index() != steps))
        failure_ = what + ": a refused label map changed the scene or its history";
    return what;
}

std::string Monkey::presetRoundTrip() {
    const QString file = tmp_.filePath(QString("preset-%1.json").arg(++exports_));
    const halo::Scene before = w_.model()->scene();
    const int steps = w_.model()->undoStack()->index();
    const std::string what = "export and import halo preset " + QFileInfo(file).fileName().toStdString();
    const bool dialog = answerFileDialog("Export halo preset", file);
    if (before.halos.empty()) {
        // Nothing a preset could hold (it needs a halo): refused before any dialog, nothing written.
        if (dialog || QFileInfo::exists(file)) failure_ = what + ": a preset of no halos was written";
        return what + " (no halos: refused)";
    }
    if (!dialog || !QFileInfo::exists(file)) {
        failure_ = what + ": export wrote no file";
        return what;
    }
    if (!(w_.model()->scene() == before) || w_.model()->undoStack()->index() != steps) {
        failure_ = what + ": exporting changed the scene or its history";
        return what;
    }
    halo::HaloPreset p;
    try {
        p = halo::readPresetFile(file.toStdString());
    } catch (const std::exception& e) {
        failure_ = what + ": the exported preset does not read back: " + e.what();
        return what;
    }
    if (!(p.halos == before.halos) || !(p.settings == before.haloSettings))
        failure_ = what + ": the exported preset's halos or halo settings are not the scene's";
    halo::Scene expected = before;
    halo::applyPreset(expected, p);
    if (!(expected == before)) failure_ = what + ": the preset does not carry the scene's look: " + sceneDifference(before, expected);
    if (!failure_.empty()) return what;
    if (!answerFileDialog("Import halo preset", file)) {
        failure_ = what + ": the import's file dialog did not take the path";
        return what;
    }
    settleEvents();
    halo::Scene got = w_.model()->scene();
    got.halos = focusAsIn(got.halos, before.halos);
    if (!(got == before)) failure_ = what + ": importing it back gives another scene: " + sceneDifference(before, got);
    return what;
}

std::string Monkey::transferFunctionRoundTrip() {
    const QString file = tmp_.filePath(QString("tf-%1.vp.json").arg(++exports_));
    const halo::Scene before = w_.model()->scene();
    const std::string what = "export and import transfer function " + QFileInfo(file).fileName().toStdString();
    if (!answerFileDialog("Export transfer function", file) || !QFileInfo::exists(file)) {
        failure_ = what + ": export wrote no file";
        return what;
    }
    if (!answerFileDialog("Import transfer function", file)) {
        failure_ = what + ": the import's file dialog did not take the path";
        return what;
    }
    settleEvents();
    // Through the scan's units and back: positions within 1e-12 (x = lo + p (hi - lo) and back),
    // colours, opacities and the shading terms exactly; nothing else changes.
    const halo::Scene& s = w_.model()->scene();
    const auto& a = before.transferFunction.points();
    const auto& b = s.transferFunction.points();
    bool same = a.size() == b.size();
    for (std::size_t i = 0; same && i < a.size(); ++i)
        same = std::abs(a[i].pos - b[i].pos) <= 1e-12 && a[i].rgba == b[i].rgba;
    if (!same) {
        failure_ = what + ": the transfer function imported back differs: " + rampText(before.transferFunction) +
                   " came back as " + rampText(s.transferFunction);
        return what;
    }
    // What an import sets besides (the shading terms) came back exactly; the rest of the scene is
    // untouched (part by part: a record of the import itself, should the scene keep one, may change).
    const bool untouched = s.render == before.render && s.halos == before.halos && s.haloSettings == before.haloSettings &&
                           s.camera == before.camera && s.clipping == before.clipping && s.labels == before.labels &&
                           s.volume == before.volume && s.annotations == before.annotations;
    if (!untouched) failure_ = what + ": importing it back changed more than the transfer function: " + sceneDifference(before, s);
    return what;
}

std::string Monkey::fileTour() {
    QTimer watcher;
    watcher.setInterval(15);
    QObject::connect(&watcher, &QTimer::timeout, [this] { watch(); });
    watcher.start();
    const bool data = QFileInfo::exists(shared(kAtlasScan)) && QFileInfo::exists(shared(kAtlas));
    auto withTemplate = [&](const QString& name) {
        QAction* a = findMenuAction("Templates", name);
        if (!a) return "no template " + name.toStdString();
        a->trigger();
        settleEvents();
        return "template " + name.toStdString() + "; " + presetRoundTrip();
    };
    const std::vector<std::function<std::string()>> steps = {
        [&] { return withTemplate("Cartoon"); },  // shading off
        [&] { return transferFunctionRoundTrip(); },
        [&] { return data ? replaceDocument("open scan " + std::string(kAtlasScan), [&] {
                                return answerFileDialog("Open…", shared(kAtlasScan)); })
                          : std::string("open scan: shared data absent (skipped)"); },
        [&] { return openLabelMap(); },
        [&] { return withTemplate("Hippocampus halo"); },  // label styles, a halo limited to labels
        [&] { return transferFunctionRoundTrip(); },
        [&] { return data ? replaceDocument("open scan " + std::string(kScans[0]), [&] {
                                return answerFileDialog("Open…", shared(kScans[0])); })
                          : std::string("open scan: shared data absent (skipped)"); },
        [&] { return openLabelMap(); },
        [&] {  // every halo removed (the Halos dock's Remove): no preset to export, and none written
            QDockWidget* d = w_.findChild<QDockWidget*>("HalosDock");
            QAbstractButton* remove = nullptr;
            for (QAbstractButton* b : d ? d->findChildren<QAbstractButton*>() : QList<QAbstractButton*>())
                if (b->text().remove('&') == "Remove") remove = b;
            if (!remove) return std::string("no Remove button in the Halos dock");
            d->show();
            d->raise();
            settleEvents();
            for (int i = 0; i < halo::kMaxHalos && !w_.model()->scene().halos.empty(); ++i)
                QTest::mouseClick(remove, Qt::LeftButton);
            return "remove every halo; " + presetRoundTrip();
        },
        [&] { return newDocument(); },
    };
    for (const auto& step : steps) {
        failure_.clear();
        log_.push_back(step());
        if (!failure_.empty()) return failure_;
        settleEvents();
        if (std::string e = checkScene(false); !e.empty()) return "after " + log_.back() + ": " + e;
        if (std::string e = checkFrame(); !e.empty()) return "after " + log_.back() + ": " + e;
    }
    return checkSegment();
}

std::string Monkey::fileAction() {
    // A scan's frames take tens of times the demo's (under Xvfb's software GL), every settled frame
    // after it too: scans are rare (about one in 700 actions, and only in the long run).
    const int r = randInt(0, 99);
    if (r < 40) return presetRoundTrip();
    if (r < 80) return transferFunctionRoundTrip();
    if (r < 92) return openLabelMap();
    if (r < 97) return openScan();
    return newDocument();
}

} // namespace studio::test
