#include "DirectionPanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "AngularBrush.h"
#include "DragField.h"
#include "PanelUtil.h"

namespace studio {

DirectionPanel::DirectionPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), title_(new QLabel(this)), brush_(new AngularBrush(this)),
      clear_(new QPushButton(tr("All directions"), this)),
      centre_(DragField::forParam(halo::param::kDirectionCenter, this)),
      width_(DragField::forParam(halo::param::kDirectionWidth, this)),
      soft_(DragField::forParam(halo::param::kDirectionSoftness, this)) {
    brush_->setObjectName("directionBrush");
    brush_->setToolTip(tr("Drag to brush a range of directions; drag the dots to turn and widen it "
                          "(Shift: soften); right-click removes"));
    for (DragField* f : {centre_, width_, soft_}) {
        f->setSuffix("°");
        f->setStep(0.5);
    }
    clear_->setToolTip(tr("Remove every range: halos in all directions"));
    auto* fields = new QHBoxLayout;
    fields->addWidget(centre_);
    fields->addWidget(width_);
    fields->addWidget(soft_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    setUpHaloTitle(title_);
    lay->addWidget(title_);
    lay->addWidget(brush_, 1);
    lay->addLayout(fields);
    lay->addWidget(clear_);

    bindInteraction(brush_, model_);
    connect(brush_, &AngularBrush::edited, this, [this](const halo::AngularFunction& f) {
        model_->editCurrentHalo(tr("Brush directions"), [&](halo::HaloParams& h) { h.directionalInfluence = f; },
                                kKeyDirection);
    });
    connect(brush_, &AngularBrush::selectionChanged, this, &DirectionPanel::updateFields);
    connect(clear_, &QPushButton::clicked, this, [this] {
        model_->editCurrentHalo(tr("All directions"), [](halo::HaloParams& h) { h.directionalInfluence.ranges.clear(); });
    });
    auto bindField = [this](DragField* f, double halo::AngularRange::*member) {
        bindInteraction(f, model_);
        connect(f, &DragField::valueEdited, this, [this, member](double v) {
            const int i = brush_->selected();
            model_->editCurrentHalo(tr("Edit direction range"), [&](halo::HaloParams& h) {
                if (i >= 0 && i < int(h.directionalInfluence.ranges.size()))
                    h.directionalInfluence.ranges[std::size_t(i)].*member = v;
            }, kKeyDirection);
        });
    };
    bindField(centre_, &halo::AngularRange::centerDeg);
    bindField(width_, &halo::AngularRange::widthDeg);
    bindField(soft_, &halo::AngularRange::softnessDeg);
    connect(model_, &SceneModel::sceneChanged, this, &DirectionPanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &DirectionPanel::refresh);
    refresh();
}

void DirectionPanel::refresh() {
    const halo::HaloParams* h = model_->currentHaloParams();
    title_->setText(h ? tr("Halo: %1 — h_d over the image-plane direction of the normal")
                            .arg(QString::fromStdString(h->name))
                      : tr("No halo"));
    brush_->setEnabled(h);
    clear_->setEnabled(h);
    brush_->setFunction(h ? h->directionalInfluence : halo::AngularFunction{});
    if (brush_->selected() < 0 && !brush_->function().ranges.empty()) brush_->setSelected(0);
    updateFields();
}

void DirectionPanel::updateFields() {
    const int i = brush_->selected();
    const auto& ranges = brush_->function().ranges;
    const bool ok = i >= 0 && i < int(ranges.size());
    for (DragField* f : {centre_, width_, soft_}) f->setEnabled(ok);
    if (!ok) return;
    centre_->setValue(ranges[std::size_t(i)].centerDeg);
    width_->setValue(ranges[std::size_t(i)].widthDeg);
    soft_->setValue(ranges[std::size_t(i)].softnessDeg);
}

} // namespace studio
