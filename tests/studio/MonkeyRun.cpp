// The random-use run (MonkeyRun.h). Every action is a gesture a user can make: mouse and key
// events sent to the widgets, menu actions triggered, the window resized. Nothing edits the model
// directly; the model is only read, to check the invariants and to find where the cut handles are.
#include "MonkeyRun.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QImage>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QRadioButton>
#include <QSlider>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

#include <chrono>
#include <cstdlib>
#include <sstream>

#include "AngularBrush.h"
#include "DragField.h"
#include "HaloView.h"
#include "MainWindow.h"
#include "RampEditor.h"
#include "SceneModel.h"
#include "halo/CutHandles.h"
#include "halo/SceneIO.h"

namespace studio::test {

namespace {

void send(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::KeyboardModifiers mods = {}) {
    const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(button);
    QMouseEvent e(type, pos, w->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : button, buttons, mods);
    QCoreApplication::sendEvent(w, &e);
}

/// Press, moves in `steps`, release: one drag, as the window system delivers it.
void drag(QWidget* w, QPointF from, QPointF to, Qt::MouseButton b, Qt::KeyboardModifiers mods, int steps) {
    send(w, QEvent::MouseButtonPress, from, b, mods);
    for (int i = 1; i <= steps; ++i) send(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), b, mods);
    send(w, QEvent::MouseButtonRelease, to, b, mods);
}

void wheel(QWidget* w, QPointF at, int delta) {
    QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                  false);
    QCoreApplication::sendEvent(w, &e);
}

std::string name(const QWidget* w) {
    std::string s = w->metaObject()->className();
    if (!w->objectName().isEmpty()) s += " '" + w->objectName().toStdString() + "'";
    if (auto* b = qobject_cast<const QAbstractButton*>(w); b && !b->text().isEmpty())
        s += " \"" + b->text().toStdString() + "\"";
    else if (!w->toolTip().isEmpty())
        s += " (" + w->toolTip().left(40).toStdString() + ")";
    return s;
}

std::string pt(QPointF p) {
    std::ostringstream o;
    o << "(" << int(p.x()) << "," << int(p.y()) << ")";
    return o.str();
}

/// Menu actions that end the document (its undo history with it) or the program.
bool excluded(const QAction* a) {
    const QString t = QString(a->text()).remove('&');
    return t.startsWith("New") || t.startsWith("Quit");
}

void collect(QMenu* m, std::vector<QAction*>& out) {
    for (QAction* a : m->actions()) {
        if (a->isSeparator()) continue;
        if (a->menu()) {
            // Open recent replaces the document and its history.
            if (!QString(a->menu()->title()).remove('&').startsWith("Open recent")) collect(a->menu(), out);
        } else if (!excluded(a)) out.push_back(a);
    }
}

} // namespace

std::string sceneDifference(const halo::Scene& a, const halo::Scene& b) {
    std::string parts;
    auto part = [&](bool same, const char* n) {
        if (!same) parts += std::string(parts.empty() ? "" : ", ") + n;
    };
    part(a.volume == b.volume, "volume");
    part(a.labels == b.labels, "labels");
    part(a.annotations == b.annotations, "annotations");
    part(a.clipping == b.clipping, "clipping");
    part(a.transferFunction == b.transferFunction, "transferFunction");
    part(a.camera == b.camera, "camera");
    part(a.render == b.render, "render");
    part(a.width == b.width && a.height == b.height, "size");
    part(a.halos == b.halos, "halos");
    part(a.haloSettings == b.haloSettings, "haloSettings");
    std::istringstream ja(halo::sceneToJson(a, "/")), jb(halo::sceneToJson(b, "/"));
    std::string la, lb;
    while (std::getline(ja, la) && std::getline(jb, lb))
        if (la != lb) return "differs in " + parts + "; JSON: " + la + " | " + lb;
    return "differs in " + parts + " (the JSON is the same)";
}

Monkey::Monkey(MainWindow& w, std::uint64_t seed) : w_(w), rng_(seed) {}

