#pragma once
// Dock content: the value transfer function over the volume's histogram.
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;

namespace studio {

class ColorButton;
class RampEditor;
class SceneModel;

class TransferFunctionPanel : public QWidget {
    Q_OBJECT
public:
    explicit TransferFunctionPanel(SceneModel* model, QWidget* parent = nullptr);
    RampEditor* editor() const { return editor_; }

private:
    void refresh();
    void refreshHistogram();
    void updateSelection();
    /// The selected point's value (in the axis's units) and opacity typed in.
    void applyTypedPoint();

    SceneModel* model_;
    RampEditor* editor_;
    QCheckBox* log_;
    ColorButton* color_;
    QPushButton* remove_;
    QComboBox* windows_;
    QDoubleSpinBox* value_;
    QDoubleSpinBox* opacity_;
};

} // namespace studio
