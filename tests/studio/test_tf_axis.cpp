// The transfer function dock's axis in the scan's units (issue 40, part), offscreen: on a CT in
// Hounsfield units the editor's axis reads -1000 HU to 1000 HU at its five grid lines and the
// value under the cursor is given in HU (within one pixel's worth of HU of where the cursor is);
// on a scan of other values the axis has the stored values and no unit.
#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "RampEditor.h"
#include "SceneModel.h"
#include "TransferFunctionPanel.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

using namespace studio;

namespace {
// A slab of air (-1000 HU) and one of dense bone (1000 HU): the range's ends.
std::shared_ptr<halo::Volume> huSlabs(bool ct) {
    auto v = std::make_shared<halo::Volume>(glm::ivec3(8, 8, 8), halo::VoxelType::Int16);
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v->setValue(i, j, k, ct ? (i < 4 ? -1000 : 1000) : (i < 4 ? 0 : 255));
    v->modality = ct ? "CT" : "";
    v->updateStatistics();
    return v;
}
} // namespace

class TestTfAxis : public QObject {
    Q_OBJECT
private slots:
    void axisInHounsfieldUnits() {
        SceneModel m;
        const auto v = huSlabs(true);
        m.setDocument(halo::defaultScene(*v), v);
        TransferFunctionPanel panel(&m);
        panel.resize(400, 260);
        panel.show();
        auto* ed = panel.findChild<RampEditor*>("transferFunctionEditor");
        QVERIFY(ed);
        QCOMPARE(ed->axisLabels(), QStringList({"-1000 HU", "-500 HU", "0 HU", "500 HU", "1000 HU"}));
        // The cursor at 70% of the plot: 400 HU, within the HU one pixel spans.
        const QPointF at = ed->toWidget(0.7, 0.5);
        QMouseEvent move(QEvent::MouseMove, at, ed->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(ed, &move);
        const QString r = ed->readout();
        QVERIFY2(r.contains(" HU, opacity "), qPrintable(r));
        const double hu = r.section(' ', 0, 0).toDouble();
        const double huPerPixel = 2000.0 / ed->plotRect().width();
        QVERIFY2(std::abs(hu - 400) <= huPerPixel + 0.5, qPrintable(r));
        panel.grab().save(QString(HALO_TEST_OUTPUT) + "/studio/tf-axis-hu.png");
    }

    void axisInStoredValuesWithoutUnit() {
        SceneModel m;
        const auto v = huSlabs(false);
        m.setDocument(halo::defaultScene(*v), v);
        TransferFunctionPanel panel(&m);
        auto* ed = panel.findChild<RampEditor*>("transferFunctionEditor");
        QCOMPARE(ed->axisLabels(), QStringList({"0", "64", "128", "191", "255"}));
    }
};

QTEST_MAIN(TestTfAxis)

#include "test_tf_axis.moc"
