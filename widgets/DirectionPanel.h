#pragma once
// Dock content: the current halo's directional influence h_d, brushed on a radial layout.
#include <QWidget>

class QLabel;
class QPushButton;

namespace studio {

class AngularBrush;
class DragField;
class SceneModel;

class DirectionPanel : public QWidget {
    Q_OBJECT
public:
    explicit DirectionPanel(SceneModel* model, QWidget* parent = nullptr);
    AngularBrush* brush() const { return brush_; }

private:
    void refresh();
    void updateFields();

    SceneModel* model_;
    QLabel* title_;
    AngularBrush* brush_;
    QPushButton* clear_;
    DragField *centre_, *width_, *soft_;
};

} // namespace studio
