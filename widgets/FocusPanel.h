#pragma once
// Dock content: the current halo's positional influence h_p (focus point, radius, transition).
// The point is placed by clicking in the view (the view's focus tool; see pickModeToggled).
#include <QWidget>

class QCheckBox;
class QLabel;
class QPushButton;

namespace studio {

class DragField;
class SceneModel;

class FocusPanel : public QWidget {
    Q_OBJECT
public:
    explicit FocusPanel(SceneModel* model, QWidget* parent = nullptr);
    QCheckBox* enabledBox() const { return enabled_; }

public slots:
    /// Shows whether the view's focus tool is active (no signal).
    void setPickMode(bool on);

signals:
    void pickModeToggled(bool on);

private:
    void refresh();

    SceneModel* model_;
    QLabel* title_;
    QCheckBox* enabled_;
    QPushButton* pick_;
    DragField *x_, *y_, *z_, *radius_, *transition_;
};

} // namespace studio
