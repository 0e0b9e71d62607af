#include "FocusPanel.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "DragField.h"
#include "PanelUtil.h"

namespace studio {

FocusPanel::FocusPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), title_(new QLabel(this)),
      enabled_(new QCheckBox(tr("Focus region on for this halo"), this)),
      pick_(new QPushButton(tr("Place focus in the view"), this)),
      x_(DragField::forParam(halo::param::kFocusPoint, this, tr("x"))),
      y_(DragField::forParam(halo::param::kFocusPoint, this, tr("y"))),
      z_(DragField::forParam(halo::param::kFocusPoint, this, tr("z"))),
      radius_(DragField::forParam(halo::param::kFocusRadius, this)),
      transition_(DragField::forParam(halo::param::kFocusTransition, this)) {
    pick_->setCheckable(true);
    pick_->setObjectName("focusPickButton");
    pick_->setToolTip(tr("Click in the view to place the focus where the ray first meets a visible "
                         "structure; drag to set the radius, Shift-drag the transition. "
                         "Ctrl-click places it with any tool."));
    for (DragField* f : {x_, y_, z_, radius_, transition_}) {
        f->setSuffix(tr(" mm"));
        f->setStep(0.5);
    }
    auto* point = new QHBoxLayout;
    point->addWidget(x_);
    point->addWidget(y_);
    point->addWidget(z_);
    auto* form = new QFormLayout;
    form->addRow(DragField::paramText(halo::param::kFocusPoint.label), point);
    form->addRow(radius_);
    form->addRow(transition_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    setUpHaloTitle(title_);
    lay->addWidget(title_);
    lay->addWidget(enabled_);
    lay->addWidget(pick_);
    lay->addLayout(form);
    lay->addStretch();

    connect(pick_, &QPushButton::toggled, this, &FocusPanel::pickModeToggled);
    connect(enabled_, &QCheckBox::clicked, this, [this](bool on) {
        model_->editCurrentHalo(on ? tr("Focus on") : tr("Focus off"), [&](halo::HaloParams& h) { h.focus.enabled = on; });
    });
    auto bind = [this](DragField* f, const std::function<void(halo::FocusRegion&, double)>& set) {
        bindInteraction(f, model_);
        connect(f, &DragField::valueEdited, this, [this, set](double v) {
            model_->editCurrentHalo(tr("Edit focus"), [&](halo::HaloParams& h) { set(h.focus, v); }, kKeyFocus);
        });
    };
    bind(x_, [](halo::FocusRegion& r, double v) { r.point.x = v; });
    bind(y_, [](halo::FocusRegion& r, double v) { r.point.y = v; });
    bind(z_, [](halo::FocusRegion& r, double v) { r.point.z = v; });
    bind(radius_, [](halo::FocusRegion& r, double v) { r.radius = v; });
    bind(transition_, [](halo::FocusRegion& r, double v) { r.transition = v; });
    connect(model_, &SceneModel::sceneChanged, this, &FocusPanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &FocusPanel::refresh);
    refresh();
}

void FocusPanel::setPickMode(bool on) {
    const QSignalBlocker block(pick_);
    pick_->setChecked(on);
}

void FocusPanel::refresh() {
    const halo::HaloParams* h = model_->currentHaloParams();
    title_->setText(h ? tr("Halo: %1").arg(QString::fromStdString(h->name)) : tr("No halo"));
    for (QWidget* w : std::initializer_list<QWidget*>{enabled_, x_, y_, z_, radius_, transition_}) w->setEnabled(h);
    if (!h) return;
    enabled_->setChecked(h->focus.enabled);
    x_->setValue(h->focus.point.x);
    y_->setValue(h->focus.point.y);
    z_->setValue(h->focus.point.z);
    radius_->setValue(h->focus.radius);
    transition_->setValue(h->focus.transition);
}

} // namespace studio
