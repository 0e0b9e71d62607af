// A scan that stores no orientation, in the studio, under Xvfb: a NRRD with only spacings made
// from the shared UNC CT head (every second voxel) opens with the notice above the view and a
// marker without patient letters; Set orientation… shows the six views and, with the two right
// thumbnails clicked (the face is seen, upside down, from the view shown as anterior, the top of
// the head from the one shown as inferior), gives LPI, the README's orientation of that scan:
// one undo step, after which the notice is gone and the letters are back; undo restores both.
// Picks along one axis are refused with a message. The dialog's thumbnails before and after are
// written to test-output/studio/ to be looked at.
#include <QAction>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <cstdint>
#include <fstream>

#include "HaloView.h"
#include "MainWindow.h"
#include "OrientationDialog.h"
#include "SceneModel.h"
#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {

/// The CT head at every second voxel (128 x 128 x 57), as an attached raw NRRD with only spacings.
QString writeHalfHead(const std::string& head) {
    const halo::Volume ct = halo::loadVolume(head);
    const glm::ivec3 d = (ct.dims() + 1) / 2;
    const QString path = test::outputDir() + "/cthead-half-spacings.nrrd";
    std::ofstream f(path.toStdString(), std::ios::binary);
    f << "NRRD0004\ntype: short\ndimension: 3\nsizes: " << d.x << " " << d.y << " " << d.z
      << "\nspacings: 2 2 4\nendian: little\nencoding: raw\n\n";
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const auto v = static_cast<std::int16_t>(ct.value(2 * i, 2 * j, 2 * k));
                f.write(reinterpret_cast<const char*>(&v), 2);
            }
    return path;
}

void clickOk(OrientationDialog* dlg) {
    auto* box = dlg->findChild<QDialogButtonBox*>();
    QVERIFY(box);
    QPushButton* ok = box->button(QDialogButtonBox::Ok);
    QVERIFY(ok && ok->isEnabled());
    QTest::mouseClick(ok, Qt::LeftButton);
}

} // namespace

class TestOrientationStudio : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("HaloStudioTest");
        QCoreApplication::setApplicationName("halo-studio-orientation");
    }

    void setOrientationFromTheViews() {
        const std::string head = std::string(HALO_SHARED_DATA) + "/cthead_unc/CThead.nhdr";
        if (!QFileInfo::exists(QString::fromStdString(head))) QSKIP("no ../shared/data/cthead_unc/CThead.nhdr");
        StartOptions o = test::startOptions(StartOptions{}.demoSize, QSize(900, 640));  // opens a file, not the demo
        o.file = writeHalfHead(head);
        MainWindow w(o);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTRY_VERIFY_WITH_TIMEOUT(w.model()->volume() != nullptr, 60000);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->ready(), 30000);
        QVERIFY(!w.model()->volume()->orientationKnown);

        // The guess is said, and the marker shows no patient letters.
        QVERIFY(w.orientationNotice()->isVisible());
        auto* text = w.orientationNotice()->findChild<QLabel*>("OrientationNoticeText");
        QVERIFY(text);
        QCOMPARE(text->text(), QString("This scan stores no orientation; LPS was assumed and the figure may be mirrored."));
        QVERIFY(!w.view()->markerShowsPatientLetters());
        // The menu offers the dialog too.
        bool inMenu = false;
        for (QAction* a : w.findChildren<QAction*>()) inMenu |= a->text() == QString::fromUtf8("Set from the &views…");
        QVERIFY(inMenu);

        // The notice's button opens the dialog; the six thumbnails render.
        auto* set = w.orientationNotice()->findChild<QPushButton*>("OrientationNoticeButton");
        QVERIFY(set);
        QTest::mouseClick(set, Qt::LeftButton);
        OrientationDialog* dlg = w.findChild<OrientationDialog*>();
        QVERIFY(dlg && dlg->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(dlg->thumbnailsDone() == 6, 180000);
        dlg->grab().save(test::outputDir() + "/orientation-dialog-before.png");
        QCOMPARE(dlg->step(), 0);

        // Inconsistent: the face's view and its opposite. Refused, with a message.
        QTest::mouseClick(dlg->viewButton(halo::StandardView::Anterior), Qt::LeftButton);
        QCOMPARE(dlg->step(), 1);
        QVERIFY(!dlg->viewButton(halo::StandardView::Anterior)->isEnabled());  // the same view twice: not offered
        dlg->pick(halo::StandardView::Posterior);
        QCOMPARE(dlg->step(), 1);
        QVERIFY(!dlg->code());
        QVERIFY2(dlg->message().contains("right angle"), qPrintable(dlg->message()));

        // The right ones: the top of the head is seen from the view shown as inferior.
        QTest::mouseClick(dlg->viewButton(halo::StandardView::Inferior), Qt::LeftButton);
        QCOMPARE(dlg->step(), 2);
        QVERIFY(dlg->code());
        QCOMPARE(QString::fromStdString(*dlg->code()), QString("LPI"));
        const int steps = w.model()->undoStack()->count();
        clickOk(dlg);
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);
        QCOMPARE(QString::fromStdString(w.model()->scene().volume.orientation), QString("LPI"));
        QVERIFY(!w.orientationNotice()->isVisible());
        QVERIFY(w.view()->markerShowsPatientLetters());
        QVERIFY(halo::sceneToJson(w.model()->scene()).find("\"orientation\": \"LPI\"") != std::string::npos);

        // Asked again, the views now show the face from the anterior view, the top from the
        // superior one: the same orientation comes back.
        QTRY_VERIFY_WITH_TIMEOUT(w.findChild<OrientationDialog*>() == nullptr, 5000);  // deleted on close
        dlg = w.openOrientationDialog();
        QVERIFY(dlg);
        QTRY_VERIFY_WITH_TIMEOUT(dlg->thumbnailsDone() == 6, 180000);
        dlg->grab().save(test::outputDir() + "/orientation-dialog-after.png");
        dlg->pick(halo::StandardView::Anterior);
        dlg->pick(halo::StandardView::Superior);
        QCOMPARE(QString::fromStdString(dlg->code().value_or("")), QString("LPI"));
        dlg->reject();

        // Undo: the guess again, the notice and the "?" back; redo: LPI.
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().volume.orientation.empty());
        QVERIFY(w.orientationNotice()->isVisible());
        QVERIFY(!w.view()->markerShowsPatientLetters());
        w.model()->undoStack()->redo();
        QCOMPARE(QString::fromStdString(w.model()->scene().volume.orientation), QString("LPI"));
        QVERIFY(!w.orientationNotice()->isVisible());
        QTest::qWait(2000);  // a frame of the scene as it is now, for the picture
        w.grab().save(test::outputDir() + "/orientation-window-after.png");
        w.model()->undoStack()->setClean();
    }
};

HALO_STUDIO_GL_TEST_MAIN(TestOrientationStudio)

#include "test_orientation_studio.moc"
