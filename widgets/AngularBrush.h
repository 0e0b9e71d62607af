#pragma once
// Brushing ranges of directions for the directional influence h_d on a radial layout. Angles are
// those of halo::AngularFunction: 0 at the image's up direction, increasing clockwise (towards
// +x). Drag on empty space to brush a new range; drag a range's centre dot to turn it, its edge
// dots to widen it, Shift on an edge dot to soften it; the wheel over a range softens it;
// right-click removes it. The filled polar curve is the resulting h_d.
#include <QWidget>

#include "halo/Curves.h"

namespace studio {

class AngularBrush : public QWidget {
    Q_OBJECT
public:
    explicit AngularBrush(QWidget* parent = nullptr);

    const halo::AngularFunction& function() const { return fn_; }
    void setFunction(const halo::AngularFunction& f);
    int selected() const { return selected_; }
    void setSelected(int index);

    /// Widget position of an angle (degrees) at a fraction of the radius (for tests).
    QPointF pointAt(double angleDeg, double radiusFraction) const;
    /// Angle (degrees, [0,360)) of a widget position.
    double angleOf(QPointF p) const;

    QSize sizeHint() const override { return {220, 220}; }
    QSize minimumSizeHint() const override { return {120, 120}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int w) const override { return w; }

signals:
    void edited(const halo::AngularFunction& f);
    void interactionStarted();
    void interactionFinished();
    void selectionChanged(int index);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;

private:
    enum class Drag { None, New, Centre, Edge, Softness };
    QPointF centre() const;
    double radius() const;
    int rangeAt(QPointF p) const;
    void emitEdit(halo::AngularFunction f);

    halo::AngularFunction fn_;
    int selected_ = -1;
    Drag drag_ = Drag::None;
    double pressAngle_ = 0;
    halo::AngularRange pressRange_;
};

/// Signed difference b - a wrapped into (-180, 180].
double angleDiffDeg(double a, double b);

} // namespace studio
