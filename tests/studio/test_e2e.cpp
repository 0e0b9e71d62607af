// End to end, under Xvfb: the main window on a small demo, a template, a focus point placed by a
// synthetic click on the skull, a figure exported; the figure has halos where the same figure
// without halos has none, and reopening the figure's scene renders the same image.
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QDropEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QSettings>
#include <QUrl>
#include <QSurfaceFormat>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>

#include "HaloView.h"
#include "MainWindow.h"
#include "SceneModel.h"
#include "halo/Image.h"
#include "halo/Picking.h"
#include "halo/SceneIO.h"
#include "halo/Volume.h"

using namespace studio;

namespace {

QString outDir() {
    const QString d = QStringLiteral(HALO_TEST_OUTPUT) + "/studio";
    QDir().mkpath(d);
    return d;
}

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

} // namespace

class TestEndToEnd : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-e2e");
    }

    void demoTemplateFocusExportReopen() {
        StartOptions o;
        o.demoSize = 64;
        o.windowSize = QSize(900, 640);
        o.restoreLayout = false;
        o.offerRestore = false;
        o.quietErrors = true;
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
        const QPoint at(w.view()->width() / 2, int(w.view()->height() * 0.3));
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
        ex.path = outDir() + "/figure-halos.png";
        QString err;
        QVERIFY2(w.exportFigure(ex, &err), qPrintable(err));
        w.model()->editHalo(0, "off", [](halo::HaloParams& h) { h.enabled = false; });
        ExportOptions plain = ex;
        plain.path = outDir() + "/figure-no-halos.png";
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
        again.path = outDir() + "/figure-reopened.png";
        QVERIFY2(w.exportFigure(again, &err), qPrintable(err));
        const halo::Image reopened = halo::readImage(again.path.toStdString());
        const halo::ImageDifference diff = halo::compareImages(withHalos, reopened);
        qInfo("reopened figure: RMSE %.5f, max %.4f", diff.rmse, diff.maxAbs);
        QVERIFY(diff.rmse < 0.002);

        // Scenes save atomically and load back identical.
        const QString scenePath = outDir() + "/scene.json";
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
        StartOptions o;
        o.demoSize = 32;
        o.windowSize = QSize(700, 500);
        o.restoreLayout = false;
        o.offerRestore = false;
        o.quietErrors = true;
        MainWindow w(o);
        w.show();
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        const halo::Scene s0 = w.model()->scene();
        const QString bad = outDir() + "/bad-preset.json";
        halo::writeFileAtomic(bad.toStdString(), R"({"format": "halo-studio-halo-preset", "version": 1, "halos": [{"spread": 7}]})");
        QVERIFY(!w.applyTemplate(bad));
        QVERIFY(!w.openPath(outDir() + "/does-not-exist.nrrd"));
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
};

int main(int argc, char** argv) {
    QSurfaceFormat fmt;
    fmt.setVersion(4, 5);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(fmt);
    QApplication app(argc, argv);
    TestEndToEnd t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_e2e.moc"
