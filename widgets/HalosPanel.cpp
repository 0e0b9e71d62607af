#include "HalosPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QListWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "DragField.h"
#include "PanelUtil.h"
#include "Presets.h"

namespace studio {

namespace {
QToolButton* toolButton(const QString& text, const QString& tip, QWidget* parent) {
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    return b;
}
} // namespace

HalosPanel::HalosPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), list_(new QListWidget(this)),
      add_(toolButton(tr("Add"), tr("Add a halo (at most %1)").arg(halo::kMaxHalos), this)),
      dup_(toolButton(tr("Duplicate"), tr("Duplicate the current halo"), this)),
      remove_(toolButton(tr("Remove"), tr("Remove the current halo"), this)),
      up_(toolButton(tr("▲"), tr("Move up (earlier channel)"), this)),
      down_(toolButton(tr("▼"), tr("Move down"), this)), type_(new QComboBox(this)),
      spread_(DragField::forParam(halo::param::kSpread, this)), alpha_(DragField::forParam(halo::param::kAlpha, this)),
      beta_(DragField::forParam(halo::param::kBeta, this)),
      gradScale_(DragField::forParam(halo::param::kGradientScale, this)),
      opacity_(DragField::forParam(halo::param::kOpacityScale, this)) {
    list_->setObjectName("haloList");
    list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    list_->setMaximumHeight(110);
    type_->addItem(tr("Emissive (glow, outline)"));
    type_->addItem(tr("Occlusive (darkens behind)"));
    spread_->setStep(0.002);
    alpha_->setLogarithmic(true);
    beta_->setLogarithmic(true);  // the contour reading uses 32, the literal one 0.125
    gradScale_->setLogarithmic(true);
    gradScale_->setSpecialValueText(tr("auto"));
    opacity_->setStep(0.005);

    auto* buttons = new QHBoxLayout;
    for (auto* b : {add_, dup_, remove_, up_, down_}) buttons->addWidget(b);
    buttons->addStretch();
    auto* form = new QFormLayout;
    type_->setToolTip(DragField::paramText(halo::param::kType.tooltip));
    form->addRow(DragField::paramText(halo::param::kType.label), type_);
    form->addRow(spread_);
    form->addRow(alpha_);
    form->addRow(beta_);
    form->addRow(gradScale_);
    form->addRow(opacity_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    lay->addWidget(list_);
    lay->addLayout(buttons);
    lay->addLayout(form);
    lay->addStretch();

    connect(add_, &QToolButton::clicked, this, &HalosPanel::addHalo);
    connect(dup_, &QToolButton::clicked, this, &HalosPanel::duplicateHalo);
    connect(remove_, &QToolButton::clicked, this, &HalosPanel::removeHalo);
    connect(up_, &QToolButton::clicked, this, [this] { moveHalo(-1); });
    connect(down_, &QToolButton::clicked, this, [this] { moveHalo(1); });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!refreshing_) model_->setCurrentHalo(row);
    });
    connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (refreshing_) return;
        const int row = list_->row(item);
        const bool on = item->checkState() == Qt::Checked;
        const std::string name = item->text().toStdString();
        model_->editHalo(row, tr("Edit halo"), [&](halo::HaloParams& h) {
            h.enabled = on;
            if (!name.empty()) h.name = name;
        });
        refresh();
    });
    connect(type_, &QComboBox::activated, this, [this](int i) {
        model_->editCurrentHalo(tr("Halo type"), [&](halo::HaloParams& h) {
            h.type = i == 0 ? halo::HaloType::Emissive : halo::HaloType::Occlusive;
        });
    });
    auto bindField = [this](DragField* f, const QString& text, double halo::HaloParams::*member) {
        bindInteraction(f, model_);
        connect(f, &DragField::valueEdited, this, [this, text, member](double v) {
            model_->editCurrentHalo(text, [&](halo::HaloParams& h) { h.*member = v; }, kKeyHaloParam);
        });
    };
    bindField(spread_, tr("Halo spread"), &halo::HaloParams::spread);
    bindField(alpha_, tr("Halo α"), &halo::HaloParams::alpha);
    bindField(beta_, tr("Halo β"), &halo::HaloParams::beta);
    bindField(gradScale_, tr("Halo gradient scale"), &halo::HaloParams::gradientScale);
    bindField(opacity_, tr("Halo opacity scale"), &halo::HaloParams::opacityScale);

    connect(model_, &SceneModel::sceneChanged, this, &HalosPanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &HalosPanel::refresh);
    refresh();
}

void HalosPanel::refresh() {
    refreshing_ = true;
    const auto& halos = model_->scene().halos;
    while (list_->count() > int(halos.size())) delete list_->takeItem(list_->count() - 1);
    while (list_->count() < int(halos.size())) {
        auto* item = new QListWidgetItem(list_);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
    }
    for (int i = 0; i < int(halos.size()); ++i) {
        const auto& h = halos[std::size_t(i)];
        QListWidgetItem* item = list_->item(i);
        item->setText(QString::fromStdString(h.name));
        item->setCheckState(h.enabled ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(h.type == halo::HaloType::Emissive ? tr("emissive") : tr("occlusive"));
    }
    list_->setCurrentRow(model_->currentHalo());
    const halo::HaloParams* h = model_->currentHaloParams();
    const int n = int(halos.size());
    add_->setEnabled(n < halo::kMaxHalos);
    dup_->setEnabled(h && n < halo::kMaxHalos);
    remove_->setEnabled(h);
    up_->setEnabled(h && model_->currentHalo() > 0);
    down_->setEnabled(h && model_->currentHalo() < n - 1);
    for (QWidget* w : std::initializer_list<QWidget*>{type_, spread_, alpha_, beta_, gradScale_, opacity_})
        w->setEnabled(h);
    if (h) {
        type_->setCurrentIndex(h->type == halo::HaloType::Emissive ? 0 : 1);
        spread_->setValue(h->spread);
        alpha_->setValue(h->alpha);
        beta_->setValue(h->beta);
        gradScale_->setValue(h->gradientScale);
        opacity_->setValue(h->opacityScale);
    }
    refreshing_ = false;
}

void HalosPanel::addHalo() {
    const int n = int(model_->scene().halos.size());
    if (n >= halo::kMaxHalos) return;
    model_->edit(tr("Add halo"), [&](halo::Scene& s) { s.halos.push_back(newHalo(tr("Halo %1").arg(n + 1))); });
    model_->setCurrentHalo(n);
}

void HalosPanel::duplicateHalo() {
    const halo::HaloParams* h = model_->currentHaloParams();
    const int n = int(model_->scene().halos.size());
    if (!h || n >= halo::kMaxHalos) return;
    halo::HaloParams copy = *h;
    copy.name += " copy";
    const int at = model_->currentHalo() + 1;
    model_->edit(tr("Duplicate halo"), [&](halo::Scene& s) { s.halos.insert(s.halos.begin() + at, copy); });
    model_->setCurrentHalo(at);
}

void HalosPanel::removeHalo() {
    const int i = model_->currentHalo();
    if (i < 0) return;
    model_->edit(tr("Remove halo"), [&](halo::Scene& s) { s.halos.erase(s.halos.begin() + i); });
}

void HalosPanel::moveHalo(int delta) {
    const int i = model_->currentHalo(), j = i + delta;
    const int n = int(model_->scene().halos.size());
    if (i < 0 || j < 0 || j >= n) return;
    model_->edit(tr("Reorder halos"), [&](halo::Scene& s) { std::swap(s.halos[std::size_t(i)], s.halos[std::size_t(j)]); });
    model_->setCurrentHalo(j);
}

} // namespace studio