int Monkey::randInt(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
double Monkey::randReal(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
bool Monkey::chance(double p) { return randReal(0, 1) < p; }

void Monkey::settleEvents() {
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
}

void Monkey::closeStrayWindows() {
    // Dialogs a gesture opened without blocking (the user guide, Set from the views…): cancelled.
    for (QWidget* t : QApplication::topLevelWidgets()) {
        if (t == &w_ || !t->isVisible()) continue;
        if (auto* d = qobject_cast<QDialog*>(t)) d->reject();
        else if (t->windowType() == Qt::Window || qobject_cast<QMenu*>(t)) t->close();
    }
}

std::string Monkey::menuAction() {
    std::vector<QAction*> all;
    for (QAction* a : w_.menuBar()->actions())
        if (a->menu()) collect(a->menu(), all);
    std::vector<QAction*> enabled;
    for (QAction* a : all)
        if (a->isEnabled()) enabled.push_back(a);
    if (enabled.empty()) return "menu: nothing enabled";
    QAction* a = enabled[std::size_t(randInt(0, int(enabled.size()) - 1))];
    const std::string what = "menu \"" + a->text().remove('&').toStdString() + "\"";
    a->trigger();  // a dialog it opens is cancelled by the run's watcher
    return what;
}

std::string Monkey::dragFieldGesture(QWidget* f) {
    const QPointF c(f->width() / 2.0, f->height() / 2.0);
    const int kind = randInt(0, 9);
    if (kind < 6) {
        const int dx = randInt(-120, 120);
        const auto mods = chance(0.3) ? Qt::ShiftModifier : Qt::NoModifier;
        drag(f, c, c + QPointF(dx, randInt(-3, 3)), Qt::LeftButton, mods, randInt(1, 8));
        return "drag " + name(f) + " by " + std::to_string(dx) + (mods ? " shift" : "");
    }
    if (kind < 8) {
        const int d = chance(0.5) ? 120 : -120;
        wheel(f, c, d);
        return "wheel " + name(f) + (d > 0 ? " up" : " down");
    }
    // A click types a value: type one, or cancel with Escape.
    drag(f, c, c, Qt::LeftButton, {}, 0);
    settleEvents();
    QLineEdit* editor = f->findChild<QLineEdit*>();
    const bool typed = editor && editor->isVisible() && chance(0.6);
    if (editor && editor->isVisible()) {
        if (typed) {
            QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(editor, QString::number(randReal(-50, 200), 'f', 2));
            QTest::keyClick(editor, Qt::Key_Return);
        } else {
            QTest::keyClick(editor, Qt::Key_Escape);
        }
    }
    return "click " + name(f) + (typed ? " and type a value" : " and escape");
}

std::string Monkey::rampGesture(QWidget* r) {
    const QPointF at(randReal(0, r->width()), randReal(0, r->height()));
    const int kind = randInt(0, 9);
    if (kind < 5) {
        const QPointF to(randReal(-10, r->width() + 10), randReal(-10, r->height() + 10));
        drag(r, at, to, Qt::LeftButton, {}, randInt(1, 8));
        return "drag " + name(r) + " " + pt(at) + " to " + pt(to);
    }
    if (kind < 7) {
        drag(r, at, at, Qt::RightButton, {}, 0);
        return "right-click " + name(r) + " " + pt(at);
    }
    if (kind < 8) {
        QTest::mouseDClick(r, Qt::LeftButton, {}, at.toPoint());
        return "double-click " + name(r) + " " + pt(at);
    }
    drag(r, at, at, Qt::LeftButton, {}, 0);
    QTest::keyClick(r, Qt::Key_Delete);
    return "click " + name(r) + " " + pt(at) + " and Delete";
}

std::string Monkey::brushGesture(QWidget* b) {
    const QPointF at(randReal(0, b->width()), randReal(0, b->height()));
    if (chance(0.2)) {
        wheel(b, at, chance(0.5) ? 120 : -120);
        return "wheel " + name(b);
    }
    const QPointF to(randReal(0, b->width()), randReal(0, b->height()));
    const auto button = chance(0.25) ? Qt::RightButton : Qt::LeftButton;
    const auto mods = chance(0.2) ? Qt::ShiftModifier : Qt::NoModifier;
    drag(b, at, to, button, mods, randInt(1, 10));
    return "brush " + name(b) + " " + pt(at) + " to " + pt(to) + (button == Qt::RightButton ? " right" : "");
}

std::string Monkey::listGesture(QWidget* l) {
    auto* v = static_cast<QListView*>(l);
    const int rows = v->model() ? v->model()->rowCount(v->rootIndex()) : 0;
    if (rows == 0) return "list " + name(l) + ": empty";
    const int row = randInt(0, rows - 1);
    const QRect r = v->visualRect(v->model()->index(row, 0, v->rootIndex()));
    if (!r.isValid() || !v->viewport()->rect().intersects(r)) return "list " + name(l) + ": row hidden";
    // A click at the row's middle (the tick of a halo row is at its left, so a click at 8 px toggles it).
    const QPoint at = chance(0.25) ? QPoint(r.left() + 8, r.center().y()) : r.center();
    QTest::mouseClick(v->viewport(), Qt::LeftButton, {}, at);
    return "click " + name(l) + " row " + std::to_string(row) + " at " + pt(at);
}

std::string Monkey::gesture(QWidget* t, QDockWidget* dock) {
    const std::string where = " [" + dock->objectName().toStdString() + "]";
    if (qobject_cast<DragField*>(t)) return dragFieldGesture(t) + where;
    if (qobject_cast<RampEditor*>(t)) return rampGesture(t) + where;
    if (qobject_cast<AngularBrush*>(t)) return brushGesture(t) + where;
    if (qobject_cast<QListView*>(t)) return listGesture(t) + where;
    if (auto* c = qobject_cast<QComboBox*>(t)) {
        const bool down = chance(0.5);
        QTest::keyClick(c, down ? Qt::Key_Down : Qt::Key_Up);
        return std::string("key ") + (down ? "Down" : "Up") + " on " + name(t) + where;
    }
    if (auto* s = qobject_cast<QAbstractSpinBox*>(t)) {
        const bool up = chance(0.5);
        QTest::keyClick(s, up ? Qt::Key_Up : Qt::Key_Down);
        return std::string("key ") + (up ? "Up" : "Down") + " on " + name(t) + where;
    }
    if (auto* s = qobject_cast<QSlider*>(t)) {
        QTest::keyClick(s, chance(0.5) ? Qt::Key_PageUp : Qt::Key_PageDown);
        return "page key on " + name(t) + where;
    }
    if (auto* b = qobject_cast<QAbstractButton*>(t)) {
        // A check box or radio button is hit on its box and text, not across its whole width.
        const bool box = qobject_cast<QCheckBox*>(b) || qobject_cast<QRadioButton*>(b);
        QTest::mouseClick(b, Qt::LeftButton, {}, box ? QPoint(6, b->height() / 2) : b->rect().center());
        return "click " + name(t) + where;
    }
    return "nothing for " + name(t) + where;
}

std::string Monkey::dockGesture() {
    std::vector<QDockWidget*> docks;
    for (QDockWidget* d : w_.findChildren<QDockWidget*>())
        if (d->widget()) docks.push_back(d);
    QDockWidget* d = docks[std::size_t(randInt(0, int(docks.size()) - 1))];
    // The user brings the dock to the front (its tab, or View > Docks when it was closed).
    d->show();
    d->raise();
    settleEvents();
    std::vector<QWidget*> targets;
    for (QWidget* c : d->widget()->findChildren<QWidget*>()) {
        if (!c->isVisible() || !c->isEnabled() || c->width() < 4 || c->height() < 4) continue;
        if (qobject_cast<DragField*>(c) || qobject_cast<RampEditor*>(c) || qobject_cast<AngularBrush*>(c) ||
            qobject_cast<QListView*>(c) || qobject_cast<QComboBox*>(c) || qobject_cast<QAbstractSpinBox*>(c) ||
            qobject_cast<QSlider*>(c) || qobject_cast<QAbstractButton*>(c))
            targets.push_back(c);
    }
    if (auto* l = qobject_cast<QListView*>(d->widget()); l && l->isVisible()) targets.push_back(l);  // History
    if (targets.empty()) return "dock " + d->objectName().toStdString() + ": nothing to use";
    return gesture(targets[std::size_t(randInt(0, int(targets.size()) - 1))], d);
}

std::string Monkey::viewGesture() {
    HaloView* v = w_.view();
    const QPointF at(randReal(0, v->width()), randReal(0, v->height()));
    const int kind = randInt(0, 9);
    if (kind == 0) {
        wheel(v, at, chance(0.5) ? 120 : -120);
        return "wheel the view at " + pt(at);
    }
    if (kind <= 2 && v->tool() == HaloView::Tool::Cut && w_.model()->volume()) {
        // A handle of the crop box or a cut, where the view draws it (bottom-up pixels).
        const auto handles = halo::cutHandles(w_.model()->scene(), *w_.model()->volume(), v->width(), v->height());
        if (!handles.empty()) {
            const auto& h = handles[std::size_t(randInt(0, int(handles.size()) - 1))];
            const QPointF from(h.screen.x, v->height() - h.screen.y);
            const QPointF to = from + QPointF(randInt(-60, 60), randInt(-60, 60));
            drag(v, from, to, Qt::LeftButton, {}, randInt(2, 8));
            return "drag the cut handle at " + pt(from) + " to " + pt(to);
        }
    }
    const QPointF to = at + QPointF(randInt(-80, 80), randInt(-80, 80));
    const Qt::MouseButton b = chance(0.7) ? Qt::LeftButton : (chance(0.5) ? Qt::RightButton : Qt::MiddleButton);
    Qt::KeyboardModifiers mods;
    if (chance(0.2)) mods |= Qt::ShiftModifier;
    if (chance(0.15)) mods |= Qt::ControlModifier;  // Ctrl+click places the focus
    const int steps = chance(0.3) ? 0 : randInt(1, 8);
    drag(v, at, steps ? to : at, b, mods, steps);
    return std::string(steps ? "drag" : "click") + " the view " + pt(at) + (steps ? " to " + pt(to) : "") +
           " button " + std::to_string(int(b)) + " mods " + std::to_string(int(mods));
}

std::string Monkey::undoRedo() {
    const bool undo = chance(0.6);
    const int times = chance(0.7) ? 1 : randInt(2, 6);
    QAction* a = w_.findChild<QAction*>(undo ? "Undo" : "Redo");
    for (int i = 0; i < times; ++i)
        if (chance(0.5)) {
            a->trigger();
        } else {
            if (undo) QTest::keyClick(&w_, Qt::Key_Z, Qt::ControlModifier);
            else QTest::keyClick(&w_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        }
    return std::string(undo ? "undo" : "redo") + " x" + std::to_string(times);
}

std::string Monkey::resizeWindow() {
    const QSize s(randInt(640, 1100), randInt(480, 820));
    w_.resize(s);
    return "resize to " + std::to_string(s.width()) + "x" + std::to_string(s.height());
}

std::string Monkey::act() {
    // Per thousand. The file actions are few (MonkeyFiles.cpp): each is one or two file dialogs,
    // and a scan's open makes every frame after it slow.
    const int r = randInt(0, 999);
    if (r < 440) return dockGesture();
    if (r < 640) return viewGesture();
    if (r < 790) return undoRedo();
    if (r < 930) return menuAction();
    if (r < 970) return resizeWindow();
    return fileAction();
}

std::string Monkey::checkScene(bool undoRedoAction) {
    SceneModel* m = w_.model();
    // A wheel's zoom stays one interaction until the wheel rests (a timer); every gesture ends.
    QElapsedTimer t;
    t.start();
    while (m->interacting() && t.elapsed() < 3000) QTest::qWait(20);
    if (m->interacting()) return "a gesture left an interaction open";
    const halo::Scene& s = m->scene();
    try {
        const halo::Scene back = halo::sceneFromJson(halo::sceneToJson(s, "/"), "monkey scene", "/");
        if (!(back == s))
            return "the scene does not reload equal to itself (sceneToJson, sceneFromJson): " + sceneDifference(s, back);
    } catch (const std::exception& e) {
        return std::string("the scene does not save and reload: ") + e.what();
    }
    const int idx = m->undoStack()->index();
    if (int(states_.size()) <= idx) {
        states_.resize(std::size_t(idx) + 1);
        known_.resize(std::size_t(idx) + 1, false);
    }
    if (undoRedoAction && known_[std::size_t(idx)] && !(states_[std::size_t(idx)] == s))
        return "undo/redo to step " + std::to_string(idx) + " gives another scene than that step had: " +
               sceneDifference(states_[std::size_t(idx)], s);
    if (!undoRedoAction && idx >= prevIndex_) {
        // An edit pushed the steps after the index before it (an action may push several, e.g. a
        // click adding a curve point and Delete removing it): those are new, only the last is seen.
        // A gesture's edits merge only among themselves, so the steps up to prevIndex_ stand.
        states_.resize(std::size_t(prevIndex_) + 1);
        known_.resize(std::size_t(prevIndex_) + 1);
        states_.resize(std::size_t(idx) + 1);
        known_.resize(std::size_t(idx) + 1, false);
    }
    states_[std::size_t(idx)] = s;
    known_[std::size_t(idx)] = true;
    return {};
}

std::string Monkey::checkFrame() {
    HaloView* v = w_.view();
    // HALO_MONKEY_SETTLE_S: the seconds a frame may take (60), more for a Debug build under the
    // sanitizers on a loaded machine.
    const char* settle = std::getenv("HALO_MONKEY_SETTLE_S");
    const int limitS = settle ? std::max(1, std::atoi(settle)) : 60;
    QElapsedTimer t;
    t.start();
    while (!v->refined() && t.elapsed() < limitS * 1000) QTest::qWait(20);
    if (!v->refined()) {
        const halo::RenderSettings& r = w_.model()->scene().render;
        return "rendering did not settle on a full frame within " + std::to_string(limitS) + " s (view " + std::to_string(v->width()) + "x" +
               std::to_string(v->height()) + ", rendering " + (v->busy() ? "busy" : "idle") + ", visible " +
               std::to_string(v->isVisible()) + ", sample distance " + std::to_string(r.sampleDistance) + ")";
    }
    if (!v->contextError().isEmpty()) return "the view has a GL error: " + v->contextError().toStdString();
    const QImage img = v->grabFramebuffer();
    if (img.isNull() || img.size() != v->size() * v->devicePixelRatio())
        return "the view's frame is missing or not the view's size";
    ++frames_;
    return {};
}

std::string Monkey::run(int actions) {
    // Dialogs opened by a gesture run their own loop: a watcher cancels them, as a user would.
    // A file action's dialog is answered by it instead (watch()).
    QTimer watcher;
    watcher.setInterval(15);
    QObject::connect(&watcher, &QTimer::timeout, [this] { watch(); });
    watcher.start();
    if (std::string e = checkScene(false); !e.empty()) return "at the start: " + e;
    const int frameEvery = 25;
    // HALO_MONKEY_TRACE: each action printed as it ends, with the seconds it and its checks took.
    const bool trace = std::getenv("HALO_MONKEY_TRACE") != nullptr;
    QElapsedTimer clock;
    for (int i = 0; i < actions; ++i) {
        if (trace && i > 0) qInfo("%s (%.2f s)", log_.back().c_str(), clock.elapsed() / 1000.0);
        clock.start();
        prevIndex_ = w_.model()->undoStack()->index();
        failure_.clear();
        std::string what = act();
        const bool undoRedo = what.rfind("undo", 0) == 0 || what.rfind("redo", 0) == 0 ||
                              what.find("HistoryDock") != std::string::npos || what.find("menu \"Undo") == 0 ||
                              what.find("menu \"Redo") == 0;
        std::string line = std::to_string(i);
        line.insert(0, 1, '#');  // not "#" + ...: GCC 12 warns of a memcpy overlap there (-Wrestrict, a false positive)
        log_.push_back(line + " " + what);
        if (!failure_.empty()) return "at #" + std::to_string(i) + ": " + failure_;
        settleEvents();
        closeStrayWindows();
        if (std::string e = checkScene(undoRedo); !e.empty()) return "after #" + std::to_string(i) + ": " + e;
        if ((i + 1) % frameEvery == 0)
            if (std::string e = checkFrame(); !e.empty()) return "after #" + std::to_string(i) + ": " + e;
    }
    if (std::string e = checkFrame(); !e.empty()) return "at the end: " + e;
    // The last document's history; those of the documents it replaced were checked before.
    return checkSegment();
}

std::vector<std::uint64_t> monkeySeeds(const std::vector<std::uint64_t>& fixed) {
    if (const char* one = std::getenv("HALO_MONKEY_SEED")) return {std::strtoull(one, nullptr, 10)};
    std::vector<std::uint64_t> seeds;
    if (const char* many = std::getenv("HALO_MONKEY_SEEDS")) {
        std::stringstream in(many);
        std::string item;
        while (std::getline(in, item, ','))
            if (!item.empty()) seeds.push_back(std::strtoull(item.c_str(), nullptr, 10));
        return seeds;
    }
    seeds = fixed;
    seeds.push_back(std::uint64_t(std::chrono::system_clock::now().time_since_epoch().count()) % 1000000007ull);
    return seeds;
}

int monkeyActions(int fallback) {
    const char* n = std::getenv("HALO_MONKEY_ACTIONS");
    return n ? std::max(1, std::atoi(n)) : fallback;
}

} // namespace studio::test
