#include "RenderSettingsPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>

#include <cmath>

#include "halo/QualityPresets.h"

#include "ColorButton.h"
#include "DragField.h"
#include "PanelUtil.h"

namespace studio {

using namespace halo::param;

namespace {
// A check box for a true/false parameter of the table: its label and tooltip.
QCheckBox* paramCheckBox(const halo::Param& p, QWidget* parent) {
    auto* b = new QCheckBox(DragField::paramText(p.label), parent);
    b->setToolTip(DragField::paramText(p.tooltip));
    return b;
}
} // namespace

RenderSettingsPanel::RenderSettingsPanel(SceneModel* model, QWidget* parent)
    : QWidget(parent), model_(model), sample_(DragField::forParam(kSampleDistance, this)),
      m_(DragField::forParam(kSlicesPerGeneration, this)), generations_(DragField::forParam(kGenerations, this)),
      n_(DragField::forParam(kSpreadingPasses, this)),
      reference_(DragField::forParam(kReferenceSize, this)), substeps_(DragField::forParam(kSeedSubsteps, this)),
      surface_(DragField::forParam(kSurfaceSubsamples, this)), ambient_(DragField::forParam(kAmbient, this)),
      diffuse_(DragField::forParam(kDiffuse, this)), specular_(DragField::forParam(kSpecular, this)),
      shading_(paramCheckBox(kShading, this)), transparent_(paramCheckBox(kTransparentBackground, this)),
      projection_(new QComboBox(this)), background_(new ColorButton(tr("Background"), this)),
      profileFilter_(paramCheckBox(kProfileFilter, this)), seedCrossings_(paramCheckBox(kSeedCrossings, this)),
      autoSmoothing_(new QCheckBox(tr("Smoothed gradients from the voxel spacing"), this)),
      smoothing_(DragField::forParam(kGradientSmoothing, this)), volumeColors_(paramCheckBox(kVolumeColors, this)),
      colorScalar_(new QComboBox(this)), reconstruction_(new QComboBox(this)), quality_(new QComboBox(this)) {
    setUpQuality();
    // In the order of halo::Reconstruction.
    reconstruction_->addItem(tr("Auto (smooth for exports)"));
    reconstruction_->addItem(tr("Linear"));
    reconstruction_->addItem(tr("Cubic along the slices"));
    reconstruction_->addItem(tr("Smooth (B-spline)"));
    reconstruction_->setToolTip(DragField::paramText(kReconstruction.tooltip));
    colorScalar_->setToolTip(tr("What the transfer function's opacity and the halos' seeds read of a colour volume"));
    for (const QString& n : {tr("Luminance"), tr("Red"), tr("Green"), tr("Blue")}) colorScalar_->addItem(n);
    autoSmoothing_->setToolTip(tr("Shade and seed halos with the gradients of the values smoothed by a small Gaussian, "
                                  "chosen from the voxel spacing, so the terraces of thick slices show no lines"));
    smoothing_->setStep(0.01);
    sample_->setLogarithmic(true);
    m_->setStep(0.1);
    n_->setStep(0.05);
    substeps_->setStep(0.05);
    surface_->setStep(0.05);
    reference_->setStep(4);
    projection_->addItem(tr("Orthographic"));
    projection_->addItem(tr("Perspective"));
    auto* form = new QFormLayout(this);
    form_ = form;
    form->setContentsMargins(4, 4, 4, 4);
    form->addRow(tr("Quality"), quality_);
    form->addRow(volumeColors_);
    form->addRow(tr("Opacity from"), colorScalar_);
    form->addRow(sample_);
    form->addRow(generations_);
    form->addRow(m_);
    form->addRow(n_);
    form->addRow(reference_);
    form->addRow(substeps_);
    form->addRow(surface_);
    form->addRow(seedCrossings_);
    form->addRow(profileFilter_);
    form->addRow(DragField::paramText(kReconstruction.label), reconstruction_);
    form->addRow(autoSmoothing_);
    form->addRow(smoothing_);
    form->addRow(shading_);
    form->addRow(ambient_);
    form->addRow(diffuse_);
    form->addRow(specular_);
    form->addRow(tr("Projection"), projection_);
    form->addRow(background_);
    form->addRow(transparent_);

    auto bind = [this](DragField* f, const QString& text, const std::function<void(halo::Scene&, double)>& set) {
        bindInteraction(f, model_);
        connect(f, &DragField::valueEdited, this,
                [this, text, set](double v) { model_->edit(text, [&](halo::Scene& s) { set(s, v); }, kKeyRender); });
    };
    bind(sample_, tr("Sample distance"), [](halo::Scene& s, double v) { s.render.sampleDistance = v; });
    bind(generations_, tr("Generations over the depth"), [](halo::Scene& s, double v) { s.haloSettings.generations = int(std::lround(v)); });
    // M set by hand is the explicit alternative: the cadence leaves the depth (generations 0).
    bind(m_, tr("Slices per generation"), [](halo::Scene& s, double v) {
        s.haloSettings.slicesPerGeneration = int(std::lround(v));
        s.haloSettings.generations = 0;
    });
    bind(n_, tr("Spreading passes"), [](halo::Scene& s, double v) { s.haloSettings.spreadingPasses = int(std::lround(v)); });
    bind(reference_, tr("Halo widths set at"), [](halo::Scene& s, double v) { s.haloSettings.referenceSize = int(std::lround(v)); });
    bind(substeps_, tr("Seed samples per slice"), [](halo::Scene& s, double v) { s.render.seedSubsteps = int(std::lround(v)); });
    bind(surface_, tr("Surface sub-samples"), [](halo::Scene& s, double v) { s.render.surfaceSubsamples = int(std::lround(v)); });
    bind(smoothing_, tr("Gradient smoothing"), [](halo::Scene& s, double v) { s.render.gradientSmoothing = v; });
    connect(autoSmoothing_, &QCheckBox::clicked, this, [this](bool on) {
        // Unticked, the sigma starts at what "auto" was for this volume.
        const double v = on ? halo::kAutoGradientSmoothing : autoSigma();
        model_->edit(tr("Automatic gradient smoothing"), [&](halo::Scene& s) { s.render.gradientSmoothing = v; });
    });
    bind(ambient_, tr("Ambient light"), [](halo::Scene& s, double v) { s.render.lighting.ambient = v; });
    bind(diffuse_, tr("Diffuse light"), [](halo::Scene& s, double v) { s.render.lighting.diffuse = v; });
    bind(specular_, tr("Specular light"), [](halo::Scene& s, double v) { s.render.lighting.specular = v; });
    connect(shading_, &QCheckBox::clicked, this,
            [this](bool on) { model_->edit(tr("Shading"), [&](halo::Scene& s) { s.render.shading = on; }); });
    connect(seedCrossings_, &QCheckBox::clicked, this, [this](bool on) {
        model_->edit(tr("Seeds at contour crossings"), [&](halo::Scene& s) { s.render.seedCrossings = on; });
    });
    connect(profileFilter_, &QCheckBox::clicked, this, [this](bool on) {
        model_->edit(tr("Anti-aliased halo profiles"), [&](halo::Scene& s) { s.render.profileFilter = on; });
    });
    connect(volumeColors_, &QCheckBox::clicked, this, [this](bool on) {
        model_->edit(tr("The volume's own colours"), [&](halo::Scene& s) { s.render.volumeColors = on; });
    });
    connect(colorScalar_, &QComboBox::activated, this, [this](int i) {
        model_->edit(tr("Opacity from %1").arg(colorScalar_->itemText(i)),
                     [&](halo::Scene& s) { s.volume.colorScalar = halo::ColorScalar(i); });
    });
    connect(reconstruction_, &QComboBox::activated, this, [this](int i) {
        model_->edit(tr("Reconstruction: %1").arg(reconstruction_->itemText(i)),
                     [&](halo::Scene& s) { s.render.reconstruction = halo::Reconstruction(i); });
    });
    connect(transparent_, &QCheckBox::clicked, this, [this](bool on) {
        model_->edit(tr("Transparent background"), [&](halo::Scene& s) { s.render.transparentBackground = on; });
    });
    connect(projection_, &QComboBox::activated, this, [this](int i) {
        model_->edit(tr("Projection"), [&](halo::Scene& s) {
            s.camera.projection = i == 0 ? halo::Projection::Orthographic : halo::Projection::Perspective;
        });
    });
    connect(background_, &ColorButton::colorPicked, this, [this](const QColor& c) {
        model_->edit(tr("Background colour"), [&](halo::Scene& s) { s.render.background = {glm::dvec3(fromQColor(c)), 1.0}; });
    });
    connect(model_, &SceneModel::sceneChanged, this, &RenderSettingsPanel::refresh);
    connect(model_, &SceneModel::volumeChanged, this, &RenderSettingsPanel::refresh);
    refresh();
}

void RenderSettingsPanel::setUpQuality() {
    // "Custom" stands for any other mix of the fields a quality sets; it is shown, not chosen.
    quality_->addItem(tr("Custom"));
    for (const halo::QualityPreset& q : halo::qualityPresets()) {
        quality_->addItem(tr(q.label));
        quality_->setItemData(quality_->count() - 1, tr(q.tooltip), Qt::ToolTipRole);
    }
    quality_->setToolTip(tr("Draft and Final set the sample distance, M, the halo field's resolution, the "
                            "reconstruction and the sub-samples to the values halo-bench recommends "
                            "(bench/README.md); the template's N and the halos stay"));
    connect(quality_, &QComboBox::activated, this, [this](int i) {
        const auto presets = halo::qualityPresets();
        if (i < 1 || i > int(presets.size())) {  // Custom: nothing to set
            refresh();
            return;
        }
        const halo::QualityPreset& q = presets[std::size_t(i - 1)];
        model_->edit(tr("Quality: %1").arg(tr(q.label)), [&](halo::Scene& s) { halo::applyQuality(s, q); });
    });
}

double RenderSettingsPanel::autoSigma() const {
    return model_->volume() ? halo::autoGradientSmoothing(*model_->volume()) : 1.0;
}

void RenderSettingsPanel::refresh() {
    const halo::Scene& s = model_->scene();
    const halo::QualityPreset* q = halo::matchingQuality(s);
    quality_->setCurrentIndex(q ? int(q - halo::qualityPresets().data()) + 1 : 0);
    sample_->setValue(s.render.sampleDistance);
    m_->setValue(s.haloSettings.slicesPerGeneration);
    generations_->setValue(s.haloSettings.generations);
    n_->setValue(s.haloSettings.spreadingPasses);
    reference_->setValue(s.haloSettings.referenceSize);
    substeps_->setValue(s.render.seedSubsteps);
    surface_->setValue(s.render.surfaceSubsamples);
    ambient_->setValue(s.render.lighting.ambient);
    diffuse_->setValue(s.render.lighting.diffuse);
    specular_->setValue(s.render.lighting.specular);
    shading_->setChecked(s.render.shading);
    profileFilter_->setChecked(s.render.profileFilter);
    seedCrossings_->setChecked(s.render.seedCrossings);
    const bool colour = model_->volume() && model_->volume()->hasColor();
    form_->setRowVisible(volumeColors_, colour);
    form_->setRowVisible(colorScalar_, colour);
    volumeColors_->setChecked(s.render.volumeColors);
    colorScalar_->setCurrentIndex(int(s.volume.colorScalar));
    reconstruction_->setCurrentIndex(int(s.render.reconstruction));
    const bool autoSmooth = s.render.gradientSmoothing < 0;
    autoSmoothing_->setChecked(autoSmooth);
    smoothing_->setEnabled(!autoSmooth);
    smoothing_->setValue(autoSmooth ? autoSigma() : s.render.gradientSmoothing);
    transparent_->setChecked(s.render.transparentBackground);
    projection_->setCurrentIndex(s.camera.projection == halo::Projection::Orthographic ? 0 : 1);
    background_->setColor(toQColor(s.render.background));
}

} // namespace studio
