// End to end, under Xvfb: the main window on a small demo, a template, a focus point placed by a
// synthetic click on the skull, a figure exported; the figure has halos where the same figure
// without halos has none, and reopening the figure's scene renders the same image.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QStatusBar>
#include <QTextBrowser>
#include <QDockWidget>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QMimeData>
#include <QSettings>
#include <QUrl>
#include <QSurfaceFormat>
#include <QMouseEvent>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include <algorithm>
#include <cmath>

#include "HaloView.h"
#include "DocumentIO.h"
#include "MainWindow.h"
#include "RenderService.h"
#include "SceneModel.h"
#include "halo/Animation.h"
#include "halo/CutHandles.h"
#include "halo/Image.h"
#include "halo/Layers.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

/// Largest normalised value within one voxel of a world point (mm, box centred at the origin).
double valueNear(const halo::Volume& v, glm::dvec3 p) {
    const glm::dvec3 idx = (p + v.extent() * 0.5) / v.spacing() - 0.5;
    double best = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 i = glm::clamp(glm::ivec3(glm::round(idx)) + glm::ivec3(dx, dy, dz), glm::ivec3(0), v.dims() - 1);
                best = std::max(best, v.normalizedAt(i.x, i.y, i.z));
            }
    return best;
}

/// A main window on the demo of `demoSize`^3 at `window`, with the default layout and no offer to
/// restore an autosave.

} // namespace

