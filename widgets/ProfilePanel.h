#pragma once
// Dock content: the current halo's profile (colour and opacity over halo intensity), with the
// paper's shapes as presets.
#include <QWidget>

class QLabel;

namespace studio {

class ColorButton;
class RampEditor;
class SceneModel;

class ProfilePanel : public QWidget {
    Q_OBJECT
public:
    explicit ProfilePanel(SceneModel* model, QWidget* parent = nullptr);
    RampEditor* editor() const { return editor_; }

private:
    void refresh();
    void updateSelection();

    SceneModel* model_;
    QLabel* title_;
    RampEditor* editor_;
    ColorButton *stopColor_, *inner_, *outer_;
};

} // namespace studio
