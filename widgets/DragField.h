#pragma once
// A numeric field edited by click and drag: dragging sideways changes the value (Shift for fine
// steps), a click without dragging types a value, the arrow keys and the wheel step it.
#include <QWidget>

#include "halo/Parameters.h"

class QLineEdit;

namespace studio {

class DragField : public QWidget {
    Q_OBJECT
public:
    DragField(const QString& label, double minimum, double maximum, int decimals, QWidget* parent = nullptr);
    /// A field for a parameter of the table (halo/Parameters.h): its label (or `label`), the span
    /// it drags over, its decimals, and its tooltip before the field's own hint.
    static DragField* forParam(const halo::Param& p, QWidget* parent, const QString& label = {});
    /// A parameter's label or tooltip, translatable in the context "halo::param".
    static QString paramText(const char* text);

    double value() const { return value_; }
    double minimum() const { return min_; }
    double maximum() const { return max_; }
    const QString& label() const { return label_; }
    /// Sets the shown value without emitting anything.
    void setValue(double v);
    /// Value change per pixel of drag (linear), or per-pixel factor exponent (logarithmic).
    void setStep(double perPixel) { step_ = perPixel; }
    /// Drags multiply rather than add: for exponents and scales spanning decades.
    void setLogarithmic(bool on) { log_ = on; }
    /// Shown instead of the number when the value equals the minimum ("auto").
    void setSpecialValueText(const QString& t) { special_ = t; update(); }
    void setSuffix(const QString& s) { suffix_ = s; update(); }
    QString text() const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    /// The user changed the value (every step of a drag).
    void valueEdited(double value);
    /// Bracket a drag, so the edits between merge into one undo step.
    void interactionStarted();
    void interactionFinished();

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void keyPressEvent(QKeyEvent*) override;

private:
    void commit(double v);
    void startTyping();
    double clampValue(double v) const;

    QString label_, special_, suffix_;
    double min_, max_, value_, step_;
    int decimals_;
    bool log_ = false;
    bool pressed_ = false, dragged_ = false;
    double pressValue_ = 0;
    int pressX_ = 0;
    QLineEdit* editor_ = nullptr;
};

} // namespace studio
