// Widget tests of the studio's editors on the offscreen platform: each gesture changes the model
// as intended and is one undo step that undoes and redoes exactly.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QTreeWidget>
#include <QDoubleSpinBox>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <cmath>
#include <numbers>

#include "AngularBrush.h"
#include "ClippingPanel.h"
#include "DirectionPanel.h"
#include "DepthFadePanel.h"
#include "halo/QualityPresets.h"
#include "halo/SceneIO.h"
#include "DragField.h"
#include "HalosPanel.h"
#include "LabelsPanel.h"
#include "Presets.h"
#include "ProfilePanel.h"
#include "RenderSettingsPanel.h"
#include "RampEditor.h"
#include "SceneModel.h"
#include "TransferFunctionPanel.h"
#include "ValueInfluencePanel.h"

using namespace studio;

namespace {

void send(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button = Qt::LeftButton,
          Qt::KeyboardModifiers mods = {}) {
    const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(button);
    QMouseEvent e(type, pos, w->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : button, buttons, mods);
    QCoreApplication::sendEvent(w, &e);
}

/// Press at `from`, move in steps to `to`, release: one drag.
void drag(QWidget* w, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}, int steps = 6) {
    send(w, QEvent::MouseButtonPress, from, Qt::LeftButton, mods);
    for (int i = 1; i <= steps; ++i) send(w, QEvent::MouseMove, from + (to - from) * (double(i) / steps), Qt::LeftButton, mods);
    send(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, mods);
}

void click(QWidget* w, QPointF at, Qt::MouseButton b = Qt::LeftButton) {
    send(w, QEvent::MouseButtonPress, at, b);
    send(w, QEvent::MouseButtonRelease, at, b);
}

/// A model with a small document: two-point transfer function, one halo.
void setUp(SceneModel& m) {
    halo::Scene s;
    s.transferFunction = halo::ColorRamp({{0.2, {1, 0, 0, 0.0}}, {0.9, {1, 1, 1, 1.0}}});
    s.halos.push_back(newHalo("Test halo"));
    s.halos[0].linkToTransferFunction = false;
    auto v = std::make_shared<halo::Volume>(glm::ivec3(8, 8, 8), halo::VoxelType::UInt8);
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v->setValue(i, j, k, (i * 32) % 256);
    v->updateStatistics();
    m.setDocument(s, v);
}

/// Undoes `steps` steps, expecting `before`, then redoes them, expecting `after`.
void checkUndoRedo(SceneModel& m, int steps, const halo::Scene& before, const halo::Scene& after) {
    QVERIFY(m.scene() == after);
    for (int i = 0; i < steps; ++i) m.undoStack()->undo();
    QVERIFY(m.scene() == before);
    for (int i = 0; i < steps; ++i) m.undoStack()->redo();
    QVERIFY(m.scene() == after);
}

} // namespace

