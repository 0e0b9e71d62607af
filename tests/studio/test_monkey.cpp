// The studio under random use (issue 41), under Xvfb: seeded random gestures through the real
// widgets (MonkeyRun.h); after each, the scene saves and reloads equal and an undo or redo lands
// on the scene its step had; every 25 actions the view settles on a whole frame; at the end undo
// all gives the starting scene and redo all the final one, exactly (halo::Scene's ==). Opening a
// scan (or File > New) starts a new document with a new history: undo all and redo all are
// checked on each document's history before it is replaced, and on the last one at the end
// (MonkeyFiles.cpp). The scans and the label map come from HALO_SHARED_DATA; without it those
// actions are skipped (the log says so).
//
// The short run (ctest studio_monkey): the fixed seeds below, each a regression case, and one seed
// from the clock, printed. A failure prints its seed and the action log; replay it with
//   HALO_MONKEY_SEED=N xvfb-run -a -s "-screen 0 1280x1024x24" build/tests/studio/test_studio_monkey
// The long run: HALO_MONKEY_SEEDS=1,2,3,4 HALO_MONKEY_ACTIONS=1500 (docs/studio.md).
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTest>
#include <QUndoStack>

#include <set>
#include <string>

#include "HaloView.h"
#include "MainWindow.h"
#include "MonkeyRun.h"
#include "RenderService.h"
#include "SceneModel.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

/// Seeds that found a failure, kept once it was fixed: 41 (a camera rotation reloaded an ulp
/// off), 1 (a drag begun while a preview was queued froze the view), 4 (a cut's normal reloaded
/// an ulp off). Since the file actions joined the mix their runs take other paths; the bugs they
/// found are checked after every action all the same (reload equality, a settled frame).
const std::vector<std::uint64_t> kFixedSeeds = {41, 1, 4};

} // namespace