class TestEndToEnd : public QObject {
    Q_OBJECT
private slots:
    // A scan opened over the demo as it came starts from the scan template on white paper (the
    // demo's phantom-tuned halos covered a CT head's air in lines); once the demo was edited, or
    // over any other scene, the current style is kept as it is.
    void scanOverTheUntouchedDemoStartsFromTheScanTemplate() {
        const halo::Scene demo = demoDocument(8).scene;
        QVERIFY(!demo.volume.builtin.empty());
        halo::Scene expected = demo;
        expected.render.background = halo::RenderSettings{}.background;
        halo::applyPreset(expected, halo::builtinPreset(MainWindow::kScanStartTemplate));
        const halo::Scene fresh = MainWindow::styleForNewScan(demo, true);
        QVERIFY(fresh == expected);
        QVERIFY(!(fresh.halos == demo.halos));
        QCOMPARE(fresh.render.background, glm::dvec4(1, 1, 1, 1));
        QVERIFY(MainWindow::styleForNewScan(demo, false) == demo);
        halo::Scene mine = expected;
        mine.volume.builtin.clear();
        mine.volume.path = "/scans/head.nrrd";
        QVERIFY(MainWindow::styleForNewScan(mine, true) == mine);
    }

    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-e2e");
    }

    void demoTemplateFocusExportReopen() {
        StartOptions o = test::startOptions(64, QSize(900, 640));
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->ready(), 30000);
        QVERIFY2(w.view()->contextError().isEmpty(), qPrintable(w.view()->contextError()));

        // A template: one emissive glow that only shows near a focus point.
        QVERIFY(w.applyTemplate("focus-highlight"));
        QCOMPARE(int(w.model()->scene().halos.size()), 1);
        QVERIFY(w.model()->scene().halos[0].focus.enabled);
        const glm::dvec3 before = w.model()->scene().halos[0].focus.point;

        // The focus tool and a click on the forehead: the ray passes the faint skin and stops
        // in the skull.
        w.view()->setTool(HaloView::Tool::Focus);
        // The first point down the view's centre line whose ray meets bone (the skull's top).
        QPoint at(-1, -1);
        for (int y = 0; y < w.view()->height() && at.y() < 0; y += 2) {
            const auto hit = halo::pickFirstHit(*w.model()->volume(), w.model()->scene(), w.view()->width() / 2.0,
                                                w.view()->height() - y - 0.5, w.view()->width(), w.view()->height());
            if (hit && valueNear(*w.model()->volume(), *hit) > 0.55) at = QPoint(w.view()->width() / 2, y + 4);
        }
        QVERIFY2(at.y() >= 0, "no ray down the view's centre meets the skull");
        const int steps = w.model()->undoStack()->count();
        QTest::mouseClick(w.view(), Qt::LeftButton, {}, at);
        const glm::dvec3 focus = w.model()->scene().halos[0].focus.point;
        QVERIFY(focus != before);
        const double value = valueNear(*w.model()->volume(), focus);
        QVERIFY2(value > 0.55, qPrintable(QString("picked value %1 is not bone").arg(value)));
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().halos[0].focus.point == before);
        w.model()->undoStack()->redo();
        QVERIFY(w.model()->scene().halos[0].focus.point == focus);

        // Export with halos, and the same scene with the halos disabled.
        ExportOptions ex;
        ex.width = 160;
        ex.height = 160;
        ex.transparent = true;
        ex.path = test::outputDir() + "/figure-halos.png";
        QString err;
        QVERIFY2(w.exportFigure(ex, &err), qPrintable(err));
        w.model()->editHalo(0, "off", [](halo::HaloParams& h) { h.enabled = false; });
        ExportOptions plain = ex;
        plain.path = test::outputDir() + "/figure-no-halos.png";
        QVERIFY2(w.exportFigure(plain, &err), qPrintable(err));
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().halos[0].enabled);

        std::string json;
        const halo::Image withHalos = halo::readImage(ex.path.toStdString(), &json);
        const halo::Image without = halo::readImage(plain.path.toStdString());
        QVERIFY(!json.empty());
        QCOMPARE(withHalos.width, 160);
        // Halo pixels: clearly different from the plain figure, warmer (the template's glow is
        // orange), and all near the focus: within radius + transition + the halo's reach.
        const halo::Scene& sc = w.model()->scene();
        halo::Scene exportScene = sc;
        exportScene.width = exportScene.height = 160;
        const glm::dvec3 fp = halo::projectToView(exportScene, *w.model()->volume(), focus, 160, 160);
        const double mmPerPx = sc.camera.orthoHeight / 160.0;
        const double reach = sc.halos[0].focus.radius + sc.halos[0].focus.transition +
                             std::pow(2.0, sc.haloSettings.spreadingPasses) * mmPerPx + 5;
        int changed = 0, warmer = 0, far = 0;
        double warmShift = 0;
        for (int y = 0; y < 160; ++y)
            for (int x = 0; x < 160; ++x) {
                const float* a = withHalos.at(x, y);
                const float* b = without.at(x, y);
                double d = 0;
                for (int c = 0; c < 4; ++c) d = std::max(d, double(std::fabs(a[c] - b[c])));
                if (d <= 0.1) continue;
                ++changed;
                const double shift = (a[0] - a[2]) - (b[0] - b[2]);
                warmShift += shift;
                if (shift > 0.05) ++warmer;
                if (std::hypot(x + 0.5 - fp.x, y + 0.5 - fp.y) * mmPerPx > reach) ++far;
            }
        warmShift /= std::max(1, changed);
        qInfo("halo pixels: %d changed, %d warmer (mean red-blue shift %.3f), %d beyond %.0f mm of the focus",
              changed, warmer, warmShift, far, reach);
        QVERIFY2(changed > 100, "the figure shows no halo");
        QVERIFY2(warmer > changed / 2 && warmShift > 0.1, "the changed pixels are not the template's warm glow");
        QVERIFY2(far == 0, "halo far from the focus point");

        // Reopen the figure: its scene renders the same image.
        const halo::Scene exported = w.model()->scene();
        QVERIFY(w.openPath(ex.path));
        QCOMPARE(w.model()->scene().halos.size(), exported.halos.size());
        QVERIFY(w.model()->scene().halos[0].focus.point == focus);
        ExportOptions again = ex;
        again.path = test::outputDir() + "/figure-reopened.png";
        QVERIFY2(w.exportFigure(again, &err), qPrintable(err));
        const halo::Image reopened = halo::readImage(again.path.toStdString());
        const halo::ImageDifference diff = halo::compareImages(withHalos, reopened);
        qInfo("reopened figure: RMSE %.5f, max %.4f", diff.rmse, diff.maxAbs);
        QVERIFY(diff.rmse < 0.002);

        // Scenes save atomically and load back identical.
        const QString scenePath = test::outputDir() + "/scene.json";
        QVERIFY(w.saveSceneTo(scenePath));
        QVERIFY(w.model()->undoStack()->isClean());
        const halo::Scene saved = halo::readSceneFile(scenePath.toStdString());
        QVERIFY(saved.halos == w.model()->scene().halos);
        QVERIFY(saved.transferFunction == w.model()->scene().transferFunction);

        // Dropping a figure onto the window opens it, and it joins the recent files.
        w.model()->edit("x", [](halo::Scene& s) { s.render.sampleDistance = 1.5; });
        w.model()->undoStack()->setClean();
        auto* mime = new QMimeData;
        mime->setUrls({QUrl::fromLocalFile(again.path)});
        const QPoint centre(w.width() / 2, w.height() / 2);
        QDragEnterEvent enter(centre, Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(centre), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
        QCoreApplication::sendEvent(&w, &drop);
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->scene().render.sampleDistance == exported.render.sampleDistance, 20000);
        QVERIFY(QSettings().value("recentFiles").toStringList().contains(QFileInfo(again.path).absoluteFilePath()));
        delete mime;

        // The view itself draws a refined frame once idle.
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->refined(), 120000);
    }

    void layoutIsKeptBetweenRuns() {
        StartOptions o;
        o.demoSize = 16;
        o.windowSize = QSize(900, 640);
        o.offerRestore = false;
        o.quietErrors = true;
        {
            MainWindow w(o);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QVERIFY(w.dock("history") && w.dock("direction"));
            QCOMPARE(w.dock("history")->objectName(), QString("HistoryDock"));
            w.dock("history")->hide();
            w.dock("direction")->setFloating(true);
            QVERIFY(w.close());
        }
        MainWindow again(o);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(!again.dock("HistoryDock")->isVisible());
        QVERIFY(again.dock("DirectionDock")->isFloating());
        StartOptions fresh = o;
        fresh.restoreLayout = false;
        MainWindow reset(fresh);
        reset.show();
        QVERIFY(QTest::qWaitForWindowExposed(&reset));
        QVERIFY(!reset.dock("DirectionDock")->isFloating());
    }

    void badFilesLeaveTheDocument() {
        StartOptions o = test::startOptions(32, QSize(700, 500));
        MainWindow w(o);
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        const halo::Scene s0 = w.model()->scene();
        const QString bad = test::outputDir() + "/bad-preset.json";
        halo::writeFileAtomic(bad.toStdString(), R"({"format": "halo-studio-halo-preset", "version": 1, "halos": [{"spread": 7}]})");
        QVERIFY(!w.applyTemplate(bad));
        QVERIFY(!w.openPath(test::outputDir() + "/does-not-exist.nrrd"));
        QVERIFY(w.model()->scene() == s0);
        // Autosave writes the modified scene where the next start looks for it.
        w.model()->edit("x", [](halo::Scene& s) { s.render.sampleDistance = 0.75; });
        w.writeAutosave();
        QVERIFY(QFileInfo::exists(MainWindow::autosavePath()));
        QCOMPARE(halo::readSceneFile(MainWindow::autosavePath().toStdString()).render.sampleDistance, 0.75);
        w.model()->undoStack()->setClean();
        w.close();
        QVERIFY(!QFileInfo::exists(MainWindow::autosavePath()));  // a clean exit removes it
    }
    // Export figure renders the whole figure at its own size, whatever the window's: a figure
    // larger than the view and of another aspect equals halo-render's on the saved scene.
    void exportLargerThanTheView() {
        StartOptions o = test::startOptions(64, QSize(600, 800));
        o.templateName = "dark-depth-halo";
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr && !w.model()->scene().halos.empty(), 30000);
        QVERIFY2(w.view()->ready(), qPrintable(w.view()->contextError()));
        QVERIFY(w.view()->width() < 2048 && w.view()->height() < 1536);
        ExportOptions ex;
        ex.width = 2048;
        ex.height = 1536;
        ex.path = test::outputDir() + "/export-2048x1536.png";
        QString err;
        QVERIFY2(w.exportFigure(ex, &err), qPrintable(err));
        const QString scenePath = test::outputDir() + "/export-2048x1536.json";
        QVERIFY(w.saveSceneTo(scenePath));
        const QString ref = test::outputDir() + "/export-2048x1536-halo-render.png";
        QProcess p;
        p.start(QStringLiteral(HALO_RENDER_EXE), {"--scene", scenePath, "--size", "2048x1536", "--out", ref});
        QVERIFY(p.waitForFinished(600000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const halo::Image a = halo::readImage(ex.path.toStdString());
        const halo::Image b = halo::readImage(ref.toStdString());
        QCOMPARE(a.width, 2048);
        QCOMPARE(a.height, 1536);
        const halo::ImageDifference d = halo::compareImages(a, b);
        qInfo("studio export vs halo-render at 2048x1536: RMSE %.6f, max %.4f", d.rmse, d.maxAbs);
        QVERIFY2(d.rmse <= 1.0 / 255.0, "the exported figure differs from halo-render's");
        // The whole figure is drawn: the head reaches every quarter of it, not only the
        // window-sized corner.
        const glm::dvec4 bg = w.model()->scene().render.background;
        int quarters[4] = {0, 0, 0, 0};
        for (int y = 0; y < a.height; y += 4)
            for (int x = 0; x < a.width; x += 4) {
                const float* px = a.at(x, y);
                if (std::fabs(px[0] - bg.r) + std::fabs(px[1] - bg.g) + std::fabs(px[2] - bg.b) > 0.1)
                    ++quarters[(x >= a.width / 2 ? 1 : 0) + (y >= a.height / 2 ? 2 : 0)];
            }
        qInfo("figure pixels per quarter: %d %d %d %d", quarters[0], quarters[1], quarters[2], quarters[3]);
        for (int q : quarters) QVERIFY2(q > 1000, "a quarter of the figure is empty");

        // Export figure > Layers: one TIFF page a layer; composited they give the flat figure.
        ExportOptions lx;
        lx.width = 400;
        lx.height = 300;
        lx.layers = true;
        lx.path = test::outputDir() + "/export-layers.tif";
        QVERIFY2(w.exportFigure(lx, &err), qPrintable(err));
        ExportOptions fx = lx;
        fx.layers = false;
        fx.bits = 16;
        fx.path = test::outputDir() + "/export-layers-flat.png";
        QVERIFY2(w.exportFigure(fx, &err), qPrintable(err));
        const std::vector<halo::Layer> layers = halo::readLayeredImage(lx.path.toStdString());
        QCOMPARE(int(layers.size()), 2 + int(w.model()->scene().halos.size()));
        QCOMPARE(QString::fromStdString(layers[1].name), QString("Volume"));
        const halo::ImageDifference ld = halo::compareImages(halo::flattenLayers(layers), halo::readImage(fx.path.toStdString()));
        qInfo("studio layers recombined vs the flat export: RMSE %.6f, max %.4f", ld.rmse, ld.maxAbs);
        QVERIFY(ld.rmse <= 1.0 / 255.0);
    }

    // A bad file opened while a full frame renders: the error comes at once, with no progress
    // dialog beneath it, and the window takes input afterwards.
    // File ▸ Export turntable's path: an MP4 and a frame sequence of the document's scene, on the
    // render worker; the menu action is there.
    void turntableFromTheStudio() {
        StartOptions o = test::startOptions(48, QSize(500, 400));
        o.templateName = "dark-depth-halo";
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr && !w.model()->scene().halos.empty(), 30000);
        QVERIFY2(w.view()->ready(), qPrintable(w.view()->contextError()));
        bool hasAction = false;
        for (QAction* a : w.findChildren<QAction*>()) hasAction |= a->text().contains("turntable");
        QVERIFY(hasAction);
        TurntableOptions t;
        t.width = 64;
        t.height = 48;
        t.turntable.frames = 4;
        t.path = test::outputDir() + "/studio-turn.mp4";
        QString err;
        QVERIFY2(w.exportTurntable(t, &err), qPrintable(err));
        const halo::VideoInfo v = halo::readVideoInfo(t.path.toStdString());
        QCOMPARE(v.frames, 4);
        QCOMPARE(v.width, 64);
        QCOMPARE(v.height, 48);
        t.path = test::outputDir() + "/studio-turn/f_%02d.png";
        QDir().mkpath(test::outputDir() + "/studio-turn");
        t.turntable.frames = 2;
        QVERIFY2(w.exportTurntable(t, &err), qPrintable(err));
        std::string json;
        const halo::Image f1 = halo::readImage((test::outputDir() + "/studio-turn/f_01.png").toStdString(), &json);
        QCOMPARE(f1.width, 64);
        QVERIFY(halo::sceneFromJson(json, "f_01.png").camera == halo::turntableFrame(w.model()->scene(), t.turntable, 1).camera);
        // Keyframes and a sweep, set in the dialog: two keys (the view, then the view orbited),
        // the first halo's opacity from 0 to 1.
        {
            TurntableOptions d = t;
            d.turntable.frames = 3;
            d.camera = w.model()->scene().camera;
            d.haloNames = {"first"};
            TurntableDialog dlg(d);
            dlg.findChild<QSpinBox*>("keyFrame")->setValue(0);
            dlg.addKey();
            halo::Camera turned = d.camera;
            turned.orbit(90, 0);
            TurntableOptions d2 = dlg.options();
            QCOMPARE(int(d2.turntable.keys.size()), 1);
            d2.camera = turned;
            TurntableDialog dlg2(d2);
            dlg2.findChild<QSpinBox*>("keyFrame")->setValue(2);
            dlg2.addKey();
            auto* halo = dlg2.findChild<QComboBox*>("sweepHalo");
            halo->setCurrentIndex(1);
            dlg2.findChild<QLineEdit*>("sweepFrom")->setText("0");
            dlg2.findChild<QLineEdit*>("sweepTo")->setText("1");
            QVERIFY(dlg2.findChild<QLabel*>("keysLabel")->text().contains("0, 2"));
            TurntableOptions k = dlg2.options();
            QCOMPARE(int(k.turntable.keys.size()), 2);
            QCOMPARE(int(k.turntable.sweeps.size()), 1);
            k.path = test::outputDir() + "/studio-keys/k_%d.png";
            QDir().mkpath(test::outputDir() + "/studio-keys");
            QVERIFY2(w.exportTurntable(k, &err), qPrintable(err));
            std::string j2;
            halo::readImage((test::outputDir() + "/studio-keys/k_2.png").toStdString(), &j2);
            const halo::Scene last = halo::sceneFromJson(j2, "k_2.png");
            QVERIFY(last.camera == turned);
            QCOMPARE(last.halos.at(0).opacityScale, 1.0);
            // A sweep of a halo that is not there is refused with a message naming it.
            k.turntable.sweeps[0].halo = 5;
            QVERIFY(!w.exportTurntable(k, &err));
            QVERIFY2(err.contains("halo 6 does not exist"), qPrintable(err));
        }
        // An odd size for a video is refused with a message.
        t.path = test::outputDir() + "/odd.mp4";
        t.width = 63;
        QVERIFY(!w.exportTurntable(t, &err));
        QVERIFY2(err.contains("even"), qPrintable(err));
    }

    void badFileWhileRendering() {
        StartOptions o = test::startOptions(128, QSize(900, 700), /*quietErrors=*/false);
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->busy(), 30000);
        const QString bad = test::outputDir() + "/bad.nii";
        halo::writeFileAtomic(bad.toStdString(), "0123456789");
        const halo::Scene before = w.model()->scene();
        QString boxText;
        bool progressBeneath = false;
        QElapsedTimer clock;
        qint64 errorAfterMs = -1;
        // Answer the message box when it shows; note what else is open then.
        QTimer poll;
        poll.setInterval(20);
        connect(&poll, &QTimer::timeout, [&] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box) return;
            boxText = box->text();
            errorAfterMs = clock.elapsed();
            for (QWidget* tl : QApplication::topLevelWidgets())
                if (qobject_cast<QProgressDialog*>(tl) && tl->isVisible()) progressBeneath = true;
            box->accept();
        });
        poll.start();
        clock.start();
        QVERIFY(!w.openPath(bad));
        poll.stop();
        qInfo("error after %lld ms: %s", errorAfterMs, qPrintable(boxText));
        QVERIFY2(boxText.contains("bad.nii"), qPrintable(boxText));
        QVERIFY(!progressBeneath);
        QVERIFY(errorAfterMs >= 0 && errorAfterMs < 5000);
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        QVERIFY(w.model()->scene() == before);
        // Input works: a template applies and undoes.
        QVERIFY(w.applyTemplate("cyan-glow"));
        QVERIFY(!(w.model()->scene() == before));
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene() == before);
        w.model()->undoStack()->setClean();
    }

    // A modal dialog opened while a frame renders: the view still shows the last frame.
    void viewNeverBlank() {
        StartOptions o = test::startOptions(128, QSize(900, 700));
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(!w.view()->lastFrame().isNull(), 30000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->busy(), 30000);
        QImage grabbed;
        QTimer::singleShot(200, [&] {
            grabbed = w.view()->grabFramebuffer();
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) box->accept();
        });
        QMessageBox::information(&w, "mid-frame", "a dialog opened while the view renders");
        QVERIFY(!grabbed.isNull());
        const QRgb bg = grabbed.pixel(2, 2);
        int differ = 0;
        for (int y = 0; y < grabbed.height(); y += 3)
            for (int x = 0; x < grabbed.width(); x += 3)
                if (grabbed.pixel(x, y) != bg) ++differ;
        qInfo("view grabbed mid-frame under a dialog: %d of %d sampled pixels are not background", differ,
              (grabbed.width() / 3) * (grabbed.height() / 3));
        QVERIFY2(differ > 500, "the view went blank under a dialog");
        w.model()->undoStack()->setClean();
    }
    // The Cut tool: the crop box's faces are handles in the view; a drag moves one along its
    // normal, as one undo step; the Clipping dock's button picks the tool.
    void cutToolDragsTheCropBox() {
        StartOptions o = test::startOptions(48, QSize(1400, 900));
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(!w.view()->lastFrame().isNull(), 30000);
        w.model()->edit("crop", [](halo::Scene& s) {
            s.camera.orbit(30, 20);
            s.clipping.cropLo = glm::dvec3(0.3);
            s.clipping.cropHi = glm::dvec3(0.7);
        });
        auto* button = w.findChild<QPushButton*>();
        for (auto* b : w.findChildren<QPushButton*>())
            if (b->text().startsWith("Drag in the view")) button = b;
        QVERIFY(button && button->text().startsWith("Drag in the view"));
        button->click();
        QCOMPARE(w.view()->tool(), HaloView::Tool::Cut);
        HaloView* v = w.view();
        const auto handles = halo::cutHandles(w.model()->scene(), *w.model()->volume(), v->width(), v->height());
        int face = -1;  // the upper face whose screen direction is the longest
        for (int i = 1; i < 6; i += 2)
            if (face < 0 || glm::length(handles[std::size_t(i)].pxPerMm) > glm::length(handles[std::size_t(face)].pxPerMm)) face = i;
        const halo::CutHandle h = handles[std::size_t(face)];
        const glm::dvec2 dir = glm::normalize(h.pxPerMm);
        const QPoint from(int(std::lround(h.screen.x)), v->height() - int(std::lround(h.screen.y)));
        const QPoint to = from + QPoint(int(std::lround(20 * dir.x)), -int(std::lround(20 * dir.y)));
        const double before = w.model()->scene().clipping.cropHi[face / 2];
        const int steps = w.model()->undoStack()->count();
        QTest::mousePress(v, Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(to), v->mapToGlobal(QPointF(to)), Qt::NoButton, Qt::LeftButton, {});
        QApplication::sendEvent(v, &move);
        v->grabFramebuffer().save(test::outputDir() + "/cut-tool.png");
        QTest::mouseRelease(v, Qt::LeftButton, {}, to);
        const double after = w.model()->scene().clipping.cropHi[face / 2];
        const double mm = (after - before) * w.model()->volume()->extent()[face / 2];
        const QPoint moved = to - from;
        const double along = (moved.x() * dir.x - moved.y() * dir.y);  // the drag along the face's direction, px
        qInfo("view %dx%d: dragged crop face %d by %.1f px along it: %.2f mm (%.2f px/mm)", v->width(), v->height(), face,
              along, mm, glm::length(h.pxPerMm));
        QVERIFY2(after > before, "the face did not move outwards");
        QVERIFY(std::abs(mm * glm::length(h.pxPerMm) - along) < 0.5);
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);
        w.model()->undoStack()->undo();
        QCOMPARE(w.model()->scene().clipping.cropHi[face / 2], before);
        QTest::keyClick(v, Qt::Key_Escape);
        QCOMPARE(v->tool(), HaloView::Tool::Navigate);
        w.model()->undoStack()->setClean();
    }
    // Labels in the studio: a label map on the demo's grid opens into the Labels dock, a halo
    // limited to a label changes the view, the scene saves and reopens with its label map, and a
    // map on another grid is refused with a message naming the file (the document unchanged).
    void labelMapInTheStudio() {
        StartOptions o = test::startOptions(48, QSize(1200, 800));
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(!w.view()->lastFrame().isNull(), 30000);
        auto writeLabels = [](const QString& path, int n) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            const double sp = 192.0 / 48;
            f.write(QString("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %1 %1 %1\nspacings: %2 %2 %2\n"
                            "encoding: raw\n\n").arg(n).arg(sp).toLatin1());
            QByteArray data(n * n * n, 0);
            for (int k = 0; k < n; ++k)
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i)
                        if (std::hypot(i - n * 0.4, j - n * 0.5, k - n * 0.6) < n * 0.2) data[(k * n + j) * n + i] = 7;
            f.write(data);
        };
        const QString good = test::outputDir() + "/labels48.nrrd", bad = test::outputDir() + "/labels47.nrrd";
        writeLabels(good, 48);
        writeLabels(bad, 47);
        {
            QFile t(test::outputDir() + "/labels48.txt");
            QVERIFY(t.open(QIODevice::WriteOnly));
            t.write("7 Ball\n");
        }
        const halo::Scene before = w.model()->scene();
        QVERIFY(!w.openLabels(bad));
        QVERIFY(w.model()->scene() == before);
        QVERIFY(w.openLabels(good));
        QVERIFY(w.model()->activeLabels() != nullptr);
        QCOMPARE(QString::fromStdString(w.model()->activeLabels()->entries[1].name), QString("Ball"));
        QDockWidget* d = w.dock("labels");
        QVERIFY(d && d->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!w.view()->busy(), 60000);
        const QImage unlimited = w.view()->lastFrame();
        w.model()->editHalo(0, "limit", [](halo::HaloParams& h) { h.labelInfluence = {true, {{"Ball", -1, 1.0}}}; });
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->lastFrame() != unlimited && !w.view()->busy(), 60000);
        const QImage limited = w.view()->lastFrame();
        limited.save(test::outputDir() + "/labels-limited.png");
        QVERIFY(limited != unlimited);
        // Saved and reopened: the label map comes back with the scene.
        const QString scene = test::outputDir() + "/labels-scene.json";
        QVERIFY(w.saveSceneTo(scene));
        MainWindow w2(test::startOptions(48, QSize(900, 600)));
        QVERIFY(w2.openPath(scene));
        QVERIFY(w2.model()->activeLabels() != nullptr);
        QCOMPARE(w2.model()->scene().halos[0].labelInfluence, w.model()->scene().halos[0].labelInfluence);
        w.model()->undoStack()->setClean();
        w2.model()->undoStack()->setClean();
    }
    // The smaller things a new user met: Ctrl+Y redoes, the focus tool hands back to navigation,
    // a restored autosave keeps its file name, the user guide opens, a template keeps the view's
    // size, and the empty status bar says how to start.
    void smallThings() {
        QSettings().remove("autosave/document");
        StartOptions o = test::startOptions(48, QSize(1400, 900));
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QVERIFY(w.statusBar()->currentMessage().contains("template"));

        const QSize viewBefore = w.view()->size();
        for (const std::string& name : halo::builtinPresetNames()) {
            QVERIFY(w.applyTemplate(QString::fromStdString(name)));
            QTest::qWait(100);
            QVERIFY2(w.view()->size() == viewBefore,
                     qPrintable(QString("%1 changed the view from %2x%3 to %4x%5").arg(QString::fromStdString(name))
                                    .arg(viewBefore.width()).arg(viewBefore.height()).arg(w.view()->width()).arg(w.view()->height())));
        }

        const double ds = w.model()->scene().render.sampleDistance;
        w.model()->edit("ds", [](halo::Scene& s) { s.render.sampleDistance = 0.9; });
        w.model()->undoStack()->undo();
        QCOMPARE(w.model()->scene().render.sampleDistance, ds);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(w.view(), Qt::Key_Y, Qt::ControlModifier);
        QCOMPARE(w.model()->scene().render.sampleDistance, 0.9);

        w.view()->setTool(HaloView::Tool::Focus);
        QTest::mouseClick(w.view(), Qt::LeftButton, {}, QPoint(w.view()->width() / 2, w.view()->height() / 2));
        QCOMPARE(w.view()->tool(), HaloView::Tool::Navigate);

        const QString scenePath = test::outputDir() + "/restored.json";
        QVERIFY(w.saveSceneTo(scenePath));
        w.model()->edit("ds", [](halo::Scene& s) { s.render.sampleDistance = 0.6; });
        w.writeAutosave();
        MainWindow again(o);
        QVERIFY(again.restoreAutosave());
        QCOMPARE(again.documentPath(), QFileInfo(scenePath).absoluteFilePath());
        QVERIFY(again.isWindowModified());
        QVERIFY(again.windowTitle().contains("restored.json"));
        QCOMPARE(again.model()->scene().render.sampleDistance, 0.6);
        again.model()->undoStack()->setClean();

        // View > Orientation > Flip head-foot: one undo step, and the view follows.
        QAction* flip = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == QString::fromUtf8("Flip &head–foot")) flip = a;
        QVERIFY(flip);
        QVERIFY(w.model()->scene().volume.orientation.empty());
        flip->trigger();
        QCOMPARE(QString::fromStdString(w.model()->scene().volume.orientation), QString("LPI"));
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().volume.orientation.empty());

        w.showUserGuide();
        auto* guide = w.findChild<QDialog*>("UserGuide");
        QVERIFY(guide && guide->isVisible());
        auto* browser = guide->findChild<QTextBrowser*>();
        QVERIFY(browser && browser->toPlainText().contains("focus", Qt::CaseInsensitive));
        guide->close();
        w.model()->undoStack()->setClean();
    }
};

HALO_STUDIO_GL_TEST_MAIN(TestEndToEnd)

#include "test_e2e.moc"
