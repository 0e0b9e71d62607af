// The transfer function dock's axis in the scan's units (issue 40, part), offscreen: on a CT in
// Hounsfield units the editor's axis reads -1000 HU to 1000 HU at its five grid lines and the
// value under the cursor is given in HU (within one pixel's worth of HU of where the cursor is);
// on a scan of other values the axis has the stored values and no unit. The same on the two CTs in
// HU that the build writes as MetaImage with their modality (scripts/cthead-hu.py: the UNC CT head
// with its assumed offset; scripts/make-body-phantom.py: the trunk phantom, the clinical-style CT).
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMouseEvent>
#include <QTest>

#include "RampEditor.h"
#include "SceneModel.h"
#include "TransferFunctionPanel.h"
#include "halo/Scene.h"
#include "halo/Volume.h"
#include "halo/VolumeIO.h"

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

// The readout with the cursor at `hu`: its HU value and the HU one pixel of the plot spans.
std::pair<double, double> readoutAt(RampEditor* ed, double lo, double hi, double hu) {
    const QPointF at = ed->toWidget((hu - lo) / (hi - lo), 0.5);
    QMouseEvent move(QEvent::MouseMove, at, ed->mapToGlobal(at), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(ed, &move);
    const QString r = ed->readout();
    if (!r.contains(" HU, opacity ")) return {std::nan(""), 0};
    return {r.section(' ', 0, 0).toDouble(), (hi - lo) / ed->plotRect().width()};
}

// The dock on a CT in HU: its axis labels and the readout at 400 HU, within one pixel's worth
// of HU (and half a unit for the rounding); the dock's picture goes to test-output/studio/`shot`.
void checkHuAxis(const std::shared_ptr<halo::Volume>& v, const QStringList& labels, const char* shot) {
    SceneModel m;
    m.setDocument(halo::defaultScene(*v), v);
    TransferFunctionPanel panel(&m);
    panel.resize(400, 260);
    panel.show();
    auto* ed = panel.findChild<RampEditor*>("transferFunctionEditor");
    QVERIFY(ed);
    QCOMPARE(ed->axisLabels(), labels);
    const auto [hu, perPixel] = readoutAt(ed, v->minValue(), v->maxValue(), 400);
    std::printf("%s: readout %.0f HU at 400 HU (one pixel %.2f HU)\n", shot, hu, perPixel);
    QVERIFY2(std::abs(hu - 400) <= perPixel + 0.5, qPrintable(ed->readout()));
    QDir().mkpath(QString(HALO_TEST_OUTPUT) + "/studio");  // when this test runs alone
    panel.grab().save(QString(HALO_TEST_OUTPUT) + "/studio/" + shot);
}

// A CT in HU the build wrote (.mha with Modality = MET_MOD_CT).
void checkHuFile(const char* path, const QStringList& labels, const char* shot) {
    if (!QFileInfo::exists(path)) QSKIP(qPrintable(QString("%1 was not written (no python3, or no shared data)").arg(path)));
    const auto v = std::make_shared<halo::Volume>(halo::loadVolume(path));
    QVERIFY2(halo::holdsHounsfieldUnits(*v), path);
    checkHuAxis(v, labels, shot);
}
} // namespace

class TestTfAxis : public QObject {
    Q_OBJECT
private slots:
    void axisInHounsfieldUnits() {
        // -1000 to 1000 HU: 400 HU lies at 70% of the plot.
        checkHuAxis(huSlabs(true), {"-1000 HU", "-500 HU", "0 HU", "500 HU", "1000 HU"}, "tf-axis-hu.png");
    }

    void axisInStoredValuesWithoutUnit() {
        SceneModel m;
        const auto v = huSlabs(false);
        m.setDocument(halo::defaultScene(*v), v);
        TransferFunctionPanel panel(&m);
        auto* ed = panel.findChild<RampEditor*>("transferFunctionEditor");
        QCOMPARE(ed->axisLabels(), QStringList({"0", "64", "128", "191", "255"}));
    }

    // The CT head in assumed HU: stored 0..3272 less 1024, so -1024..2248 HU in quarters of 818.
    void axisInHuOnTheCtHead() {
#ifdef HALO_CTHEAD_HU_MHA
        checkHuFile(HALO_CTHEAD_HU_MHA, {"-1024 HU", "-206 HU", "612 HU", "1430 HU", "2248 HU"}, "tf-axis-cthead-hu.png");
#else
        QSKIP("no python3 or no ../shared/data/cthead_unc: the CT head in HU was not written");
#endif
    }

    // The trunk phantom: air -1000 HU to cortical bone 1500 HU by construction, quarters of 625.
    void axisInHuOnTheTrunkPhantom() {
#ifdef HALO_TRUNK_HU_MHA
        checkHuFile(HALO_TRUNK_HU_MHA, {"-1000 HU", "-375 HU", "250 HU", "875 HU", "1500 HU"}, "tf-axis-trunk-hu.png");
#else
        QSKIP("no python3: the trunk phantom in HU was not written");
#endif
    }
};

QTEST_MAIN(TestTfAxis)

#include "test_tf_axis.moc"
