// Nothing lost after a kill (issue 41), under Xvfb. The studio cannot be driven from outside, so
// the test starts itself as a child process (--child) that opens a main window autosaving every
// 2 ms (StartOptions::autosaveMs), makes numbered edits and writes autosaves in between (most of
// its time), saying on stdout which edit each autosave holds. The test kills it with SIGKILL at
// random moments, and as soon as an autosave's temporary file shows, so some kills land during an
// autosave (its temporary file is still there after the kill) and some between two. After each
// kill the autosave must be whole and hold exactly the scene of one edit no older than the last
// autosave reported (a half-written file fails to parse or compares unequal). At the end a new
// window restores it through the "Restore unsaved work" question.
#include <QAbstractButton>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMessageBox>
#include <QProcess>
#include <QRandomGenerator>
#include <QTest>
#include <QUndoStack>

#include <csignal>
#include <iostream>

#include "DocumentIO.h"
#include "HaloView.h"
#include "MainWindow.h"
#include "SceneModel.h"
#include "halo/SceneIO.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

constexpr int kDemoSize = 24;

/// Edit number k, made on the scene after edit k-1 (the child through the model, the test on its
/// copy): a halo renamed, the camera turned, the sample distance changed.
void applyEdit(halo::Scene& s, int k) {
    if (!s.halos.empty()) s.halos[0].name = "edit " + std::to_string(k);
    s.camera.orbit(1.0, 0.5);
    s.render.sampleDistance = 0.5 + (k % 17) * 0.05;
}

/// The scene after edits 1..k.
std::vector<halo::Scene> scenesUpTo(int k) {
    std::vector<halo::Scene> out{demoDocument(kDemoSize).scene};
    for (int i = 1; i <= k; ++i) {
        halo::Scene s = out.back();
        applyEdit(s, i);
        out.push_back(s);
    }
    return out;
}

void setNames() {
    // The studio's own names: the child and the restoring window use the studio's autosave path.
    QCoreApplication::setOrganizationName("HaloStudio");
    QCoreApplication::setApplicationName("halo-studio");
}

/// The child: edits and autosaves until it is killed.
int runChild() {
    setNames();
    StartOptions o = test::startOptions(kDemoSize, QSize(480, 360));
    o.autosaveMs = 2;
    MainWindow w(o);
    w.show();
    while (!w.model()->volume()) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    for (int k = 1; k < 1000000; ++k) {
        w.model()->edit("edit", [k](halo::Scene& s) { applyEdit(s, k); });
        std::cout << "edit " << k << std::endl;
        // Mostly autosaving, so that a kill often lands inside a write.
        if (k % 2 == 0) {
            for (int i = 0; i < 20; ++i) w.writeAutosave();
            std::cout << "saved " << k << std::endl;
        }
        QCoreApplication::processEvents();  // the autosave timer writes too
    }
    return 0;
}

/// The last "WORD k" line of the child's output; -1 when none.
int lastNumber(const QString& out, const QString& word) {
    const QStringList lines = out.split('\n', Qt::SkipEmptyParts);
    for (auto it = lines.rbegin(); it != lines.rend(); ++it)
        if (it->startsWith(word + " ")) return it->mid(word.size() + 1).toInt();
    return -1;
}

} // namespace

class TestAutosaveKill : public QObject {
    Q_OBJECT
public:
    QString self;

private slots:
    void initTestCase() {
        // A data and config folder of this test's own: the autosave lives there.
        const QString home = test::outputDir() + "/autosave-kill-home";
        QDir(home).removeRecursively();
        qputenv("XDG_DATA_HOME", (home + "/data").toLocal8Bit());
        qputenv("XDG_CONFIG_HOME", (home + "/config").toLocal8Bit());
        setNames();
    }

