// File ▸ Export figure sheet…, under Xvfb: the dialog's choices become the sheet's panels, and an
// export of the demo writes one image of the sheet's size whose panels are the studio's own
// figure exports of the same scene with the same override, plus a sheet and its scene that
// halo-render --sheet renders again.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QSpinBox>
#include <QTest>

#include <algorithm>

#include "HaloView.h"
#include "MainWindow.h"
#include "SceneModel.h"
#include "SheetDialog.h"
#include "halo/FigureSheet.h"
#include "halo/Image.h"
#include "halo/SceneIO.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

QString outDir() {
    const QString d = QStringLiteral(HALO_TEST_OUTPUT) + "/studio-sheet";
    QDir().mkpath(d);
    return d;
}

// Largest channel difference of a w x h panel at the sheet's top-down origin (ox, 0) and an
// image, leaving out the top-left corner where the letter is.
double panelDifference(const halo::Image& sheet, int ox, const halo::Image& ref, int cornerW, int cornerH) {
    double m = 0;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (x < cornerW && ref.height - 1 - y < cornerH) continue;
            const float* a = sheet.at(ox + x, sheet.height - ref.height + y);
            for (int c = 0; c < 4; ++c) m = std::max(m, double(std::abs(a[c] - ref.at(x, y)[c])));
        }
    return m;
}

} // namespace

class TestSheetExport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-sheet");
    }

    void dialogChoicesArePanels() {
        SheetOptions o;
        o.path = outDir() + "/x.png";
        o.sheet.panels = {{}, {}};
        o.sheet.panels[1].preset = "dark-depth-halo";
        SheetDialog dlg(o);
        QCOMPARE(dlg.panelCombo(0)->currentIndex(), 0);
        QCOMPARE(dlg.panelCombo(1)->currentText(), QString("Template: dark-depth-halo"));
        dlg.setPanelCount(3);
        dlg.panelCombo(0)->setCurrentIndex(1);
        dlg.panelCombo(2)->setCurrentText("View: left");
        const halo::FigureSheet s = dlg.options().sheet;
        QCOMPARE(int(s.panels.size()), 3);
        QVERIFY(s.panels[0].noHalos);
        QCOMPARE(s.panels[1].preset, std::string("dark-depth-halo"));
        QCOMPARE(s.panels[2].view, std::string("left"));
        dlg.grab().save(outDir() + "/dialog.png");  // to look at
        dlg.setPanelCount(2);
        QCOMPARE(int(dlg.options().sheet.panels.size()), 2);
        // Every choice maps to a panel and back.
        for (int i = 0; i < SheetDialog::panelChoices().size(); ++i) QCOMPARE(SheetDialog::choiceFor(SheetDialog::panelFor(i)), i);
    }

    void exportsTheSheetAndItsFile() {
        MainWindow w(test::startOptions(48, QSize(800, 600)));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 30000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->ready(), 30000);
        QVERIFY(w.applyTemplate("cyan-glow"));  // shows on the studio's dark background

        SheetOptions o;
        o.path = outDir() + "/sheet.png";
        o.sheetPath = outDir() + "/sheet.json";
        o.sheet.panelWidth = 80;
        o.sheet.panelHeight = 64;
        o.sheet.gutter = 5;
        o.sheet.panels = {SheetDialog::panelFor(1), SheetDialog::panelFor(0)};  // no halos, as it is
        QString error;
        QVERIFY2(w.exportSheet(o, &error), qPrintable(error));
        const halo::Image sheet = halo::readImage(o.path.toStdString());
        QCOMPARE(sheet.width, 2 * 80 + 5);
        QCOMPARE(sheet.height, 64);

        // Panel (b) is the scene as it is: the studio's own Export figure at the panel size.
        ExportOptions e;
        e.path = outDir() + "/b.png";
        e.width = 80;
        e.height = 64;
        w.model()->edit("size", [](halo::Scene& s) { s.width = 80, s.height = 64; });
        QVERIFY2(w.exportFigure(e, &error), qPrintable(error));
        const halo::Image b = halo::readImage(e.path.toStdString());
        const double db = panelDifference(sheet, 85, b, 24, 16);
        qInfo("max |sheet (b) - Export figure| away from the letter: %g", db);
        QVERIFY(db <= 1.0 / 255 + 1e-6);
        const double da = panelDifference(sheet, 0, b, 24, 16);
        qInfo("max |sheet (a), no halos - Export figure with the glow|: %g", da);
        QVERIFY(da > 0.1);  // the test can tell the panels apart

        // The sheet file names the scene saved beside it and renders again with halo-render.
        const halo::FigureSheet saved = halo::readSheetFile(o.sheetPath.toStdString());
        QCOMPARE(int(saved.panels.size()), 2);
        QVERIFY(saved.panels[0].noHalos);
        QVERIFY(QFileInfo::exists(QString::fromStdString(saved.panels[1].scene)));
        QProcess p;
        p.start(HALO_RENDER_EXE, {"--sheet", o.sheetPath, "--quiet", "--out", outDir() + "/again.png"});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const halo::Image again = halo::readImage((outDir() + "/again.png").toStdString());
        QCOMPARE(again.width, sheet.width);
        QCOMPARE(again.height, sheet.height);
        const halo::ImageDifference d = halo::compareImages(sheet, again);
        qInfo("studio sheet vs halo-render --sheet of its file: rmse %g, max %g", d.rmse, d.maxAbs);
        QVERIFY(d.rmse < 2.0 / 255);
    }
};

QTEST_MAIN(TestSheetExport)
#include "test_sheet_export.moc"
