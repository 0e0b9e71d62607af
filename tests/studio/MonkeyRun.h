#pragma once
// The random-use ("monkey") run of the studio (issue 41): seeded random gestures through the real
// widgets of a main window (mouse and key events on the docks and the view, menu actions, undo and
// redo, window resizes, dialogs opened and cancelled), with the invariants checked after each one.
#include <QString>

#include <cstdint>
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
    const std::vector<std::string>& log() const { return log_; }
    /// Frames checked once rendering settled, for the report.
    int framesChecked() const { return frames_; }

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

    /// After an action: no gesture left open, the scene saves and reloads equal, an undo or redo
    /// lands on the scene that index had.
    std::string checkScene(bool undoRedoAction);
    /// The view shows a whole frame once rendering settles.
    std::string checkFrame();
    std::string undoAllRedoAll();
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
};

/// The seeds a run uses: HALO_MONKEY_SEED (one), else HALO_MONKEY_SEEDS (comma-separated), else
/// `fixed` plus one from the clock.
std::vector<std::uint64_t> monkeySeeds(const std::vector<std::uint64_t>& fixed);
/// HALO_MONKEY_ACTIONS, else `fallback`.
int monkeyActions(int fallback);

} // namespace studio::test
