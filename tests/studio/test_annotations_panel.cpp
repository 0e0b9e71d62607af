// The Annotations dock (widgets/AnnotationsPanel): each control edits the scene's annotations in
// one undo step, and the panel says when letters cannot be shown (the orientation is a guess).
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QTest>
#include <QUndoStack>

#include "AnnotationsPanel.h"
#include "SceneModel.h"

using namespace studio;

namespace {
std::shared_ptr<halo::Volume> smallVolume(bool orientationKnown) {
    auto v = std::make_shared<halo::Volume>(glm::ivec3(8, 8, 8), halo::VoxelType::UInt8);
    v->orientationKnown = orientationKnown;
    v->updateStatistics();
    return v;
}

QCheckBox* box(QWidget& w, const QString& text) {
    for (QCheckBox* b : w.findChildren<QCheckBox*>())
        if (b->text().startsWith(text)) return b;
    return nullptr;
}
} // namespace

class TestAnnotationsPanel : public QObject {
    Q_OBJECT
private slots:
    void editsAreUndoSteps() {
        SceneModel m;
        m.setDocument(halo::Scene{}, smallVolume(true));
        AnnotationsPanel panel(&m);
        panel.show();
        const halo::Scene s0 = m.scene();
        QCheckBox* bar = box(panel, "Scale bar");
        QVERIFY(bar);
        bar->click();
        QCOMPARE(m.scene().annotations.scaleBarMm, 50.0);
        auto* length = panel.findChild<QDoubleSpinBox*>("scaleBarLength");
        QVERIFY(length);
        length->setValue(20);
        QCOMPARE(m.scene().annotations.scaleBarMm, 20.0);
        panel.findChild<QComboBox*>()->setCurrentIndex(4);  // top left
        QCOMPARE(m.scene().annotations.scaleBarCorner, halo::FigureCorner::TopLeft);
        box(panel, "Orientation letters")->click();
        QVERIFY(m.scene().annotations.orientationLetters);
        const halo::Scene s1 = m.scene();
        QCOMPARE(m.undoStack()->count(), 4);
        for (int i = 0; i < 4; ++i) m.undoStack()->undo();
        QVERIFY(m.scene() == s0);
        QVERIFY(!bar->isChecked());
        for (int i = 0; i < 4; ++i) m.undoStack()->redo();
        QVERIFY(m.scene() == s1);
        QCOMPARE(length->value(), 20.0);
    }

    void saysWhenLettersCannotShow() {
        SceneModel m;
        m.setDocument(halo::Scene{}, smallVolume(false));
        AnnotationsPanel panel(&m);
        panel.show();
        box(panel, "Orientation letters")->click();
        bool said = false;
        for (QLabel* l : panel.findChildren<QLabel*>())
            if (l->isVisible() && l->text().contains("no orientation")) said = true;
        QVERIFY(said);
        m.edit("Orientation", [](halo::Scene& s) { s.volume.orientation = "LPI"; });
        for (QLabel* l : panel.findChildren<QLabel*>()) QVERIFY(!l->isVisible() || !l->text().contains("no orientation"));
    }
};

QTEST_MAIN(TestAnnotationsPanel)
#include "test_annotations_panel.moc"
