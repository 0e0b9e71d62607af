#pragma once
// Dock content: the quality by name (Draft, Final: halo/QualityPresets.h), sampling (and seed
// samples per slice), the shared halo settings M and N, the gradient smoothing, shading,
// projection, background.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QFormLayout;

namespace studio {

class ColorButton;
class DragField;
class SceneModel;

class RenderSettingsPanel : public QWidget {
    Q_OBJECT
public:
    explicit RenderSettingsPanel(SceneModel* model, QWidget* parent = nullptr);

private:
    void refresh();
    void setUpQuality();  // the Quality combo's items and what choosing one does
    double autoSigma() const;  // what "auto" smoothing is for the document's volume (mm)

    SceneModel* model_;
    DragField *sample_, *m_, *generations_, *n_, *reference_, *substeps_, *surface_, *ambient_, *diffuse_, *specular_;
    QCheckBox *shading_, *transparent_;
    QComboBox* projection_;
    ColorButton* background_;
    QCheckBox *profileFilter_, *seedCrossings_, *autoSmoothing_;
    DragField* smoothing_;
    QCheckBox* volumeColors_;  // colour volumes: their own colours (rows shown only for them)
    QComboBox* colorScalar_;   // colour volumes: what opacity and halo seeds read
    QComboBox* reconstruction_;  // halo::Reconstruction, in its order
    QComboBox* quality_;  // "Custom", then halo::qualityPresets() in their order
    QFormLayout* form_;
};

} // namespace studio
