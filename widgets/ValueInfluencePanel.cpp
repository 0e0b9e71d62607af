#include "ValueInfluencePanel.h"

#include <QCheckBox>
#include <QLabel>
#include <QVBoxLayout>

#include "PanelUtil.h"
#include "Presets.h"
#include "RampEditor.h"

namespace studio {

ValueInfluencePanel::ValueInfluencePanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), title_(new QLabel(this)),
      link_(new QCheckBox(tr("Link to the transfer function (h_v = opacity / max opacity)"), this)),
      editor_(new RampEditor(RampEditor::Mode::Scalar, this)) {
    editor_->setObjectName("valueInfluenceEditor");
    editor_->setCaption(tr("data value → seed weight h_v"));
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    // Wrapped, so a long halo name never widens the dock (and narrows the view).
    title_->setWordWrap(true);
    title_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    lay->addWidget(title_);
    lay->addWidget(link_);
    lay->addWidget(editor_, 1);

    bindInteraction(editor_, model_);
    connect(editor_, &RampEditor::edited, this, [this](const halo::ColorRamp& r) {
        const halo::Curve c = rampToCurve(r);
        model_->editCurrentHalo(tr("Edit value influence"), [&](halo::HaloParams& h) { h.valueInfluence = c; },
                                kKeyValueInfluence);
    });
    connect(link_, &QCheckBox::clicked, this, [this](bool on) {
        model_->editCurrentHalo(on ? tr("Link value influence") : tr("Unlink value influence"),
                                [&](halo::HaloParams& h) { h.linkToTransferFunction = on; });
    });
    connect(model_, &SceneModel::sceneChanged, this, &ValueInfluencePanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &ValueInfluencePanel::refresh);
    connect(model_, &SceneModel::volumeChanged, this, [this] {
        editor_->setHistogram(model_->volume() ? model_->volume()->histogram() : std::vector<std::uint64_t>{});
    });
    if (model_->volume()) editor_->setHistogram(model_->volume()->histogram());
    refresh();
}

void ValueInfluencePanel::refresh() {
    const halo::HaloParams* h = model_->currentHaloParams();
    title_->setText(h ? tr("Halo: %1").arg(QString::fromStdString(h->name)) : tr("No halo"));
    link_->setEnabled(h);
    editor_->setEnabled(h && !h->linkToTransferFunction);
    if (!h) return;
    link_->setChecked(h->linkToTransferFunction);
    if (h->linkToTransferFunction) {
        // Show what the link means: the transfer function's opacity, normalised.
        const halo::ColorRamp& tf = model_->scene().transferFunction;
        const double m = tf.maxAlpha();
        std::vector<halo::ColorPoint> pts;
        for (auto p : tf.points()) pts.push_back({p.pos, {1, 1, 1, m > 0 ? p.rgba.a / m : 0.0}});
        editor_->setRamp(halo::ColorRamp(std::move(pts)));
    } else {
        editor_->setRamp(curveToRamp(h->valueInfluence));
    }
}

} // namespace studio
