#pragma once
// What the studio's window tests (under Xvfb, with a real GL view) share: where they write their
// pictures, the options of a window that restores nothing, waiting for its first full frame,
// answering a modal dialog, and a main() that asks for the GL 4.5 core format the view needs.
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QPointer>
#include <QMessageBox>
#include <QSize>
#include <QString>
#include <QSurfaceFormat>
#include <QTest>
#include <QThread>
#include <QTimer>

#include <functional>

#include "MainWindow.h"

namespace studio::test {

/// HALO_TEST_OUTPUT/studio, made when missing.
inline QString outputDir() {
    const QString d = QStringLiteral(HALO_TEST_OUTPUT) + "/studio";
    QDir().mkpath(d);
    return d;
}

/// A window on the demo phantom of demoSize^3 that restores no layout and offers nothing.
inline StartOptions startOptions(int demoSize, QSize window, bool quietErrors = true) {
    StartOptions o;
    o.demoSize = demoSize;
    o.windowSize = window;
    o.restoreLayout = false;
    o.offerRestore = false;
    o.quietErrors = quietErrors;
    return o;
}

/// A net under every window test: a message box or file dialog that stays up for a minute was
/// opened by a path the test did not expect and nobody will answer it; it is named and closed,
/// so the test fails on what follows instead of hanging until the test driver's timeout.
/// Started by whenModal, waitReady and the GL test main(), once.
inline void closeForgottenDialogs() {
    static bool started = false;
    if (started) return;
    started = true;
    static QPointer<QWidget> seen;
    static int ticks = 0;
    auto* t = new QTimer(qApp);
    QObject::connect(t, &QTimer::timeout, [] {
        QWidget* m = QApplication::activeModalWidget();
        const bool answerable = qobject_cast<QMessageBox*>(m) || qobject_cast<QFileDialog*>(m);
        if (!answerable || m != seen) {
            seen = answerable ? m : nullptr;
            ticks = 0;
            return;
        }
        if (++ticks < 60) return;
        const auto* box = qobject_cast<QMessageBox*>(m);
        qWarning("a %s '%s'%s%s was up for a minute unanswered; closing it", m->metaObject()->className(),
                 qPrintable(m->windowTitle()), box ? ": " : "", box ? qPrintable(box->text()) : "");
        m->close();
    });
    t->start(1000);
}

/// Calls `act` with the first modal widget of type T once one is up and its own event loop runs
/// (polling, as a modal dialog's exec() runs its own loop). A timer that fired while the dialog
/// was still being shown, before exec() entered its loop, would close it with no loop to end, and
/// exec() would then wait forever; so `act` waits for a loop level above the caller's. Gives up
/// after about 30 s and then closes whatever modal widget is up, with a warning naming it, so that
/// a dialog the test did not expect (an overwrite question, an error) fails the test instead of
/// hanging it until the test driver's timeout.
template <class T>
void whenModal(std::function<void(T*)> act, int triesLeft = 1500, int callerLevel = -1) {
    closeForgottenDialogs();
    if (callerLevel < 0) callerLevel = QThread::currentThread()->loopLevel();
    QTimer::singleShot(20, qApp, [act, triesLeft, callerLevel] {
        QWidget* modal = QApplication::activeModalWidget();
        T* w = qobject_cast<T*>(modal);
        if (w && w->isVisible() && QThread::currentThread()->loopLevel() > callerLevel) {
            act(w);
        } else if (triesLeft > 0) {
            whenModal<T>(act, triesLeft - 1, callerLevel);
        } else if (modal) {
            const auto* box = qobject_cast<QMessageBox*>(modal);
            qWarning("whenModal<%s>: gave up; closing the modal %s '%s'%s%s", T::staticMetaObject.className(),
                     modal->metaObject()->className(), qPrintable(modal->windowTitle()), box ? ": " : "",
                     box ? qPrintable(box->text()) : "");
            modal->close();
        }
    });
}

/// Shows the window and waits for its volume, its GL view and its first full frame.
inline void waitReady(MainWindow& w) {
    closeForgottenDialogs();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->ready(), 30000);
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->refined(), 120000);
}

} // namespace studio::test

/// main() of a window test: the GL 4.5 core format before the application, then the test class.
#define HALO_STUDIO_GL_TEST_MAIN(TestClass)                  \
    int main(int argc, char** argv) {                        \
        QSurfaceFormat fmt;                                  \
        fmt.setVersion(4, 5);                                \
        fmt.setProfile(QSurfaceFormat::CoreProfile);         \
        QSurfaceFormat::setDefaultFormat(fmt);               \
        QApplication app(argc, argv);                        \
        studio::test::closeForgottenDialogs();               \
        TestClass t;                                         \
        return QTest::qExec(&t, argc, argv);                 \
    }