class TestWidgets : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QCoreApplication::setOrganizationName("HaloStudioTest"); }

    // The Labels dock: search, show/hide, solid, which halos a label feeds; one undo step each,
    // styles and influences by label name.
    void labelsPanelEditsStylesAndInfluences() {
        SceneModel m;
        setUp(m);
        auto map = std::make_shared<halo::LabelMap>();
        map->dims = {8, 8, 8};
        map->path = "/case/labels.nrrd";
        map->entries = {{0, "(none)", {0, 0, 0}}, {4, "Hippocampus_L", {1, 0, 0}}, {5, "Hippocampus_R", {0, 1, 0}},
                        {9, "Amygdala_L", {0, 0, 1}}};
        map->voxelCounts = {500, 4, 4, 4};
        map->voxels.assign(512, 0);
        LabelsPanel panel(&m);
        QTreeWidget* list = panel.list();
        QCOMPARE(list->topLevelItemCount(), 0);  // no map used yet
        m.setLabels(map);
        m.edit("Open label map", [&](halo::Scene& s) { s.labels.path = map->path; });
        QCOMPARE(list->topLevelItemCount(), 4);
        QCOMPARE(list->columnCount(), LabelsPanel::haloColumn(0) + 1);
        QCOMPARE(list->headerItem()->text(LabelsPanel::haloColumn(0)), QString("Test halo"));
        panel.setFilter("hippo");
        QVERIFY(list->topLevelItem(0)->isHidden());
        QVERIFY(!list->topLevelItem(1)->isHidden() && !list->topLevelItem(2)->isHidden());
        QVERIFY(list->topLevelItem(3)->isHidden());
        panel.setFilter("9");
        QVERIFY(!list->topLevelItem(3)->isHidden());
        panel.setFilter("");

        const halo::Scene before = m.scene();
        const int undoBefore = m.undoStack()->count();
        list->topLevelItem(0)->setCheckState(LabelsPanel::kShow, Qt::Unchecked);  // hide the background
        QCOMPARE(m.undoStack()->count(), undoBefore + 1);
        QCOMPARE(int(m.scene().labels.styles.size()), 1);
        QCOMPARE(QString::fromStdString(m.scene().labels.styles[0].name), QString("(none)"));
        QVERIFY(!m.scene().labels.styles[0].visible);
        list->topLevelItem(1)->setCheckState(LabelsPanel::kSolid, Qt::Checked);
        QVERIFY(m.scene().labels.styles[1].solid > 0 && m.scene().labels.styles[1].recolor);
        list->topLevelItem(1)->setCheckState(LabelsPanel::haloColumn(0), Qt::Checked);
        list->topLevelItem(2)->setCheckState(LabelsPanel::haloColumn(0), Qt::Checked);
        const halo::LabelInfluence& li = m.scene().halos[0].labelInfluence;
        QVERIFY(li.enabled);
        QCOMPARE(int(li.labels.size()), 2);
        QCOMPARE(QString::fromStdString(li.labels[1].name), QString("Hippocampus_R"));
        QCOMPARE(m.undoStack()->count(), undoBefore + 4);
        const halo::Scene after = m.scene();
        checkUndoRedo(m, 4, before, after);
        // The checks follow the model (undo shows the label again).
        m.undoStack()->undo();
        QCOMPARE(list->topLevelItem(2)->checkState(LabelsPanel::haloColumn(0)), Qt::Unchecked);
        m.undoStack()->redo();
        QCOMPARE(list->topLevelItem(2)->checkState(LabelsPanel::haloColumn(0)), Qt::Checked);
        // Unticking every label lifts the limit: the halo seeds from the data again.
        list->topLevelItem(1)->setCheckState(LabelsPanel::haloColumn(0), Qt::Unchecked);
        list->topLevelItem(2)->setCheckState(LabelsPanel::haloColumn(0), Qt::Unchecked);
        QVERIFY(!m.scene().halos[0].labelInfluence.enabled);
        // Recolouring is one step; the transfer function's colour again drops the colour.
        panel.recolor(3, QColor(0, 255, 0));
        const halo::LabelStyle& amy = m.scene().labels.styles.back();
        QCOMPARE(QString::fromStdString(amy.name), QString("Amygdala_L"));
        QVERIFY(amy.recolor && amy.color == glm::dvec3(0, 1, 0));
        panel.recolor(3, QColor());
        QCOMPARE(int(m.scene().labels.styles.size()), 2);
        // Showing the background again drops its style.
        list->topLevelItem(0)->setCheckState(LabelsPanel::kShow, Qt::Checked);
        QCOMPARE(int(m.scene().labels.styles.size()), 1);  // Hippocampus_L stays solid
    }

    // The Labels dock's Callout column: ticking adds the label's callout (one undo step, by
    // value and name), unticking removes it. A label that shows nowhere stays unanchored.
    void labelsPanelAddsCallouts() {
        SceneModel m;
        setUp(m);
        auto map = std::make_shared<halo::LabelMap>();
        map->dims = {8, 8, 8};
        map->path = "/case/labels.nrrd";
        map->entries = {{0, "(none)", {0, 0, 0}}, {4, "Hippocampus_L", {1, 0, 0}}};
        map->voxelCounts = {512, 0};
        map->voxels.assign(512, 0);
        LabelsPanel panel(&m);
        m.setLabels(map);
        m.edit("Open label map", [&](halo::Scene& s) { s.labels.path = map->path; });
        QTreeWidget* list = panel.list();
        QCOMPARE(list->headerItem()->text(LabelsPanel::kCallout), QString("Callout"));
        const halo::Scene before = m.scene();
        list->topLevelItem(1)->setCheckState(LabelsPanel::kCallout, Qt::Checked);
        QCOMPARE(int(m.scene().annotations.callouts.size()), 1);
        QCOMPARE(QString::fromStdString(m.scene().annotations.callouts[0].name), QString("Hippocampus_L"));
        QCOMPARE(m.scene().annotations.callouts[0].value, 4);
        QVERIFY(!m.scene().annotations.callouts[0].anchored);  // no voxel of it: it shows nowhere
        const halo::Scene after = m.scene();
        checkUndoRedo(m, 1, before, after);
        list->topLevelItem(1)->setCheckState(LabelsPanel::kCallout, Qt::Unchecked);
        QVERIFY(m.scene().annotations.callouts.empty());
        m.undoStack()->undo();
        QCOMPARE(list->topLevelItem(1)->checkState(LabelsPanel::kCallout), Qt::Checked);
    }

    void modelMergesOneInteraction() {
        SceneModel m;
        setUp(m);
        const halo::Scene s0 = m.scene();
        m.beginInteraction();
        for (int i = 1; i <= 5; ++i) m.edit("spread", [&](halo::Scene& s) { s.halos[0].spread = 0.1 * i; }, 7);
        m.endInteraction();
        QCOMPARE(m.undoStack()->count(), 1);
        m.edit("a", [](halo::Scene& s) { s.halos[0].alpha = 3; }, 7);
        m.edit("b", [](halo::Scene& s) { s.halos[0].alpha = 4; }, 7);
        QCOMPARE(m.undoStack()->count(), 3);  // outside an interaction nothing merges
        m.edit("none", [](halo::Scene&) {});
        QCOMPARE(m.undoStack()->count(), 3);  // no change, no step
        checkUndoRedo(m, 3, s0, m.scene());
        // A drag that ends where it began leaves no step.
        const double beta0 = m.scene().halos[0].beta;
        m.beginInteraction();
        m.edit("x", [](halo::Scene& s) { s.halos[0].beta = 9; }, 7);
        m.edit("x", [&](halo::Scene& s) { s.halos[0].beta = beta0; }, 7);
        m.endInteraction();
        QCOMPARE(m.undoStack()->count(), 3);
    }

    // Typing a point in: the value box is in the axis's units (the volume's range, 0..224 here),
    // the position follows exactly (value - lo) / (hi - lo); a value past a neighbour stops at it,
    // as a drag does, and the box shows where the point went; undo brings the curve back.
    void transferFunctionTypedPoint() {
        SceneModel m;
        setUp(m);
        TransferFunctionPanel panel(&m);
        panel.resize(520, 260);
        panel.show();
        RampEditor* ed = panel.editor();
        auto* value = panel.findChild<QDoubleSpinBox*>("TransferFunctionPointValue");
        auto* opacity = panel.findChild<QDoubleSpinBox*>("TransferFunctionPointOpacity");
        QVERIFY(value && opacity);
        const halo::Scene s0 = m.scene();
        ed->setSelected(-1);
        QVERIFY(!value->isEnabled());
        ed->setSelected(0);
        QVERIFY(value->isEnabled());
        QCOMPARE(value->minimum(), 0.0);
        QCOMPARE(value->maximum(), 224.0);
        QCOMPARE(value->value(), 0.2 * 224);

        value->setValue(112);
        QCOMPARE(m.scene().transferFunction.points()[0].pos, 0.5);
        opacity->setValue(0.25);
        QCOMPARE(m.scene().transferFunction.points()[0].rgba.a, 0.25);
        QCOMPARE(m.scene().transferFunction.points()[0].rgba.r, 1.0);  // the colour stays

        value->setValue(224);  // past the next point at 0.9
        const auto& p = m.scene().transferFunction.points();
        QVERIFY(p[0].pos <= p[1].pos);
        QCOMPARE(value->value(), std::round(p[0].pos * 224 * 10) / 10);
        while (m.undoStack()->canUndo()) m.undoStack()->undo();
        QVERIFY(m.scene() == s0);
    }

    void transferFunctionAddAndMovePoint() {
        SceneModel m;
        setUp(m);
        TransferFunctionPanel panel(&m);
        panel.resize(420, 260);
        panel.show();
        RampEditor* ed = panel.editor();
        const halo::Scene s0 = m.scene();

        click(ed, ed->toWidget(0.5, 0.4));
        const auto& pts = m.scene().transferFunction.points();
        QCOMPARE(int(pts.size()), 3);
        QVERIFY(std::fabs(pts[1].pos - 0.5) < 0.01);
        QVERIFY(std::fabs(pts[1].rgba.a - 0.4) < 0.01);
        QCOMPARE(m.undoStack()->count(), 1);
        const halo::Scene s1 = m.scene();

        drag(ed, ed->toWidget(0.5, 0.4), ed->toWidget(0.6, 0.75));
        QCOMPARE(int(m.scene().transferFunction.points().size()), 3);
        QVERIFY(std::fabs(m.scene().transferFunction.points()[1].pos - 0.6) < 0.01);
        QVERIFY(std::fabs(m.scene().transferFunction.points()[1].rgba.a - 0.75) < 0.01);
        QCOMPARE(m.undoStack()->count(), 2);  // the whole drag is one step
        const halo::Scene s2 = m.scene();
        checkUndoRedo(m, 1, s1, s2);
        checkUndoRedo(m, 2, s0, s2);
        QVERIFY(ed->ramp() == m.scene().transferFunction);  // the editor follows undo

        // A point cannot be dragged past its neighbours: the order holds.
        drag(ed, ed->toWidget(0.6, 0.75), ed->toWidget(0.05, 0.75));
        const auto& p = m.scene().transferFunction.points();
        QVERIFY(p[0].pos <= p[1].pos && p[1].pos <= p[2].pos);

        // Right-click deletes, and undoes.
        const halo::Scene s3 = m.scene();
        click(ed, ed->toWidget(p[1].pos, p[1].rgba.a), Qt::RightButton);
        QCOMPARE(int(m.scene().transferFunction.points().size()), 2);
        checkUndoRedo(m, 1, s3, m.scene());

        // Recolouring the selected point.
        ed->setSelected(0);
        const halo::Scene s4 = m.scene();
        ed->setSelectedColor({0, 0, 1});
        QVERIFY(m.scene().transferFunction.points()[0].rgba == glm::dvec4(0, 0, 1, 0));
        checkUndoRedo(m, 1, s4, m.scene());
    }

    void brushingChangesDirectionalInfluence() {
        SceneModel m;
        setUp(m);
        DirectionPanel panel(&m);
        panel.resize(300, 360);
        panel.show();
        AngularBrush* b = panel.brush();
        const halo::Scene s0 = m.scene();
        QVERIFY(m.scene().halos[0].directionalInfluence.isConstant());

        drag(b, b->pointAt(70, 0.6), b->pointAt(130, 0.6));
        const halo::AngularFunction& f = m.scene().halos[0].directionalInfluence;
        QCOMPARE(int(f.ranges.size()), 1);
        QVERIFY(std::fabs(f.ranges[0].centerDeg - 100) < 1.5);
        QVERIFY(std::fabs(f.ranges[0].widthDeg - 60) < 3);
        auto hd = [&](double deg) { return m.scene().halos[0].directionalInfluence.evaluate(deg * std::numbers::pi / 180); };
        QVERIFY(std::fabs(hd(100) - 1.0) < 1e-9);
        QVERIFY(hd(280) < 1e-9);
        QCOMPARE(m.undoStack()->count(), 1);
        const halo::Scene s1 = m.scene();
        checkUndoRedo(m, 1, s0, s1);

        // Dragging the centre dot turns the range.
        drag(b, b->pointAt(100, 1.0), b->pointAt(200, 1.0));
        QVERIFY(std::fabs(m.scene().halos[0].directionalInfluence.ranges[0].centerDeg - 200) < 1.5);
        QVERIFY(hd(200) > 0.999 && hd(100) < 1e-9);
        QCOMPARE(m.undoStack()->count(), 2);
        checkUndoRedo(m, 1, s1, m.scene());

        // Shift on an edge dot softens it.
        const halo::Scene s2 = m.scene();
        const auto r = m.scene().halos[0].directionalInfluence.ranges[0];
        drag(b, b->pointAt(r.centerDeg + r.widthDeg / 2, 1.0), b->pointAt(r.centerDeg + r.widthDeg / 2 + 50, 1.0),
             Qt::ShiftModifier);
        QVERIFY(std::fabs(m.scene().halos[0].directionalInfluence.ranges[0].softnessDeg - 50) < 2);
        checkUndoRedo(m, 1, s2, m.scene());

        // Right-click removes the range: all directions again.
        const halo::Scene s3 = m.scene();
        click(b, b->pointAt(200, 0.6), Qt::RightButton);
        QVERIFY(m.scene().halos[0].directionalInfluence.isConstant());
        checkUndoRedo(m, 1, s3, m.scene());
    }

    void editingAProfileStop() {
        SceneModel m;
        setUp(m);
        ProfilePanel panel(&m);
        panel.resize(420, 320);
        panel.show();
        RampEditor* ed = panel.editor();
        const halo::Scene s0 = m.scene();
        const auto p0 = m.scene().halos[0].profile.points();
        QCOMPARE(int(p0.size()), 2);

        // Lower the opaque end stop's opacity: the profile changes there and only there.
        drag(ed, ed->toWidget(1.0, 1.0), ed->toWidget(1.0, 0.5));
        const auto& p = m.scene().halos[0].profile.points();
        QCOMPARE(int(p.size()), 2);
        QVERIFY(std::fabs(p[1].rgba.a - 0.5) < 0.01);
        QVERIFY(p[0] == p0[0]);
        QVERIFY(std::fabs(m.scene().halos[0].profile.evaluate(1.0).a - 0.5) < 0.01);
        QCOMPARE(m.undoStack()->count(), 1);
        checkUndoRedo(m, 1, s0, m.scene());

        // A new stop in the middle.
        const halo::Scene s1 = m.scene();
        click(ed, ed->toWidget(0.3, 0.8));
        QCOMPARE(int(m.scene().halos[0].profile.points().size()), 3);
        QVERIFY(std::fabs(m.scene().halos[0].profile.evaluate(0.3).a - 0.8) < 0.01);
        checkUndoRedo(m, 1, s1, m.scene());
    }

    void profilePresetShapes() {
        const auto ramp = profilePreset(ProfileShape::ColorRamp, {1, 0, 0}, {0, 0, 1});
        QVERIFY(std::fabs(ramp.evaluate(0.5).a - 0.5) < 1e-9);
        const auto sharp = profilePreset(ProfileShape::SharpBorder, {1, 0, 0}, {0, 0, 1});
        QVERIFY(sharp.evaluate(0.3).a == 1.0 && sharp.evaluate(0.9).a == 1.0);
        const auto fade = profilePreset(ProfileShape::ColorFade, {1, 0, 0}, {0, 0, 1});
        QVERIFY(fade.evaluate(1.0).r == 1.0 && fade.evaluate(0.2).b == 1.0);
    }

    void clippingPanelCutsAndCrops() {
        SceneModel m;
        setUp(m);
        ClippingPanel panel(&m);
        panel.resize(340, 520);
        panel.show();
        const halo::Scene s0 = m.scene();
        QPushButton* add = nullptr;
        for (QPushButton* b : panel.findChildren<QPushButton*>())
            if (b->text() == "Add cut") add = b;
        QVERIFY(add);
        add->click();
        QCOMPARE(int(m.scene().clipping.planes.size()), 1);
        // Faces the viewer: the normal points from the target towards the eye.
        const glm::dvec3 towards = glm::normalize(m.scene().camera.rotation * glm::dvec3(0, 0, 1));
        QVERIFY(glm::length(m.scene().clipping.planes[0].normal - towards) < 1e-9);
        QCOMPARE(panel.currentPlane(), 0);
        const halo::Scene cut = m.scene();
        // The crop's first field ("i from") by a drag: one merged step, within [0, hi - 0.01].
        auto* iFrom = panel.findChildren<DragField*>().at(1);  // after the plane offset field
        const QPointF c(iFrom->width() / 2.0, iFrom->height() / 2.0);
        drag(iFrom, c, c + QPointF(100, 0), {}, 10);
        QVERIFY(m.scene().clipping.cropLo.x > 0.1 && m.scene().clipping.cropLo.x < 0.99);
        QCOMPARE(m.undoStack()->count(), 2);
        checkUndoRedo(m, 2, s0, m.scene());
        m.undoStack()->undo();
        QVERIFY(m.scene() == cut);
        // Switching the cut off through its tick.
        auto* list = panel.findChild<QListWidget*>();
        list->item(0)->setCheckState(Qt::Unchecked);
        QVERIFY(!m.scene().clipping.planes[0].enabled);
    }

    // Gradient smoothing: automatic by default (the field shows what auto is for the volume and is
    // off); unticked, the sigma starts there and a drag edits it; each change is one undo step.
    void renderSettingsGradientSmoothing() {
        SceneModel m;
        setUp(m);
        RenderSettingsPanel panel(&m);
        panel.resize(340, 620);
        panel.show();
        const halo::Scene s0 = m.scene();
        QCheckBox* autoBox = nullptr;
        for (QCheckBox* b : panel.findChildren<QCheckBox*>())
            if (b->text().startsWith("Smoothed gradients")) autoBox = b;
        QVERIFY(autoBox);
        DragField* sigma = nullptr;
        for (DragField* f : panel.findChildren<DragField*>())
            if (f->isEnabled() == false) sigma = f;
        QVERIFY(sigma);
        QVERIFY(autoBox->isChecked());
        QCOMPARE(sigma->value(), halo::autoGradientSmoothing(*m.volume()));
        autoBox->click();
        QCOMPARE(m.scene().render.gradientSmoothing, halo::autoGradientSmoothing(*m.volume()));
        QVERIFY(sigma->isEnabled());
        const QPointF c(sigma->width() / 2.0, sigma->height() / 2.0);
        drag(sigma, c, c + QPointF(40, 0), {}, 8);
        QVERIFY(m.scene().render.gradientSmoothing > halo::autoGradientSmoothing(*m.volume()) + 0.1);
        QCOMPARE(m.undoStack()->count(), 2);
        checkUndoRedo(m, 2, s0, m.scene());
        autoBox->click();
        QCOMPARE(m.scene().render.gradientSmoothing, halo::kAutoGradientSmoothing);
        QVERIFY(!sigma->isEnabled());
    }

    // Quality by name: the combo shows Custom for a new scene; picking Draft, then Final, sets
    // each preset's fields (halo/QualityPresets.h) in one undo step each and keeps the template's
    // N and halos; the combo follows; undo brings the settings before back, and editing a field
    // by hand shows Custom again.
    void renderSettingsQuality() {
        SceneModel m;
        setUp(m);
        RenderSettingsPanel panel(&m);
        QComboBox* quality = nullptr;
        for (QComboBox* c : panel.findChildren<QComboBox*>())
            if (c->count() == 3 && c->itemText(0) == "Custom") quality = c;
        QVERIFY(quality);
        QCOMPARE(quality->itemText(1), QString("Draft"));
        QCOMPARE(quality->itemText(2), QString("Final"));
        QCOMPARE(quality->currentIndex(), 0);
        const halo::Scene s0 = m.scene();
        const halo::QualityPreset* draft = halo::findQualityPreset("draft");
        const halo::QualityPreset* fin = halo::findQualityPreset("final");
        QVERIFY(draft && fin);
        quality->setCurrentIndex(1);
        emit quality->activated(1);
        QCOMPARE(m.scene().render.sampleDistance, draft->sampleDistance);
        QCOMPARE(m.scene().haloSettings.slicesPerGeneration, draft->slicesPerGeneration);
        QCOMPARE(m.scene().haloSettings.halfResolution, draft->halfResolution);
        QCOMPARE(m.scene().render.reconstruction, draft->reconstruction);
        QCOMPARE(m.scene().render.surfaceSubsamples, draft->surfaceSubsamples);
        QCOMPARE(m.scene().render.seedSubsteps, draft->seedSubsteps);
        QCOMPARE(m.scene().haloSettings.spreadingPasses, s0.haloSettings.spreadingPasses);
        QVERIFY(m.scene().halos == s0.halos);
        QCOMPARE(m.undoStack()->count(), 1);
        const halo::Scene afterDraft = m.scene();
        quality->setCurrentIndex(2);
        emit quality->activated(2);
        QCOMPARE(m.scene().render.sampleDistance, fin->sampleDistance);
        QCOMPARE(m.scene().haloSettings.slicesPerGeneration, fin->slicesPerGeneration);
        QCOMPARE(m.scene().haloSettings.halfResolution, fin->halfResolution);
        QCOMPARE(m.scene().render.surfaceSubsamples, fin->surfaceSubsamples);
        QCOMPARE(m.undoStack()->count(), 2);
        QCOMPARE(quality->currentIndex(), 2);
        m.undoStack()->undo();
        QVERIFY(m.scene() == afterDraft);
        QCOMPARE(quality->currentIndex(), 1);
        m.undoStack()->undo();
        QVERIFY(m.scene() == s0);
        QCOMPARE(quality->currentIndex(), 0);
        m.undoStack()->redo();
        m.edit("hand edit", [](halo::Scene& s) { s.render.sampleDistance *= 0.5; });
        QCOMPARE(quality->currentIndex(), 0);
    }

    // Reconstruction: the combo shows the scene's (auto for a new one) and sets it in one undo step.
    void renderSettingsReconstruction() {
        SceneModel m;
        setUp(m);
        RenderSettingsPanel panel(&m);
        QComboBox* rec = nullptr;
        for (QComboBox* c : panel.findChildren<QComboBox*>())
            if (c->count() == 4 && c->itemText(2).startsWith("Cubic")) rec = c;
        QVERIFY(rec);
        QCOMPARE(rec->currentIndex(), int(m.scene().render.reconstruction));
        const halo::Scene s0 = m.scene();
        rec->setCurrentIndex(3);
        emit rec->activated(3);
        QCOMPARE(m.scene().render.reconstruction, halo::Reconstruction::Smooth);
        QCOMPARE(m.undoStack()->count(), 1);
        checkUndoRedo(m, 1, s0, m.scene());
    }

    // A colour volume shows the colour rows (hidden for scalar volumes): the volume's own colours
    // and what the opacity reads; choosing a channel makes the scalar values again from the
    // colours, and undo brings the luminance back.
    void renderSettingsColourVolume() {
        SceneModel m;
        setUp(m);
        RenderSettingsPanel panel(&m);
        panel.resize(340, 700);
        panel.show();
        QCheckBox* own = nullptr;
        for (QCheckBox* b : panel.findChildren<QCheckBox*>())
            if (b->text().startsWith("The volume's own colours")) own = b;
        QVERIFY(own);
        QVERIFY(!own->isVisible());  // the demo is a scalar volume
        auto colour = std::make_shared<halo::Volume>(glm::ivec3(4, 3, 2), halo::VoxelType::UInt8);
        std::vector<std::uint8_t> rgb(3 * colour->voxelCount());
        for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = std::uint8_t((i * 37) % 256);
        colour->setColors(rgb);
        colour->deriveScalarFromColor(halo::ColorScalar::Luminance);
        m.setDocument(halo::defaultScene(*colour), colour);
        QVERIFY(own->isVisible() && own->isChecked());
        QComboBox* channel = nullptr;
        for (QComboBox* c : panel.findChildren<QComboBox*>())
            if (c->itemText(0) == "Luminance") channel = c;
        QVERIFY(channel && channel->isVisible());
        channel->setCurrentIndex(1);
        emit channel->activated(1);
        QCOMPARE(m.scene().volume.colorScalar, halo::ColorScalar::Red);
        QCOMPARE(m.volume()->value(1, 0, 0), double(rgb[3]));  // red of voxel 1
        own->click();
        QVERIFY(!m.scene().render.volumeColors);
        QCOMPARE(m.undoStack()->count(), 2);
        m.undoStack()->undo();
        m.undoStack()->undo();
        QCOMPARE(m.scene().volume.colorScalar, halo::ColorScalar::Luminance);
        QCOMPARE(m.volume()->value(1, 0, 0), double(std::lround(0.2126 * rgb[3] + 0.7152 * rgb[4] + 0.0722 * rgb[5])));
        QCOMPARE(channel->currentIndex(), 0);
    }

    // The Depth fade dock: on, a drag of the near depth past the far one pushes the far one along
    // (one undo step a drag), the colour fields only for emissive halos.
    void depthFadePanelEditsTheFade() {
        SceneModel m;
        setUp(m);
        DepthFadePanel panel(&m);
        panel.resize(320, 300);
        panel.show();
        const halo::Scene s0 = m.scene();
        auto* on = panel.findChild<QCheckBox*>("depthFadeEnabled");
        auto* nearField = panel.findChild<DragField*>("depthFadeNear");
        auto* farField = panel.findChild<DragField*>("depthFadeFar");
        QVERIFY(on && nearField && farField);
        QVERIFY(!nearField->isEnabled());
        on->click();
        QVERIFY(m.scene().halos[0].depthFade.enabled);
        QVERIFY(nearField->isEnabled());
        const QPointF c(nearField->width() / 2.0, nearField->height() / 2.0);
        drag(nearField, c, c + QPointF(300, 0), {}, 10);  // 0.5 % a pixel: 25 % -> 100 %
        const halo::DepthFade& d = m.scene().halos[0].depthFade;
        QVERIFY(d.nearDepth > 0.9);
        QCOMPARE(d.farDepth, d.nearDepth);  // pushed along
        QCOMPARE(farField->value(), 100 * d.farDepth);
        QCOMPARE(m.undoStack()->count(), 2);
        checkUndoRedo(m, 2, s0, m.scene());
        // The fade survives a save and a load.
        const halo::Scene back = halo::sceneFromJson(halo::sceneToJson(m.scene()), "mem");
        QVERIFY(back.halos[0].depthFade == m.scene().halos[0].depthFade);
    }

    // The panels' fields take label, span and tooltip from the parameter table (Parameters.h),
    // and the add button names the real limit (it said "at most four" with 16 allowed).
    void panelsTakeTheParameterTable() {
        SceneModel m;
        setUp(m);
        HalosPanel halos(&m);
        const auto fields = halos.findChildren<DragField*>();
        const halo::Param* expected[] = {&halo::param::kSpread, &halo::param::kAlpha, &halo::param::kBeta,
                                         &halo::param::kGradientScale, &halo::param::kOpacityScale};
        QCOMPARE(fields.size(), qsizetype(std::size(expected)));
        for (int i = 0; i < fields.size(); ++i) {
            QCOMPARE(fields[i]->label(), QString::fromUtf8(expected[i]->label));
            QCOMPARE(fields[i]->minimum(), expected[i]->uiLo);
            QCOMPARE(fields[i]->maximum(), expected[i]->uiHi);
            QVERIFY(fields[i]->toolTip().startsWith(QString::fromUtf8(expected[i]->tooltip)));
        }
        bool addNamesTheLimit = false;
        for (QToolButton* b : halos.findChildren<QToolButton*>())
            if (b->text() == "Add") addNamesTheLimit = b->toolTip().contains(QString::number(halo::kMaxHalos));
        QVERIFY(addNamesTheLimit);
        RenderSettingsPanel render(&m);
        DragField* n = nullptr;
        for (DragField* f : render.findChildren<DragField*>())
            if (f->label() == QString::fromUtf8(halo::param::kSpreadingPasses.label)) n = f;
        QVERIFY(n);
        QCOMPARE(n->maximum(), halo::param::kSpreadingPasses.hi);  // 12, as a file may hold and the plan clamps
    }

    void dragFieldEditsOneStep() {
        SceneModel m;
        setUp(m);
        HalosPanel panel(&m);
        panel.resize(320, 420);
        panel.show();
        auto* spread = panel.findChildren<DragField*>().at(0);
        // The exponents' fields hold the templates' values (alpha 0.125, beta 32) unclamped.
        QCOMPARE(m.scene().halos[0].beta, 32.0);
        QCOMPARE(panel.findChildren<DragField*>().at(1)->value(), m.scene().halos[0].alpha);
        QCOMPARE(panel.findChildren<DragField*>().at(2)->value(), 32.0);
        const halo::Scene s0 = m.scene();
        const QPointF c(spread->width() / 2.0, spread->height() / 2.0);
        drag(spread, c, c + QPointF(50, 0), {}, 10);
        QVERIFY(std::fabs(m.scene().halos[0].spread - (s0.halos[0].spread + 50 * 0.002)) < 1e-6);
        QCOMPARE(m.undoStack()->count(), 1);
        checkUndoRedo(m, 1, s0, m.scene());
    }

    void haloListOperations() {
        SceneModel m;
        setUp(m);
        HalosPanel panel(&m);
        panel.show();
        const halo::Scene s0 = m.scene();
        panel.addHalo();
        QCOMPARE(int(m.scene().halos.size()), 2);
        QCOMPARE(m.currentHalo(), 1);
        panel.duplicateHalo();
        QCOMPARE(int(m.scene().halos.size()), 3);
        QCOMPARE(m.scene().halos[2].name, m.scene().halos[1].name + " copy");
        panel.moveHalo(-1);
        QCOMPARE(m.currentHalo(), 1);
        QCOMPARE(m.scene().halos[1].name, std::string("Halo 2 copy"));
        for (int i = 3; i <= halo::kMaxHalos; ++i) panel.addHalo();  // the last is refused
        QCOMPARE(int(m.scene().halos.size()), halo::kMaxHalos);
        // Rename and disable through the list.
        panel.list()->item(0)->setText("Renamed");
        panel.list()->item(0)->setCheckState(Qt::Unchecked);
        QCOMPARE(m.scene().halos[0].name, std::string("Renamed"));
        QVERIFY(!m.scene().halos[0].enabled);
        while (m.scene().halos.size() > 4) panel.removeHalo();
        panel.removeHalo();
        QCOMPARE(int(m.scene().halos.size()), 3);
        const int steps = m.undoStack()->count();
        checkUndoRedo(m, steps, s0, m.scene());
        QCOMPARE(panel.list()->count(), int(m.scene().halos.size()));
    }

    void valueInfluenceLinkAndCurve() {
        SceneModel m;
        setUp(m);
        ValueInfluencePanel panel(&m);
        panel.resize(400, 260);
        panel.show();
        const halo::Scene s0 = m.scene();
        QVERIFY(panel.editor()->isEnabled());
        click(panel.editor(), panel.editor()->toWidget(0.5, 0.3));
        QVERIFY(std::fabs(m.scene().halos[0].valueInfluence.evaluate(0.5) - 0.3) < 0.01);
        panel.linkBox()->click();
        QVERIFY(m.scene().halos[0].linkToTransferFunction);
        QVERIFY(!panel.editor()->isEnabled());
        checkUndoRedo(m, 2, s0, m.scene());
    }

    void ctWindowsAreOrdered() {
        halo::Volume v({4, 4, 4}, halo::VoxelType::Int16);
        v.setValue(0, 0, 0, -1024);
        v.setValue(1, 0, 0, 3000);
        v.updateStatistics();
        for (const QString& n : ctWindowNames()) {
            const auto r = ctWindow(n, v);
            QVERIFY(r.points().size() >= 3);
            QVERIFY(r.evaluate(v.normalized(-1000)).a < 0.01);  // air is clear
            QVERIFY(r.evaluate(v.normalized(1500)).a > 0.9);    // dense bone is opaque
        }
    }
};

QTEST_MAIN(TestWidgets)
#include "test_widgets.moc"