    void killedAnyTimeLeavesTheLastAutosaveWhole() {
        const QString path = MainWindow::autosavePath();
        const QString tmp = QFileInfo(path).absolutePath() + "/.~autosave.json.tmp";
        QVERIFY(path.startsWith(test::outputDir()));
        int during = 0, between = 0, rounds = 0;
        halo::Scene last;
        while ((during < 2 || between < 2) && rounds < 30) {
            ++rounds;
            QProcess child;
            child.setProcessChannelMode(QProcess::SeparateChannels);
            child.start(self, {"--child"});
            QVERIFY2(child.waitForStarted(20000), qPrintable(child.errorString()));
            QString out;
            QElapsedTimer t;
            t.start();
            while (lastNumber(out, "saved") < 0 && t.elapsed() < 60000) {
                child.waitForReadyRead(100);
                out += QString::fromUtf8(child.readAllStandardOutput());
            }
            QVERIFY2(lastNumber(out, "saved") >= 0, "the child made no autosave within 60 s");
            // Odd rounds: a random moment in the next half second. Even rounds: as soon as an
            // autosave's temporary file shows (the write may still finish before the signal lands;
            // what the folder holds after the kill says which it was).
            QTest::qWait(int(QRandomGenerator::global()->bounded(20, 500)));
            if (rounds % 2 == 0) {
                QElapsedTimer poll;
                poll.start();
                while (!QFileInfo::exists(tmp) && poll.elapsed() < 3000) {
                }
            }
            ::kill(pid_t(child.processId()), SIGKILL);
            QVERIFY(child.waitForFinished(10000));
            out += QString::fromUtf8(child.readAllStandardOutput());
            const int saved = lastNumber(out, "saved"), edited = lastNumber(out, "edit");
            const bool midWrite = QFileInfo::exists(tmp);
            (midWrite ? during : between)++;

            halo::Scene s;
            try {
                s = halo::readSceneFile(path.toStdString());
            } catch (const std::exception& e) {
                QFAIL(qPrintable(QString("round %1: the autosave does not load: %2").arg(rounds).arg(e.what())));
            }
            // Edits saved..edited+1 are what the file may hold (a timer's autosave or an edit not
            // yet reported may have come after the last line).
            const std::vector<halo::Scene> scenes = scenesUpTo(edited + 1);
            int held = -1;
            for (int k = std::max(0, saved); k <= edited + 1 && held < 0; ++k)
                if (scenes[std::size_t(k)] == s) held = k;
            qInfo("round %d: killed %s after edit %d, last autosave reported %d; the file holds edit %d", rounds,
                  midWrite ? "during an autosave" : "between autosaves", edited, saved, held);
            QVERIFY2(held >= 0, qPrintable(QString("round %1: the autosave is not the scene of any edit from %2 to %3")
                                               .arg(rounds).arg(saved).arg(edited + 1)));
            last = s;
        }
        qInfo("%d kills: %d during an autosave, %d between autosaves", rounds, during, between);
        QVERIFY2(during >= 1, "no kill landed during an autosave");
        QVERIFY2(between >= 1, "no kill landed between autosaves");

        // Restart: the window offers the autosave; Yes restores it, marked as unsaved.
        StartOptions o = test::startOptions(kDemoSize, QSize(640, 480));
        o.offerRestore = true;
        bool asked = false;
        test::whenModal<QMessageBox>([&asked](QMessageBox* b) {
            asked = true;
            b->button(QMessageBox::Yes)->click();
        });
        MainWindow w(o);
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(asked, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->scene() == last, 30000);
        QVERIFY(!w.model()->undoStack()->isClean());
        w.model()->undoStack()->setClean();
    }
};

int main(int argc, char** argv) {
    QSurfaceFormat fmt;
    fmt.setVersion(4, 5);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(fmt);
    QApplication app(argc, argv);
    if (argc > 1 && std::string(argv[1]) == "--child") return runChild();
    TestAutosaveKill t;
    t.self = QCoreApplication::applicationFilePath();
    return QTest::qExec(&t, argc, argv);
}

#include "test_autosave_kill.moc"
