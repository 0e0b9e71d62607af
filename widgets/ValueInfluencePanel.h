#pragma once
// Dock content: the current halo's value influence h_v, or "linked to the transfer function".
#include <QWidget>

class QCheckBox;
class QLabel;

namespace studio {

class RampEditor;
class SceneModel;

class ValueInfluencePanel : public QWidget {
    Q_OBJECT
public:
    explicit ValueInfluencePanel(SceneModel* model, QWidget* parent = nullptr);
    RampEditor* editor() const { return editor_; }
    QCheckBox* linkBox() const { return link_; }

private:
    void refresh();

    SceneModel* model_;
    QLabel* title_;
    QCheckBox* link_;
    RampEditor* editor_;
};

} // namespace studio
