#include "TransferFunctionPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ColorButton.h"
#include "PanelUtil.h"
#include "Presets.h"
#include "RampEditor.h"
#include "SceneModel.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

namespace studio {

TransferFunctionPanel::TransferFunctionPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), editor_(new RampEditor(RampEditor::Mode::Color, this)),
      log_(new QCheckBox(tr("Log histogram"), this)), color_(new ColorButton(tr("Colour"), this)),
      remove_(new QPushButton(tr("Delete point"), this)), windows_(new QComboBox(this)),
      value_(new QDoubleSpinBox(this)), opacity_(new QDoubleSpinBox(this)) {
    editor_->setObjectName("transferFunctionEditor");
    editor_->setCaption(tr("data value → opacity"));
    editor_->setToolTip(tr("Click to add a point, drag to move, right-click or Delete to remove, "
                           "double-click for its colour"));
    windows_->addItem(tr("CT window…"));
    for (const QString& n : ctWindowNames()) windows_->addItem(n, n);
    windows_->addItem(tr("Default"), QString("Default"));

    // Typing a point in: the value in the axis's units (HU on a CT) and the opacity. Applied when
    // the number is entered or stepped, not at every key, so a half-typed number moves nothing.
    value_->setObjectName("TransferFunctionPointValue");
    value_->setToolTip(tr("The selected point's data value"));
    value_->setKeyboardTracking(false);
    opacity_->setObjectName("TransferFunctionPointOpacity");
    opacity_->setToolTip(tr("The selected point's opacity"));
    opacity_->setRange(0, 1);
    opacity_->setDecimals(3);
    opacity_->setSingleStep(0.01);
    opacity_->setKeyboardTracking(false);

    // Two short rows rather than one long one: the dock's minimum width is the view's loss.
    auto* row = new QHBoxLayout;
    row->addWidget(log_);
    row->addStretch();
    row->addWidget(windows_);
    auto* point = new QHBoxLayout;
    point->addWidget(new QLabel(tr("Point"), this));
    point->addWidget(value_);
    point->addWidget(opacity_);
    point->addWidget(color_);
    point->addWidget(remove_);
    point->addStretch();
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(editor_, 1);
    lay->addLayout(row);
    lay->addLayout(point);

    bindInteraction(editor_, model_);
    connect(editor_, &RampEditor::edited, this, [this](const halo::ColorRamp& r) {
        model_->edit(tr("Edit transfer function"), [&](halo::Scene& s) { s.transferFunction = r; },
                     kKeyTransferFunction);
    });
    connect(editor_, &RampEditor::selectionChanged, this, &TransferFunctionPanel::updateSelection);
    connect(log_, &QCheckBox::toggled, editor_, &RampEditor::setLogScale);
    connect(color_, &ColorButton::colorPicked, this,
            [this](const QColor& c) { editor_->setSelectedColor(glm::dvec3(fromQColor(c))); });
    connect(remove_, &QPushButton::clicked, editor_, &RampEditor::removeSelected);
    connect(value_, &QDoubleSpinBox::valueChanged, this, &TransferFunctionPanel::applyTypedPoint);
    connect(opacity_, &QDoubleSpinBox::valueChanged, this, &TransferFunctionPanel::applyTypedPoint);
    connect(windows_, &QComboBox::activated, this, [this](int i) {
        const QString name = windows_->itemData(i).toString();
        windows_->setCurrentIndex(0);
        if (name.isEmpty() || !model_->volume()) return;
        const halo::ColorRamp r = ctWindow(name, *model_->volume());
        model_->edit(tr("Transfer function: %1").arg(name), [&](halo::Scene& s) {
            s.transferFunction = r;
            s.transferFunctionImport = {};  // one of ours now, not the import a template keeps
        });
    });
    connect(model_, &SceneModel::sceneChanged, this, &TransferFunctionPanel::refresh);
    connect(model_, &SceneModel::volumeChanged, this, &TransferFunctionPanel::refreshHistogram);
    refreshHistogram();
    refresh();
}

void TransferFunctionPanel::refresh() {
    editor_->setRamp(model_->scene().transferFunction);
    updateSelection();
}

void TransferFunctionPanel::refreshHistogram() {
    const auto& v = model_->volume();
    editor_->setHistogram(v ? v->histogram() : std::vector<std::uint64_t>{});
    // The axis in the scan's units: HU for a CT that holds them (the rescale applied), else the
    // stored values.
    const bool hu = v && halo::holdsHounsfieldUnits(*v);
    if (v) editor_->setAxis(v->minValue(), v->maxValue(), hu ? QStringLiteral("HU") : QString());
    else editor_->clearAxis();
    editor_->setCaption(hu ? tr("HU → opacity") : tr("data value → opacity"));
    updateSelection();  // whether the volume has colours of its own
}

void TransferFunctionPanel::updateSelection() {
    const int i = editor_->selected();
    const auto& pts = editor_->ramp().points();
    const bool ok = i >= 0 && i < int(pts.size());
    // A colour volume showing its own colours takes only the opacity from here.
    const bool ownColours = model_->volume() && model_->volume()->hasColor() && model_->scene().render.volumeColors;
    color_->setEnabled(ok && !ownColours);
    color_->setToolTip(ownColours ? tr("The volume shows its own colours; the transfer function gives its opacity "
                                       "(Render settings: The volume's own colours)")
                                  : QString());
    remove_->setEnabled(ok);
    value_->setEnabled(ok);
    opacity_->setEnabled(ok);
    if (ok) color_->setColor(toQColor({glm::dvec3(pts[std::size_t(i)].rgba), 1.0}));

    // The value box in the axis's units over its range; without an axis, the curve's [0,1].
    const QSignalBlocker bv(value_), bo(opacity_);
    const bool axis = editor_->hasAxis() && editor_->axisHigh() > editor_->axisLow();
    const double lo = axis ? editor_->axisLow() : 0.0, hi = axis ? editor_->axisHigh() : 1.0;
    const double span = hi - lo;
    value_->setDecimals(span >= 1000 ? 0 : span >= 10 ? 1 : 3);
    value_->setRange(lo, hi);
    value_->setSingleStep(span >= 1000 ? 1.0 : span / 1000.0);
    value_->setSuffix(axis && !editor_->axisUnit().isEmpty() ? " " + editor_->axisUnit() : QString());
    if (ok) {
        value_->setValue(lo + pts[std::size_t(i)].pos * span);
        opacity_->setValue(pts[std::size_t(i)].rgba.a);
    }
}

void TransferFunctionPanel::applyTypedPoint() {
    const bool axis = editor_->hasAxis() && editor_->axisHigh() > editor_->axisLow();
    const double lo = axis ? editor_->axisLow() : 0.0, hi = axis ? editor_->axisHigh() : 1.0;
    editor_->setSelectedPoint((value_->value() - lo) / (hi - lo), opacity_->value());
    updateSelection();  // shows where the point went (clamped between its neighbours)
}

} // namespace studio
