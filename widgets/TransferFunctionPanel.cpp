#include "TransferFunctionPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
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
      remove_(new QPushButton(tr("Delete point"), this)), windows_(new QComboBox(this)) {
    editor_->setObjectName("transferFunctionEditor");
    editor_->setCaption(tr("data value → opacity"));
    editor_->setToolTip(tr("Click to add a point, drag to move, right-click or Delete to remove, "
                           "double-click for its colour"));
    windows_->addItem(tr("CT window…"));
    for (const QString& n : ctWindowNames()) windows_->addItem(n, n);
    windows_->addItem(tr("Default"), QString("Default"));

    auto* row = new QHBoxLayout;
    row->addWidget(log_);
    row->addStretch();
    row->addWidget(color_);
    row->addWidget(remove_);
    row->addWidget(windows_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(editor_, 1);
    lay->addLayout(row);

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
    connect(windows_, &QComboBox::activated, this, [this](int i) {
        const QString name = windows_->itemData(i).toString();
        windows_->setCurrentIndex(0);
        if (name.isEmpty() || !model_->volume()) return;
        const halo::ColorRamp r = ctWindow(name, *model_->volume());
        model_->edit(tr("Transfer function: %1").arg(name), [&](halo::Scene& s) { s.transferFunction = r; });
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
    if (ok) color_->setColor(toQColor({glm::dvec3(pts[std::size_t(i)].rgba), 1.0}));
}

} // namespace studio
