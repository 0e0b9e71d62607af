#pragma once
// Dock content: the current halo's depth fade (halo::DepthFade): between a near and a far depth
// (fractions of the volume's depth along the view, 0 its front) the halo grows narrower and
// fainter down to the far strength, and an emissive halo's colour moves towards the far colour.
#include <QWidget>

class QCheckBox;
class QLabel;

namespace studio {

class ColorButton;
class DragField;
class SceneModel;

class DepthFadePanel : public QWidget {
    Q_OBJECT
public:
    explicit DepthFadePanel(SceneModel* model, QWidget* parent = nullptr);

private:
    void refresh();

    SceneModel* model_;
    QLabel* title_;
    QCheckBox* enabled_;
    DragField *near_, *far_, *strength_, *amount_;
    ColorButton* color_;
};

} // namespace studio
