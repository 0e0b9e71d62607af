#include "ProfilePanel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ColorButton.h"
#include "PanelUtil.h"
#include "Presets.h"
#include "RampEditor.h"

namespace studio {

ProfilePanel::ProfilePanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), title_(new QLabel(this)),
      editor_(new RampEditor(RampEditor::Mode::Color, this)), stopColor_(new ColorButton(tr("Stop colour"), this)),
      inner_(new ColorButton(tr("Inner"), this)), outer_(new ColorButton(tr("Outer"), this)) {
    editor_->setObjectName("profileEditor");
    editor_->setCaption(tr("halo intensity (rim → structure) → colour, opacity"));
    inner_->setColor(QColor(20, 20, 30));
    outer_->setColor(QColor(255, 255, 255));
    inner_->setToolTip(tr("Colour of the presets near the structure"));
    outer_->setToolTip(tr("Colour the colour-fade preset fades to at the halo's rim"));

    auto* presets = new QHBoxLayout;
    presets->addWidget(new QLabel(tr("Shape:"), this));
    const std::pair<QString, ProfileShape> shapes[] = {{tr("Colour ramp"), ProfileShape::ColorRamp},
                                                       {tr("Sharp border"), ProfileShape::SharpBorder},
                                                       {tr("Colour fade"), ProfileShape::ColorFade}};
    for (const auto& [name, shape] : shapes) {
        auto* b = new QPushButton(name, this);
        const ProfileShape sh = shape;
        const QString label = name;
        connect(b, &QPushButton::clicked, this, [this, sh, label] {
            const halo::ColorRamp r = profilePreset(sh, glm::dvec3(fromQColor(inner_->color())),
                                                    glm::dvec3(fromQColor(outer_->color())));
            model_->editCurrentHalo(tr("Profile: %1").arg(label), [&](halo::HaloParams& h) { h.profile = r; });
        });
        presets->addWidget(b);
    }
    presets->addStretch();
    auto* colours = new QHBoxLayout;
    colours->addWidget(stopColor_);
    colours->addStretch();
    colours->addWidget(inner_);
    colours->addWidget(outer_);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(4, 4, 4, 4);
    // Wrapped, so a long halo name never widens the dock (and narrows the view).
    title_->setWordWrap(true);
    title_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    lay->addWidget(title_);
    lay->addWidget(editor_, 1);
    lay->addLayout(colours);
    lay->addLayout(presets);

    bindInteraction(editor_, model_);
    connect(editor_, &RampEditor::edited, this, [this](const halo::ColorRamp& r) {
        model_->editCurrentHalo(tr("Edit halo profile"), [&](halo::HaloParams& h) { h.profile = r; }, kKeyProfile);
    });
    connect(editor_, &RampEditor::selectionChanged, this, &ProfilePanel::updateSelection);
    connect(stopColor_, &ColorButton::colorPicked, this,
            [this](const QColor& c) { editor_->setSelectedColor(glm::dvec3(fromQColor(c))); });
    connect(model_, &SceneModel::sceneChanged, this, &ProfilePanel::refresh);
    connect(model_, &SceneModel::currentHaloChanged, this, &ProfilePanel::refresh);
    refresh();
}

void ProfilePanel::refresh() {
    const halo::HaloParams* h = model_->currentHaloParams();
    title_->setText(h ? tr("Halo: %1").arg(QString::fromStdString(h->name)) : tr("No halo"));
    editor_->setEnabled(h);
    editor_->setRamp(h ? h->profile : halo::ColorRamp{});
    if (h && !h->profile.points().empty()) inner_->setColor(toQColor({glm::dvec3(h->profile.points().back().rgba), 1.0}));
    updateSelection();
}

void ProfilePanel::updateSelection() {
    const int i = editor_->selected();
    const auto& pts = editor_->ramp().points();
    const bool ok = i >= 0 && i < int(pts.size());
    stopColor_->setEnabled(ok);
    if (ok) stopColor_->setColor(toQColor({glm::dvec3(pts[std::size_t(i)].rgba), 1.0}));
}

} // namespace studio
