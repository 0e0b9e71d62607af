#pragma once
// Editor of a piecewise-linear RGBA curve over [0,1] (transfer function, halo profile) or of a
// scalar curve (value influence, kept in alpha): control points over an optional histogram.
// Click empty space to add a point, drag a point to move it (position and opacity), right-click
// or Delete to remove it, double-click to pick its colour.
#include <cstdint>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "halo/Curves.h"

class QPainter;

namespace studio {

class RampEditor : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Color, Scalar };
    explicit RampEditor(Mode mode, QWidget* parent = nullptr);

    const halo::ColorRamp& ramp() const { return ramp_; }
    /// Shows a ramp without emitting anything; keeps the selection when it still exists.
    void setRamp(const halo::ColorRamp& r);
    void setHistogram(std::vector<std::uint64_t> bins);
    void setLogScale(bool on);
    bool logScale() const { return log_; }
    /// Axis caption under the curve ("data value", "halo intensity").
    void setCaption(const QString& c) { caption_ = c; update(); }
    /// The data values the curve's [0,1] stands for (the volume's range) and their unit ("HU" for
    /// a CT, or empty): numbers along the axis, and the value under the cursor and at the
    /// selected point shown in the plot. Without it the axis is unlabelled.
    void setAxis(double lo, double hi, const QString& unit);
    void clearAxis() { axis_ = false; update(); }
    /// The axis's ends and unit, when set (numeric entry converts with them).
    bool hasAxis() const { return axis_; }
    double axisLow() const { return axisLo_; }
    double axisHigh() const { return axisHi_; }
    const QString& axisUnit() const { return unit_; }
    /// The axis's numbers as drawn (empty without an axis), and the text shown for the cursor
    /// and the selected point ("412 HU, opacity 0.31").
    QStringList axisLabels() const;
    QString readout() const;
    /// A normalised position in the axis's units, as shown ("641 HU").
    QString valueText(double pos) const;
    /// When a scalar curve is empty it means 1 everywhere; drawn as such.
    void setEmptyValue(double v) { emptyValue_ = v; update(); }

    int selected() const { return selected_; }
    void setSelected(int index);
    /// Recolours the selected point (keeps its opacity). Emits edited().
    void setSelectedColor(glm::dvec3 rgb);
    /// Moves the selected point to `pos` in [0,1] with opacity `alpha` (typed in), clamped
    /// between its neighbours as a drag is. Emits edited() when it changes.
    void setSelectedPoint(double pos, double alpha);
    void removeSelected();

    /// The curve area in widget coordinates, and conversions (for tests and painting).
    QRectF plotRect() const;
    QPointF toWidget(double pos, double value) const;

    QSize sizeHint() const override { return {320, 150}; }
    QSize minimumSizeHint() const override { return {160, 90}; }

signals:
    void edited(const halo::ColorRamp& ramp);
    void interactionStarted();
    void interactionFinished();
    void selectionChanged(int index);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;
    void keyPressEvent(QKeyEvent*) override;
    void leaveEvent(QEvent*) override;

private:
    int pointAt(QPointF p) const;
    glm::dvec2 fromWidget(QPointF p) const;
    void emitEdit(halo::ColorRamp r);
    void paintAxis(QPainter& p, const QRectF& plot) const;

    Mode mode_;
    halo::ColorRamp ramp_;
    std::vector<std::uint64_t> hist_;
    bool log_ = false;
    QString caption_;
    double emptyValue_ = 0;
    int selected_ = -1;
    int dragging_ = -1;
    bool axis_ = false;
    double axisLo_ = 0, axisHi_ = 1;
    QString unit_;
    double hover_ = -1;  // normalised position under the cursor, -1 when outside
};

} // namespace studio
