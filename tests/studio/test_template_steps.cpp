// What a template needs that the scan lacks, said when it is applied, with the step offered
// (MainWindowTemplates.cpp), under Xvfb on the demo phantom, which has no label map:
//  - an atlas template opens a "needs a label map" box whose Open label map… button opens the
//    file dialog, and the status bar says so too; a template that needs nothing opens no box;
//  - a focus template places its focus on the first structure along the view's centre ray (it
//    projects to the view's centre and is not the template's point, the volume's centre), in
//    the template's one undo step, and turns the focus tool on to move it.
#include <QFileDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QUndoStack>

#include "HaloView.h"
#include "SceneModel.h"
#include "StudioTestUtil.h"
#include "halo/Picking.h"

using namespace studio;

namespace {
QMessageBox* labelsBox(MainWindow& w) {
    for (auto* b : w.findChildren<QMessageBox*>("TemplateNeedsLabels"))
        if (b->isVisible()) return b;
    return nullptr;
}
} // namespace

class TestTemplateSteps : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-template-steps");
    }

    void atlasTemplateOffersToOpenALabelMap() {
        MainWindow w(test::startOptions(48, QSize(900, 640), /*quietErrors=*/false));
        test::waitReady(w);
        QVERIFY(w.applyTemplate("dark-depth-halo"));
        QTest::qWait(100);
        QVERIFY2(!labelsBox(w), "a template that needs nothing opened the box");

        QVERIFY(w.applyTemplate("hippocampus-halo"));
        QTRY_VERIFY_WITH_TIMEOUT(labelsBox(w) != nullptr, 5000);
        QMessageBox* box = labelsBox(w);
        QVERIFY2(box->text().contains("label map"), qPrintable(box->text()));
        QVERIFY2(w.statusBar()->currentMessage().contains("label map"), qPrintable(w.statusBar()->currentMessage()));
        QPushButton* open = nullptr;
        for (auto* b : box->findChildren<QPushButton*>())
            if (b->text().startsWith("Open label map")) open = b;
        QVERIFY(open);
        // The offered step: the label map file dialog (answered with Cancel here).
        bool dialogShown = false;
        test::whenModal<QFileDialog>([&](QFileDialog* d) {
            dialogShown = true;
            d->reject();
        });
        open->click();
        QTRY_VERIFY_WITH_TIMEOUT(dialogShown, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!labelsBox(w), 5000);
        QVERIFY(!w.model()->labels());
    }

    void focusTemplateStartsOnTheStructureAtTheViewCentre() {
        MainWindow w(test::startOptions(48, QSize(900, 640)));
        test::waitReady(w);
        const int steps = w.model()->undoStack()->count();
        QVERIFY(w.applyTemplate("focus-highlight"));
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);  // the placement is the template's step
        const halo::Scene& s = w.model()->scene();
        QVERIFY(s.halos.at(0).focus.enabled);
        const glm::dvec3 f = s.halos[0].focus.point;
        const auto hit = halo::pickNearViewCentre(*w.model()->volume(), s);
        QVERIFY(hit);
        QVERIFY(glm::length(f - *hit) < 1e-9);
        const glm::dvec3 p = halo::projectToView(s, *w.model()->volume(), f, s.width, s.height);
        const glm::dvec3 centre = halo::projectToView(s, *w.model()->volume(), glm::dvec3(0), s.width, s.height);
        QVERIFY2(std::hypot(p.x - s.width / 2.0, p.y - s.height / 2.0) < 0.01 * s.width,
                 qPrintable(QString("focus projects to %1, %2").arg(p.x).arg(p.y)));
        // The template's point is the volume's centre, which the phantom's centre ray passes
        // through clear tissue; the placed point lies on the structure where the ray's opacity
        // first reaches a half, behind it here (its depth differs, the pick above says where).
        QVERIFY2(std::fabs(p.z - centre.z) > 1, qPrintable(QString("focus depth %1, the volume's centre %2").arg(p.z).arg(centre.z)));
        QCOMPARE(w.view()->tool(), HaloView::Tool::Focus);
        QVERIFY2(w.statusBar()->currentMessage().contains("focus"), qPrintable(w.statusBar()->currentMessage()));
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().halos.empty() || !w.model()->scene().halos[0].focus.enabled ||
                w.model()->scene().halos[0].focus.point != f);
    }
};

HALO_STUDIO_GL_TEST_MAIN(TestTemplateSteps)

#include "test_template_steps.moc"
