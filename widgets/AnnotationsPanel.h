#pragma once
// Dock content: what the figure carries for print (halo::Annotations): a scale bar of a length in
// mm and its corner, and the patient directions at the figure's edges. Shown over the view as the
// export draws them. Every change is one undo step.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace studio {

class SceneModel;

class AnnotationsPanel : public QWidget {
    Q_OBJECT
public:
    explicit AnnotationsPanel(SceneModel* model, QWidget* parent = nullptr);

private:
    void refresh();

    SceneModel* model_;
    QCheckBox* scaleBar_;
    QDoubleSpinBox* length_;
    QComboBox* corner_;
    QCheckBox* letters_;
    QLabel* note_;
};

} // namespace studio
