#pragma once
// Draws the current halo's focus region (point, radius, transition) over the view. A plain child
// widget rather than painting inside paintGL, so the renderer's GL state never meets QPainter's.
#include <QWidget>

namespace studio {

class SceneModel;

class FocusOverlay : public QWidget {
    Q_OBJECT
public:
    FocusOverlay(SceneModel* model, QWidget* parent);

protected:
    void paintEvent(QPaintEvent*) override;

private:
    SceneModel* model_;
};

} // namespace studio
