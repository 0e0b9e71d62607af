#include "DepthFadePanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

#include "ColorButton.h"
#include "DragField.h"
#include "PanelUtil.h"

namespace studio {

DepthFadePanel::DepthFadePanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), title_(new QLabel(this)),
      enabled_(new QCheckBox(tr("Fade this halo with depth"), this)),
      near_(new DragField(tr("near depth"), 0, 100, 0, this)), far_(new DragField(tr("far depth"), 0, 100, 0, this)),
      strength_(new DragField(tr("strength at far"), 0, 100, 0, this)),
      amount_(new DragField(tr("far colour amount"), 0, 100, 0, this)),
      color_(new ColorButton(tr("Far colour"), this)) {
    enabled_->setObjectName("depthFadeEnabled");
    near_->setObjectName("depthFadeNear");
    far_->setObjectName("depthFadeFar");
    strength_->setObjectName("depthFadeStrength");
    enabled_->setToolTip(tr("Halos of structures deeper in the volume (along the view) are narrower "
                            "and fainter, so near structures stand out."));
    near_->setToolTip(tr("In front of this depth (percent of the volume's depth along the view) the halo is whole."));
    far_->setToolTip(tr("Behind this depth the halo keeps only the strength at far."));
    amount_->setToolTip(tr("How far an emissive halo's colour moves towards the far colour at the far depth."));
    for (DragField* f : {near_, far_, strength_, amount_}) {
        f->setSuffix(tr(" %"));
        f->setStep(0.5);
    }
    auto* form = new QFormLayout;
    form->addRow(near_);
    form->addRow(far_);
    form->addRow(strength_);
    form->addRow(color_);
    form->addRow(amount_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    setUpHaloTitle(title_);
    lay->addWidget(title_);
    lay->addWidget(enabled_);
    lay->addLayout(form);
    lay->addStretch();

    connect(enabled_, &QCheckBox::clicked, this, [this](bool on) {
        model_->editCurrentHalo(on ? tr("Depth fade on") : tr("Depth fade off"),
                                [&](halo::HaloParams& h) { h.depthFade.enabled = on; });
    });
    // Percent in the fields, fractions in the scene; near and far keep their order (dragging one
    // past the other pushes it along).
    auto bind = [this](DragField* f, const std::function<void(halo::DepthFade&, double)>& set) {
        bindInteraction(f, model_);
        connect(f, &DragField::valueEdited, this, [this, set](double v) {
            model_->editCurrentHalo(tr("Edit depth fade"), [&](halo::HaloParams& h) { set(h.depthFade, v / 100.0); },
                                    kKeyDepthFade);
        });
    };
    bind(near_, [](halo::DepthFade& d, double v) {
        d.nearDepth = v;
        d.farDepth = std::max(d.farDepth, v);
    });
    bind(far_, [](halo::DepthFade& d, double v) {
        d.farDepth = v;
        d.nearDepth = std::min(d.nearDepth, v);
    });
    bind(strength_, [](halo::DepthFade& d, double v) { d.farStrength = v; });
    bind(amount_, [](halo::DepthFade& d, double v) { d.colorAmount = v; });
    connect(color_, &ColorButton::colorPicked, this, [this](const QColor& c) {
        model_->editCurrentHalo(tr("Far colour"), [&](halo::HaloParams& h) { h.depthFade.farColor = glm::dvec3(fromQColor(c)); });
    });
    connect(model_, &SceneModel::sceneChanged, this, &DepthFadePanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &DepthFadePanel::refresh);
    refresh();
}

void DepthFadePanel::refresh() {
    const halo::HaloParams* h = model_->currentHaloParams();
    title_->setText(h ? tr("Halo: %1").arg(QString::fromStdString(h->name)) : tr("No halo"));
    enabled_->setEnabled(h);
    if (!h) {
        for (QWidget* w : std::initializer_list<QWidget*>{near_, far_, strength_, amount_, color_}) w->setEnabled(false);
        return;
    }
    const halo::DepthFade& d = h->depthFade;
    enabled_->setChecked(d.enabled);
    for (QWidget* w : std::initializer_list<QWidget*>{near_, far_, strength_, amount_, color_}) w->setEnabled(d.enabled);
    amount_->setEnabled(d.enabled && h->type == halo::HaloType::Emissive);
    color_->setEnabled(d.enabled && h->type == halo::HaloType::Emissive);
    near_->setValue(100 * d.nearDepth);
    far_->setValue(100 * d.farDepth);
    strength_->setValue(100 * d.farStrength);
    amount_->setValue(100 * d.colorAmount);
    color_->setColor(toQColor(glm::dvec4(d.farColor, 1.0)));
}

} // namespace studio
