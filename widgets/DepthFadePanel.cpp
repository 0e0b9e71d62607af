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
      near_(DragField::forParam(halo::param::kFadeNear, this)), far_(DragField::forParam(halo::param::kFadeFar, this)),
      strength_(DragField::forParam(halo::param::kFadeFarStrength, this)),
      amount_(DragField::forParam(halo::param::kFadeColorAmount, this)),
      color_(new ColorButton(tr("Far colour"), this)) {
    enabled_->setObjectName("depthFadeEnabled");
    near_->setObjectName("depthFadeNear");
    far_->setObjectName("depthFadeFar");
    strength_->setObjectName("depthFadeStrength");
    enabled_->setToolTip(tr("Halos of structures deeper in the volume (along the view) are narrower "
                            "and fainter, so near structures stand out."));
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
            model_->editCurrentHalo(tr("Edit depth fade"), [&](halo::HaloParams& h) { set(h.depthFade, v / halo::param::kFadeNear.uiScale); },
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
    near_->setValue(halo::param::kFadeNear.uiScale * d.nearDepth);  // percent
    far_->setValue(halo::param::kFadeFar.uiScale * d.farDepth);
    strength_->setValue(halo::param::kFadeFarStrength.uiScale * d.farStrength);
    amount_->setValue(halo::param::kFadeColorAmount.uiScale * d.colorAmount);
    color_->setColor(toQColor(glm::dvec4(d.farColor, 1.0)));
}

} // namespace studio
