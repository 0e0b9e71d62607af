// "Export is what you see", under Xvfb with the real view: the export's frame in the view (the
// rectangle against the camera's own projection, the dimming in the view's pixels), the view
// keeping its full frame during an export, an export that adds no undo step, closing during an
// export, the Redo and Save as keys, and the export dialog's print size.
#include <QAction>
#include <QCheckBox>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "ExportDialog.h"
#include "ExportFrame.h"
#include "HaloView.h"
#include "MainWindow.h"
#include "RenderService.h"
#include "SceneModel.h"
#include "halo/Camera.h"
#include "halo/Image.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

/// Where a point at NDC (x, y) of the figure's projection lands in the view's pixels (y down),
/// through halo::Camera's own projection matrices: the reference for exportFrameRect.
QPointF figureCornerInView(const halo::Camera& c, QSizeF view, QSize fig, double x, double y) {
    const double depth = c.distance;  // the target's plane
    const glm::dmat4 pf = c.projectionMatrix(double(fig.width()) / fig.height(), 1, 2 * depth);
    const glm::dmat4 pv = c.projectionMatrix(view.width() / view.height(), 1, 2 * depth);
    // The eye-space point at the target's depth that the figure shows at (x, y).
    const glm::dvec4 clipFar = glm::inverse(pf) * glm::dvec4(x, y, 0, 1);
    glm::dvec3 eye = glm::dvec3(clipFar) / clipFar.w;
    eye *= c.projection == halo::Projection::Perspective ? depth / -eye.z : 1.0;
    eye.z = -depth;
    const glm::dvec4 q = pv * glm::dvec4(eye, 1);
    const glm::dvec2 ndc = glm::dvec2(q) / q.w;
    return {(ndc.x + 1) / 2 * view.width(), (1 - ndc.y) / 2 * view.height()};
}

} // namespace

