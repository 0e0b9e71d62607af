// File > Import transfer function… on the main window, under Xvfb: a Slicer presets.xml of two
// presets (written here in Slicer's format) offers them by name; picking CT-Muscle sets the
// scene's transfer function to that preset through the volume's range (compared point by point
// with halo::rampFromPreset, the model's own mapping tested in tests/test_transfer_functions.cpp)
// as one undo step, which undo takes back. Export transfer function… writes a .vp.json that
// re-imports to the same ramp (positions within 1e-12, colours and opacities exactly). A template
// applied after an import keeps its transfer function and shading (issue 40).
#include <QApplication>
#include <QComboBox>
#include <QInputDialog>
#include <QMouseEvent>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTest>
#include <QUndoStack>

#include <fstream>

#include "HaloView.h"
#include "MainWindow.h"
#include "SceneModel.h"
#include "halo/TransferFunctionIO.h"
#include "halo/Volume.h"

#include "StudioTestUtil.h"

using namespace studio;

namespace {
// Two presets in the form of Slicer's presets.xml (numbers of its CT-Bone and CT-Muscle, from
// Slicer's Modules/Loadable/VolumeRendering/Resources/presets.xml).
const char* kTwoPresets = R"(<MRML>
 <VolumeProperty name="CT-Bone" shade="1" ambient="0.1" diffuse="0.9" specular="0.2" specularPower="10" interpolation="1"
  scalarOpacity="8 -3024 0 -16.4458 0 641.385 0.715686 3071 0.705882"
  colorTransfer="16 -3024 0 0 0 -16.4458 0.729412 0.254902 0.301961 641.385 0.905882 0.815686 0.552941 3071 1 1 1"/>
 <VolumeProperty name="CT-Muscle" shade="0" ambient="0.3" diffuse="0.6" specular="0.1" specularPower="12" interpolation="1"
  scalarOpacity="10 -3024 0 -155.407 0 217.641 0.676471 419.736 0.833333 3071 0.803922"
  colorTransfer="20 -3024 0 0 0 -155.407 0.54902 0.25098 0.14902 217.641 0.882353 0.603922 0.290196 419.736 1 0.937033 0.954531 3071 0.827451 0.658824 1"/>
</MRML>
)";
} // namespace

class TestTransferFunctionStudio : public QObject {
    Q_OBJECT
private slots:
    void importPicksAPresetByNameAsOneUndoStep() {
        const QString file = test::outputDir() + "/two-presets.xml";
        std::ofstream(file.toStdString()) << kTwoPresets;
        MainWindow w(test::startOptions(48, QSize(900, 640)));
        test::waitReady(w);
        const halo::ColorRamp before = w.model()->scene().transferFunction;
        const int steps = w.model()->undoStack()->count();

        QStringList offered;
        test::whenModal<QInputDialog>([&](QInputDialog* d) {
            offered = d->comboBoxItems();
            d->setTextValue("CT-Muscle");
            d->accept();
        });
        QVERIFY(w.importTransferFunction(file));
        QCOMPARE(offered, QStringList({"CT-Bone", "CT-Muscle"}));
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);