class TestMonkey : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-monkey");
    }

    /// Found by seed 1 (issue 41): a drag begun while a preview was queued on the render worker
    /// dropped it unanswered, and the view, waiting for that answer, never refined again. Every view
    /// request must get an answer (rendered or cancelled), however requests and cancels interleave.
    void everyViewRequestIsAnswered() {
        MainWindow w(test::startOptions(32, QSize(640, 480)));
        test::waitReady(w);
        if (QTest::currentTestFailed()) return;
        RenderService* rs = w.view()->service();
        std::set<quint64> waiting;
        connect(rs, &RenderService::frameReady, this, [&](const FrameResultPtr& r) { waiting.erase(r->id); });
        for (int i = 0; i < 60; ++i) {
            const FrameKind kind = i % 2 ? FrameKind::Preview : FrameKind::Full;
            waiting.insert(rs->requestFrame(w.model()->scene(), 200, 200, kind, 0));
            if (i % 3 == 2) rs->cancelViewFrames();
            if (i % 7 == 0) QTest::qWait(5);
        }
        QTRY_VERIFY2_WITH_TIMEOUT(waiting.empty(), qPrintable(QString("%1 of 60 requests unanswered").arg(waiting.size())), 30000);
        w.model()->undoStack()->setClean();
    }

    /// Found by the long run under UBSan (seed 8, issue 41): a window closed with unsaved changes
    /// is deleted with an unclean undo stack, whose destructor says the history became clean; that
    /// signal reached MainWindow::updateTitle while ~QWidget deleted the children, the window's
    /// own parts already gone (undefined behaviour). No signal of a child may reach the window
    /// then: a probe on the same signal finds no connection to it left.
    void closingWithUnsavedChangesCallsNothingOnTheWindow() {
        auto* w = new MainWindow(test::startOptions(32, QSize(640, 480)));
        test::waitReady(*w);
        if (QTest::currentTestFailed()) return;
        w->model()->edit("Background", [](halo::Scene& s) { s.render.background = {0.2, 0.3, 0.4, 1}; });
        QUndoStack* stack = w->model()->undoStack();
        QVERIFY(!stack->isClean());
        bool emitted = false, stillConnected = false;
        QObject* window = w;
        connect(stack, &QUndoStack::cleanChanged, [&, stack, window] {
            emitted = true;
            stillConnected |= QObject::disconnect(stack, SIGNAL(cleanChanged(bool)), window, nullptr);
        });
        w->close();
        delete w;
        QVERIFY2(emitted, "the undo stack's destructor did not say the history became clean: the case is not reached");
        QVERIFY2(!stillConnected, "the undo stack was still connected to the window while the window was deleted");
    }

    /// Each file action of the run once (Monkey::fileTour), so that every one is known to work
    /// whatever the seeds draw: a halo preset exported and imported back gives the scene exported
    /// (the focus point aside; Cartoon's shading off, the hippocampus template's label styles), a
    /// transfer function comes back with positions within 1e-12 and colours, opacities and shading
    /// exactly, the atlas loads on its scan and is refused on another, a scene without halos exports
    /// no preset (it would not import), and each scan or File > New
    /// starts a document whose history is empty, the one before checked (undo all, redo all).
    void fileActions() {
        MainWindow w(test::startOptions(32, QSize(820, 600)));
        test::waitReady(w);
        if (QTest::currentTestFailed()) return;
        test::Monkey m(w, 0);
        const std::string err = m.fileTour();
        std::string log;
        for (const std::string& line : m.log()) log += "  " + line + "\n";
        qInfo("file actions:\n%s", log.c_str());
        QVERIFY2(err.empty(), err.c_str());
        QVERIFY2(log.find("remove every halo; export and import halo preset preset-5.json (no halos: refused)") != std::string::npos,
                 "the scene without halos was not reached");
        if (!QFileInfo::exists(HALO_SHARED_DATA "/nifti_ch2/aal.nii.gz"))
            qInfo("%s", "the shared scans are absent (HALO_SHARED_DATA): only the demo's round trips ran");
        else QCOMPARE(m.documents(), 4);
        w.model()->undoStack()->setClean();
    }

    /// One row a seed: each seed has QtTest's 300 s per test function to itself.
    void randomUse_data() {
        QTest::addColumn<quint64>("seed");
        for (const std::uint64_t seed : test::monkeySeeds(kFixedSeeds))
            QTest::newRow(qPrintable(QString("seed %1").arg(seed))) << quint64(seed);
    }

    void randomUse() {
        QFETCH(quint64, seed);
        const int actions = test::monkeyActions(200);
        QElapsedTimer t;
        t.start();
        // A small demo and window: frames settle quickly, so the run stays short.
        StartOptions o = test::startOptions(32, QSize(820, 600));
        MainWindow w(o);
        test::waitReady(w);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(w.model()->undoStack()->index(), 0);
        test::Monkey m(w, seed);
        const std::string err = m.run(actions);
        if (!err.empty()) {
            std::string log;
            for (const std::string& line : m.log()) log += "  " + line + "\n";
            qWarning("monkey seed %llu failed %s\naction log:\n%sreplay: HALO_MONKEY_SEED=%llu HALO_MONKEY_ACTIONS=%d "
                     "xvfb-run -a -s \"-screen 0 1280x1024x24\" build/tests/studio/test_studio_monkey randomUse",
                     (unsigned long long)seed, err.c_str(), log.c_str(), (unsigned long long)seed, actions);
            QFAIL(qPrintable(QString("seed %1: %2").arg(seed).arg(QString::fromStdString(err))));
        }
        // The window as the run left it, to look at.
        w.grab().save(test::outputDir() + QString("/monkey-seed-%1.png").arg(seed));
        qInfo("monkey seed %llu: %d actions, %d documents, %d settled frames, %d undo steps at the end, %.1f s",
              (unsigned long long)seed, actions, m.documents(), m.framesChecked(), w.model()->undoStack()->count(),
              t.elapsed() / 1000.0);
        w.model()->undoStack()->setClean();  // nothing to ask about on close
        w.close();
    }
};

HALO_STUDIO_GL_TEST_MAIN(TestMonkey)

#include "test_monkey.moc"