class TestExport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-export");
        QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
        QSettings().remove("export");
    }

    // The frame against the corners of the figure's projection mapped into the view's, for a
    // landscape figure in a portrait view (the case), a portrait one in a landscape
    // view and a square one; orthographic and perspective. Metric: the largest distance of a
    // corner, at most 1e-6 view pixels.
    void frameRectMatchesTheCameras() {
        struct Case { QSizeF view; QSize fig; };
        const Case cases[] = {{{400, 800}, {3000, 2000}}, {{1000, 600}, {1000, 2000}}, {{900, 500}, {512, 512}},
                              {{640, 640}, {2048, 1536}}};
        double worst = 0;
        for (const halo::Projection proj : {halo::Projection::Orthographic, halo::Projection::Perspective})
            for (const Case& k : cases) {
                halo::Camera c;
                c.projection = proj;
                const QRectF r = exportFrameRect(k.view, k.fig);
                const QPointF tl = figureCornerInView(c, k.view, k.fig, -1, 1), br = figureCornerInView(c, k.view, k.fig, 1, -1);
                for (const double d : {r.left() - tl.x(), r.top() - tl.y(), r.right() - br.x(), r.bottom() - br.y()})
                    worst = std::max(worst, std::abs(d));
            }
        qInfo("export frame vs the cameras' projections: largest corner error %.3g px", worst);
        QVERIFY(worst <= 1e-6);
        // The case in numbers: as tall as the portrait view is wide, half as wide again.
        QCOMPARE(exportFrameRect({400, 800}, {3000, 2000}), QRectF(-100, 200, 600, 400));
        QVERIFY(exportFrameDiffers({400, 800}, {3000, 2000}));
        QVERIFY(!exportFrameDiffers({400, 800}, {1000, 2000}));
    }

    // The view with the dialog open: dimmed outside a landscape figure's frame in a portrait
    // view, following the dialog's size fields, and gone when the dialog closes. Metric: in the
    // band above the frame each pixel is the undimmed one times 105/255 (an overlay of black at
    // 150/255), within 3/255; inside the frame, away from its outline and label, unchanged.
    void viewShowsTheExportFrame() {
        MainWindow w(test::startOptions(48, QSize(1200, 1000)));
        test::waitReady(w);
        HaloView* v = w.view();
        QVERIFY2(v->height() > v->width(), "the view is not portrait");
        const QImage plain = v->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        QImage framed, followed, screen;
        QSize shown, afterEdit;
        test::whenModal<ExportDialog>([&](ExportDialog* d) {
            d->findChild<QCheckBox*>("ExportKeepAspect")->setChecked(false);
            d->findChild<QSpinBox*>("ExportWidth")->setValue(3000);
            d->findChild<QSpinBox*>("ExportHeight")->setValue(2000);
            shown = v->exportFrame();
            QTest::qWait(50);
            framed = v->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
            screen = QGuiApplication::primaryScreen()->grabWindow(0).toImage();
            d->findChild<QSpinBox*>("ExportHeight")->setValue(1000);  // live: a 3:1 figure
            afterEdit = v->exportFrame();
            d->reject();
        });
        w.findChild<QAction*>("ExportFigure")->trigger();
        QVERIFY2(!framed.isNull(), "the export dialog did not open");
        screen.save(test::outputDir() + "/export-frame-screen.png");
        framed.save(test::outputDir() + "/export-frame-view.png");
        QCOMPARE(shown, QSize(3000, 2000));
        QCOMPARE(afterEdit, QSize(3000, 1000));
        QVERIFY(v->exportFrame().isEmpty());
        const QRectF f = exportFrameRect(QSizeF(plain.size()), QSize(3000, 2000));
        double worstBand = 0, worstInside = 0;
        int bandPixels = 0;
        for (int y = 0; y < plain.height(); y += 3)
            for (int x = 0; x < plain.width(); x += 3) {
                const QRgb a = plain.pixel(x, y), b = framed.pixel(x, y);
                const bool band = y < f.top() - 40 || y > f.bottom() + 2;  // clear of the label
                const bool inside = y > f.top() + 40 && y < f.bottom() - 3;
                for (const auto& [pa, pb] : {std::pair{qRed(a), qRed(b)}, std::pair{qGreen(a), qGreen(b)}, std::pair{qBlue(a), qBlue(b)}}) {
                    if (band) worstBand = std::max(worstBand, std::abs(pb - pa * 105.0 / 255.0));
                    if (inside) worstInside = std::max(worstInside, double(std::abs(pb - pa)));
                }
                bandPixels += band;
            }
        qInfo("export frame: dimmed band off by %.1f/255 at most (%d pixels), inside changed by %.0f/255", worstBand,
              bandPixels, worstInside);
        QVERIFY(bandPixels > 1000);
        QVERIFY(worstBand <= 3.0);
        QVERIFY(worstInside <= 1.0);
    }

    // Export figure through the dialog: no undo step, not marked modified, and the view keeps
    // its full frame while the figure renders (sampled at each progress report of the export).
    void exportAddsNoUndoStepAndKeepsTheFrame() {
        MainWindow w(test::startOptions(48, QSize(1100, 800)));
        test::waitReady(w);
        const int steps = w.model()->undoStack()->count();
        QVERIFY(w.model()->undoStack()->isClean());
        const halo::Scene before = w.model()->scene();
        const QString path = test::outputDir() + "/export-no-undo.png";
        QFile::remove(path);
        int samples = 0, dropped = 0;
        RenderService* rs = w.view()->service();
        connect(rs, &RenderService::progress, this, [&](quint64, FrameKind kind, double) {
            if (kind != FrameKind::Export) return;
            ++samples;
            dropped += !w.view()->refined();
        });
        test::whenModal<ExportDialog>([&](ExportDialog* d) {
            d->findChild<QLineEdit*>()->setText(path);
            d->findChild<QSpinBox*>("ExportWidth")->setValue(1200);
            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        });
        w.findChild<QAction*>("ExportFigure")->trigger();
        QVERIFY(QFileInfo::exists(path));
        qInfo("export through the dialog: %d progress samples, %d with the view not on its full frame", samples, dropped);
        QVERIFY(samples > 0);
        QCOMPARE(dropped, 0);
        QCOMPARE(w.model()->undoStack()->count(), steps);
        QVERIFY(w.model()->undoStack()->isClean());
        QVERIFY(!w.isWindowModified());
        QVERIFY(w.model()->scene() == before);
        const halo::Image img = halo::readImage(path.toStdString());
        QCOMPARE(img.width, 1200);
    }

    // Closing the window while a figure renders asks; "Keep exporting" finishes the figure and
    // keeps the window, "Cancel export and close" closes it. The window is not blocked by a
    // modal dialog meanwhile (a blocked window never gets the window manager's close).
    void closeDuringExportAsks_data() {
        QTest::addColumn<bool>("cancel");
        QTest::newRow("keep exporting") << false;
        QTest::newRow("cancel and close") << true;
    }
    void closeDuringExportAsks() {
        QFETCH(bool, cancel);
        MainWindow w(test::startOptions(48, QSize(1100, 800)));
        test::waitReady(w);
        bool asked = false, modalDuringExport = false, closing = false;
        connect(w.view()->service(), &RenderService::progress, this, [&](quint64, FrameKind kind, double) {
            // Once the progress dialog shows (after half a second): the window is not blocked.
            auto* progress = w.findChild<QProgressDialog*>();
            if (kind != FrameKind::Export || closing || !progress || !progress->isVisible()) return;
            closing = true;
            modalDuringExport = QApplication::activeModalWidget() != nullptr;
            test::whenModal<QMessageBox>([&](QMessageBox* box) {
                asked = box->objectName() == "CloseDuringExport";
                for (QAbstractButton* b : box->buttons())
                    if (b->text() == QString(cancel ? "Cancel export and close" : "Keep exporting")) b->click();
            });
            QTimer::singleShot(0, &w, &QWidget::close);
        });
        ExportOptions ex;
        ex.width = ex.height = 2048;
        ex.path = test::outputDir() + "/export-close.png";
        QFile::remove(ex.path);
        QString err;
        const bool ok = w.exportFigure(ex, &err);
        QVERIFY(closing);
        QVERIFY(!modalDuringExport);
        QVERIFY(asked);
        if (cancel) {
            QTRY_VERIFY_WITH_TIMEOUT(!w.isVisible(), 10000);
            // Cancelled, unless it finished while the question was open (then it is written).
            QVERIFY2(ok ? QFileInfo::exists(ex.path) : err == "Cancelled", qPrintable(err));
        } else {
            QVERIFY2(ok, qPrintable(err));
            QVERIFY(QFileInfo::exists(ex.path));
            QTest::qWait(100);
            QVERIFY(w.isVisible());
        }
    }

    // No key sequence is held by two actions (or twice by one): Qt triggers neither then.
    // Ctrl+Shift+Z redoes, Ctrl+Y too; Ctrl+Shift+S is Save as (a file dialog, not a silent
    // save to the scene's file).
    void keysRedoAndSaveAs() {
        MainWindow w(test::startOptions(48, QSize(1100, 800)));
        test::waitReady(w);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const halo::Scene before = w.model()->scene();
        w.model()->edit("Background", [](halo::Scene& s) { s.render.background = {0.2, 0.3, 0.4, 1}; });
        const halo::Scene after = w.model()->scene();
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene() == before);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY2(w.model()->scene() == after, "Ctrl+Shift+Z did not redo");
        w.model()->undoStack()->undo();
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QVERIFY2(w.model()->scene() == after, "Ctrl+Y did not redo");

        qInfo("the platform's Save as keys: '%s', Redo keys: '%s'",
              qPrintable(QKeySequence::listToString(QKeySequence::keyBindings(QKeySequence::SaveAs))),
              qPrintable(QKeySequence::listToString(QKeySequence::keyBindings(QKeySequence::Redo))));
        QHash<QString, QString> owner;
        for (QAction* a : w.findChildren<QAction*>())
            for (const QKeySequence& k : a->shortcuts()) {
                const QString key = k.toString(QKeySequence::PortableText);
                QVERIFY2(!owner.contains(key), qPrintable(QString("%1 is held by '%2' and '%3'").arg(key, owner.value(key), a->text())));
                owner.insert(key, a->text());
            }
        QVERIFY(owner.contains("Ctrl+Shift+Z") && owner.contains("Ctrl+Shift+S"));

        const QString first = test::outputDir() + "/keys-first.json", second = test::outputDir() + "/keys-save-as.json";
        QFile::remove(second);
        QVERIFY(w.saveSceneTo(first));
        w.model()->edit("Background", [](halo::Scene& s) { s.render.background = {0.5, 0.3, 0.4, 1}; });
        // The dialog opens on the document's own (existing) file; accepting that would ask to
        // overwrite it, so the new name must be the dialog's selection when it is accepted.
        // Qt's own dialog opens on the document's file and, once its folder has loaded, puts it
        // back as the selection: selectFile alone lost to it in 4 runs of 10. The test is of the
        // keys and the new document path, not of Qt's dialog: the first file is removed from the
        // disk, the new name typed into the dialog's name field too, and set until the dialog
        // holds it (2 s at most); 10 runs of 10 then pass.
        QVERIFY(QFile::remove(first));
        bool dialog = false;
        QString selected;
        std::function<void(QFileDialog*, int)> choose = [&](QFileDialog* d, int triesLeft) {
            d->selectFile(second);
            if (auto* name = d->findChild<QLineEdit*>("fileNameEdit")) name->setText(QFileInfo(second).fileName());
            selected = d->selectedFiles().value(0);
            if (QFileInfo(selected).absoluteFilePath() == QFileInfo(second).absoluteFilePath())
                QMetaObject::invokeMethod(d, "accept");
            else if (triesLeft > 0) QTimer::singleShot(20, d, [&, d, triesLeft] { choose(d, triesLeft - 1); });
            else d->reject();
        };
        test::whenModal<QFileDialog>([&](QFileDialog* d) {
            dialog = true;
            choose(d, 100);
        });
        QTest::keyClick(&w, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY_WITH_TIMEOUT(dialog, 10000);
        QCOMPARE(QFileInfo(selected).fileName(), QString("keys-save-as.json"));
        QTRY_COMPARE_WITH_TIMEOUT(QFileInfo(w.documentPath()).fileName(), QString("keys-save-as.json"), 10000);
        QVERIFY(QFileInfo::exists(second));
        QVERIFY(w.model()->undoStack()->isClean());
    }

    // The print size: 170 mm at 300 dpi is round(170 / 25.4 * 300) = 2008 pixels wide, the
    // height follows the 800 x 600 aspect (1506); 600 dpi doubles both; inches show the same
    // paper size; the options carry the dpi for halo::ImageWriteOptions.
    void dialogPrintSize() {
        ExportOptions o;
        o.path = test::outputDir() + "/print.png";
        o.width = 800;
        o.height = 600;
        ExportDialog d(o, 800.0 / 600.0);
        QSignalSpy sizes(&d, &ExportDialog::sizeChanged);
        auto* pw = d.findChild<QDoubleSpinBox*>("ExportPrintWidth");
        auto* ph = d.findChild<QDoubleSpinBox*>("ExportPrintHeight");
        auto* dpi = d.findChild<QSpinBox*>("ExportDpi");
        auto* unit = d.findChild<QComboBox*>("ExportUnit");
        QVERIFY(pw && ph && dpi && unit);
        QCOMPARE(dpi->value(), 300);
        pw->setValue(170);
        QCOMPARE(d.pixelSize(), QSize(2008, 1506));
        QCOMPARE(d.options().dpi, 300.0);
        QVERIFY(!sizes.isEmpty());
        QCOMPARE(sizes.last().at(0).toSize(), QSize(2008, 1506));
        QVERIFY(std::abs(ph->value() - 1506 * 25.4 / 300) < 0.051);  // shown to 0.1 mm
        dpi->setValue(600);
        QCOMPARE(d.pixelSize(), QSize(4016, 3012));
        QCOMPARE(d.options().dpi, 600.0);
        QCOMPARE(pw->value(), 170.0);
        unit->setCurrentIndex(1);  // inches
        QVERIFY(std::abs(pw->value() - 170 / 25.4) < 0.0011);
        QCOMPARE(d.pixelSize(), QSize(4016, 3012));
        ph->setValue(2.0);  // 2 in at 600 dpi; linked, the width follows 4:3
        QCOMPARE(d.pixelSize(), QSize(1600, 1200));
        QCOMPARE(d.options().unit, PrintUnit::Inches);
        // Unlinked, each side is its own.
        unit->setCurrentIndex(0);
        d.findChild<QCheckBox*>("ExportKeepAspect")->setChecked(false);
        dpi->setValue(300);
        pw->setValue(85);
        QCOMPARE(d.pixelSize().width(), 1004);  // round(85 / 25.4 * 300) = round(1003.9)
        QCOMPARE(d.pixelSize().height(), int(std::lround(ph->value() / 25.4 * 300)));
        // Pixels typed show their print size.
        d.findChild<QSpinBox*>("ExportWidth")->setValue(3000);
        QVERIFY(std::abs(pw->value() - 3000 * 25.4 / 300) < 0.051);
    }
};

QTEST_MAIN(TestExport)
#include "test_export.moc"
