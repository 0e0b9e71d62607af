#pragma once
// The random-use ("monkey") run of the studio (issue 41): seeded random gestures through the real
// widgets of a main window (mouse and key events on the docks and the view, menu actions, undo and
// redo, window resizes, dialogs opened and cancelled), with the invariants checked after each one.
#include <QString>
#include <QTemporaryDir>

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "halo/Scene.h"

class QAction;
class QDockWidget;
class QWidget;

namespace studio {
class MainWindow;
}

namespace studio::test {

class Monkey {
public:
    Monkey(MainWindow& w, std::uint64_t seed);

    /// Runs `actions` random actions, then undoes all and redoes all. Returns the first violated
    /// invariant ("" when none); log() says what was done up to there.
    std::string run(int actions);
    /// Each file action once, in an order that reaches them all (MonkeyFiles.cpp): a preset's and
    /// a transfer function's round trip on the demo, the atlas's scan opened and its label map, the
    /// round trips again with labels, another scan (the atlas refused on it), File > New. Returns
    /// the first failure; log() says what was done.
    std::string fileTour();
    const std::vector<std::string>& log() const { return log_; }
    /// Frames checked once rendering settled, for the report.
    int framesChecked() const { return frames_; }
    /// Documents the run used: 1, and one more for each scan opened or File > New.
    int documents() const { return segments_; }

private:
    std::string act();           // one random action, described
    std::string menuAction();
    std::string dockGesture();
    std::string viewGesture();
    std::string undoRedo();
    std::string resizeWindow();
    std::string gesture(QWidget* target, QDockWidget* dock);
    std::string dragFieldGesture(QWidget* f);
    std::string rampGesture(QWidget* r);
    std::string brushGesture(QWidget* b);
    std::string listGesture(QWidget* l);

    // File actions (MonkeyFiles.cpp), through the File menu and its file dialog. Their own checks
    // fail into failure_.
    std::string fileAction();
    std::string openScan();
    std::string newDocument();
    std::string openLabelMap();
    std::string presetRoundTrip();
    std::string transferFunctionRoundTrip();
    /// Checks the history of the document `open` replaces (checkSegment), opens, and starts the
    /// new document's history.
    std::string replaceDocument(const std::string& what, const std::function<bool()>& open);
    /// The action of the menu bar's menu `menu` whose text starts with `prefix` (null: none).
    QAction* findMenuAction(const QString& menu, const QString& prefix);
    /// Triggers the File menu's action whose text starts with `actionPrefix` and types `path` into
    /// the file dialog it opens. False when no dialog came or it did not take the path.
    bool answerFileDialog(const QString& actionPrefix, const QString& path);
    /// The watcher's tick: popups closed, a modal dialog cancelled, or a file action's answered.
    void watch();

    /// After an action: no gesture left open, the scene saves and reloads equal, an undo or redo
    /// lands on the scene that index had.
    std::string checkScene(bool undoRedoAction);
    /// The view shows a whole frame once rendering settles.
    std::string checkFrame();
    /// The document's history: redo all gives its last step, undo all its start, redo all the last
    /// step again; then back to the step the run was at.
    std::string checkSegment();
    void startSegment();
    void settleEvents();
    void closeStrayWindows();

    int randInt(int lo, int hi);  // inclusive
    double randReal(double lo, double hi);
    bool chance(double p);

    MainWindow& w_;
    std::mt19937_64 rng_;
    std::vector<std::string> log_;
    /// The scene seen at each undo index, as far as known (an edit forgets those after it).
    std::vector<halo::Scene> states_;
    std::vector<bool> known_;
    int prevIndex_ = 0;  ///< the undo index before the action being checked
    int frames_ = 0;
    int segments_ = 1;
    std::string failure_;  ///< a file action's failed check
    // A file action's dialog answer (watch()): the path to type, the event-loop level below the
    // dialog's own, ticks tried.
    bool answering_ = false;
    bool answered_ = false;
    QString answer_;
    int answerLevel_ = -1;
    int answerTicks_ = 0;
    QTemporaryDir tmp_;  ///< exported presets and transfer functions
    int exports_ = 0;
};

/// Which parts of two scenes differ, and the first line where their JSON differs: for the log.
std::string sceneDifference(const halo::Scene& a, const halo::Scene& b);

/// The seeds a run uses: HALO_MONKEY_SEED (one), else HALO_MONKEY_SEEDS (comma-separated), else
/// `fixed` plus one from the clock.
std::vector<std::uint64_t> monkeySeeds(const std::vector<std::uint64_t>& fixed);
/// HALO_MONKEY_ACTIONS, else `fallback`.
int monkeyActions(int fallback);

} // namespace studio::test
