#pragma once
// Dock content: the value transfer function over the volume's histogram.
#include <QWidget>

class QCheckBox;
class QComboBox;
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

    SceneModel* model_;
    RampEditor* editor_;
    QCheckBox* log_;
    ColorButton* color_;
    QPushButton* remove_;
    QComboBox* windows_;
};

} // namespace studio