        const halo::Volume& v = *w.model()->volume();
        const auto presets = halo::readTransferFunctionFile(file.toStdString());
        const halo::ColorRamp expected = halo::rampFromPreset(presets[1], v.minValue(), v.maxValue());
        QVERIFY(w.model()->scene().transferFunction == expected);
        QVERIFY(!w.model()->scene().render.shading);  // CT-Muscle here says shade="0"
        QCOMPARE(w.model()->scene().render.lighting.ambient, 0.3);
        QTest::qWait(1500);  // a frame with the imported transfer function, for the picture
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->refined(), 120000);
        w.grab().save(test::outputDir() + "/transfer-function-imported.png");

        // Export as .vp.json and read back: the same ramp.
        const QString out = test::outputDir() + "/exported.vp.json";
        QVERIFY(w.exportTransferFunction(out));
        const auto back = halo::readTransferFunctionFile(out.toStdString());
        QCOMPARE(back.size(), std::size_t(1));
        const halo::ColorRamp again = halo::rampFromPreset(back[0], v.minValue(), v.maxValue());
        QCOMPARE(again.points().size(), expected.points().size());
        for (std::size_t i = 0; i < again.points().size(); ++i) {
            QVERIFY(std::abs(again.points()[i].pos - expected.points()[i].pos) < 1e-12);
            QVERIFY(again.points()[i].rgba == expected.points()[i].rgba);
        }

        // Named directly, no list; then undo twice gives back the transfer function before.
        QVERIFY(w.importTransferFunction(file, "CT-Bone"));
        QVERIFY(w.model()->scene().transferFunction == halo::rampFromPreset(presets[0], v.minValue(), v.maxValue()));
        w.model()->undoStack()->undo();
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().transferFunction == before);
        // A preset the file does not hold is refused, the scene untouched.
        QVERIFY(!w.importTransferFunction(file, "CT-AAA"));
        QVERIFY(w.model()->scene().transferFunction == before);
        w.model()->undoStack()->setClean();
    }

    // The user path of "presets carry their look": a Slicer 5 .vp.json with shading off imported
    // through the menu's function, then a template: the imported transfer function, its lighting
    // and its shading stay, and the status line says so; cartoon, which declares shading off,
    // turns a shade-on import's shading off, and the next template back on. Undo takes the
    // template back as one step.
    void templateKeepsAnImportedLook() {
        MainWindow w(test::startOptions(48, QSize(900, 640)));
        test::waitReady(w);
        const halo::Volume& v = *w.model()->volume();
        halo::TransferFunctionPreset look;
        look.name = "look";
        look.opacity = {{v.minValue(), 0}, {v.maxValue(), 0.6}};
        look.color = {{v.minValue(), {0.2, 0.1, 0}}, {v.maxValue(), {1, 0.9, 0.7}}};
        look.shade = false;
        look.lighting = halo::Lighting{0.35, 0.55, 0.05, 7};
        const QString file = test::outputDir() + "/look.vp.json";
        halo::writeTransferFunctionFile(file.toStdString(), look);
        QVERIFY(w.importTransferFunction(file));
        const halo::Scene imported = w.model()->scene();
        QVERIFY(!imported.render.shading);
        QCOMPARE(imported.transferFunctionImport.name, std::string("look"));

        const int steps = w.model()->undoStack()->count();
        QVERIFY(w.applyTemplate("dark-depth-halo"));
        const halo::Scene& s = w.model()->scene();
        QVERIFY(!s.render.shading);
        QVERIFY(s.render.lighting == imported.render.lighting);
        QVERIFY(s.transferFunction == imported.transferFunction);
        QVERIFY(!s.halos.empty() && !(s.halos == imported.halos));
        const QString said = w.statusBar()->currentMessage();
        QVERIFY2(said.contains("kept the imported transfer function 'look' (look.vp.json), its lighting and its shading (off)"),
                 qPrintable(said));
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);
        QTRY_VERIFY_WITH_TIMEOUT(w.view()->refined(), 120000);
        w.grab().save(test::outputDir() + "/template-kept-import.png");  // the status line, for the eye
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene() == imported);

        look.shade = true;
        halo::writeTransferFunctionFile(file.toStdString(), look);
        QVERIFY(w.importTransferFunction(file));
        QVERIFY(w.model()->scene().render.shading);
        QVERIFY(w.applyTemplate("cartoon"));
        QVERIFY(!w.model()->scene().render.shading);
        QVERIFY2(w.statusBar()->currentMessage().contains("shading off, as the template sets it"),
                 qPrintable(w.statusBar()->currentMessage()));
        QVERIFY(w.applyTemplate("dark-depth-halo"));
        QVERIFY(w.model()->scene().render.shading);
        w.model()->undoStack()->setClean();
    }

    // Ctrl+right-drag in the view: window/level on the transfer function, one undo step. The
    // ramp after the drag is halo::windowLevel of the ramp before with the drag's total shift
    // (tests/test_transfer_functions.cpp checks that function against its definition).
    void windowLevelDragIsOneUndoStep() {
        MainWindow w(test::startOptions(48, QSize(900, 640)));
        test::waitReady(w);
        const halo::ColorRamp before = w.model()->scene().transferFunction;
        const int steps = w.model()->undoStack()->count();
        HaloView* v = w.view();
        const QPointF start(v->width() / 2.0, v->height() / 2.0);
        const auto mods = Qt::ControlModifier;
        QMouseEvent press(QEvent::MouseButtonPress, start, v->mapToGlobal(start), Qt::RightButton, Qt::RightButton, mods);
        QApplication::sendEvent(v, &press);
        for (int i = 1; i <= 4; ++i) {
            const QPointF at = start + QPointF(25.0 * i, -50.0 * i);
            QMouseEvent move(QEvent::MouseMove, at, v->mapToGlobal(at), Qt::NoButton, Qt::RightButton, mods);
            QApplication::sendEvent(v, &move);
        }
        const QPointF end = start + QPointF(100, -200);
        QMouseEvent release(QEvent::MouseButtonRelease, end, v->mapToGlobal(end), Qt::RightButton, Qt::NoButton, mods);
        QApplication::sendEvent(v, &release);
        const auto [level, width] = v->windowLevelOf(100, -200);
        QVERIFY(width < 1 && level > 0);
        QVERIFY(w.model()->scene().transferFunction == halo::windowLevel(before, level, width));
        QVERIFY(!(w.model()->scene().transferFunction == before));
        QCOMPARE(w.model()->undoStack()->count(), steps + 1);
        w.model()->undoStack()->undo();
        QVERIFY(w.model()->scene().transferFunction == before);
        w.model()->undoStack()->setClean();
    }
};

HALO_STUDIO_GL_TEST_MAIN(TestTransferFunctionStudio)

#include "test_transfer_function_studio.moc"
