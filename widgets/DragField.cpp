#include "DragField.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace studio {

DragField::DragField(const QString& label, double minimum, double maximum, int decimals, QWidget* parent)
    : QWidget(parent), label_(label), min_(minimum), max_(maximum), value_(minimum),
      step_((maximum - minimum) / 400.0), decimals_(decimals) {
    setFocusPolicy(Qt::StrongFocus);
    setCursor(Qt::SizeHorCursor);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(tr("Drag sideways to change (Shift: fine); click to type"));
}

DragField* DragField::forParam(const halo::Param& p, QWidget* parent, const QString& label) {
    auto* f = new DragField(label.isEmpty() ? paramText(p.label) : label, p.uiLo, p.uiHi, p.decimals, parent);
    f->setToolTip(paramText(p.tooltip) + "\n" + f->toolTip());
    return f;
}

QString DragField::paramText(const char* text) { return QCoreApplication::translate("halo::param", text); }

void DragField::setValue(double v) {
    value_ = clampValue(v);
    update();
}

double DragField::clampValue(double v) const {
    if (!std::isfinite(v)) return value_;
    return std::clamp(v, min_, max_);
}

QString DragField::text() const {
    if (!special_.isEmpty() && value_ == min_) return special_;
    return QString::number(value_, 'f', decimals_) + suffix_;
}

QSize DragField::sizeHint() const { return {160, fontMetrics().height() + 10}; }
QSize DragField::minimumSizeHint() const { return {80, fontMetrics().height() + 8}; }

void DragField::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
    const QPalette& pal = palette();
    p.setPen(pal.color(hasFocus() ? QPalette::Highlight : QPalette::Mid));
    p.setBrush(pal.color(isEnabled() ? QPalette::Base : QPalette::Window));
    p.drawRoundedRect(r, 4, 4);
    // A bar shows where the value lies in its range.
    double f = 0;
    if (max_ > min_) {
        f = log_ && min_ > 0 ? std::log(value_ / min_) / std::log(max_ / min_) : (value_ - min_) / (max_ - min_);
    }
    QColor bar = pal.color(QPalette::Highlight);
    bar.setAlpha(isEnabled() ? 70 : 30);
    p.setPen(Qt::NoPen);
    p.setBrush(bar);
    p.drawRoundedRect(QRectF(r.left(), r.top(), r.width() * std::clamp(f, 0.0, 1.0), r.height()), 4, 4);
    p.setPen(pal.color(isEnabled() ? QPalette::Text : QPalette::PlaceholderText));
    const QRectF tr = r.adjusted(6, 0, -6, 0);
    p.drawText(tr, Qt::AlignVCenter | Qt::AlignLeft, label_);
    p.drawText(tr, Qt::AlignVCenter | Qt::AlignRight, text());
}

void DragField::commit(double v) {
    v = clampValue(v);
    if (v == value_) return;
    value_ = v;
    update();
    emit valueEdited(value_);
}

void DragField::mousePressEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return;
    pressed_ = true;
    dragged_ = false;
    pressX_ = int(e->position().x());
    pressValue_ = value_;
}

void DragField::mouseMoveEvent(QMouseEvent* e) {
    if (!pressed_) return;
    const int dx = int(e->position().x()) - pressX_;
    if (!dragged_ && std::abs(dx) < 3) return;
    if (!dragged_) {
        dragged_ = true;
        emit interactionStarted();
    }
    const double fine = e->modifiers() & Qt::ShiftModifier ? 0.1 : 1.0;
    double v;
    if (log_) {
        const double base = pressValue_ > 0 ? pressValue_ : std::max(min_, 1e-3);
        v = base * std::exp(dx * 0.01 * fine);
    } else {
        v = pressValue_ + dx * step_ * fine;
    }
    const double q = std::pow(10.0, decimals_);
    commit(std::round(v * q) / q);
}

void DragField::mouseReleaseEvent(QMouseEvent* e) {
    if (!pressed_ || e->button() != Qt::LeftButton) return;
    pressed_ = false;
    if (dragged_) emit interactionFinished();
    else startTyping();
}

void DragField::wheelEvent(QWheelEvent* e) {
    const int steps = e->angleDelta().y() / 120;
    if (steps == 0) return;
    commit(log_ ? value_ * std::pow(1.1, steps) : value_ + steps * step_ * 10);
    e->accept();
}

void DragField::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Up || e->key() == Qt::Key_Right) commit(log_ ? value_ * 1.1 : value_ + step_ * 10);
    else if (e->key() == Qt::Key_Down || e->key() == Qt::Key_Left) commit(log_ ? value_ / 1.1 : value_ - step_ * 10);
    else if (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter) startTyping();
    else QWidget::keyPressEvent(e);
}

void DragField::startTyping() {
    if (!editor_) {
        editor_ = new QLineEdit(this);
        editor_->setAlignment(Qt::AlignRight);
        connect(editor_, &QLineEdit::editingFinished, this, [this] {
            if (!editor_->isVisible()) return;
            bool ok = false;
            const double v = editor_->text().toDouble(&ok);
            editor_->hide();
            setFocus();
            if (ok) commit(v);
        });
    }
    editor_->setGeometry(rect());
    editor_->setText(QString::number(value_, 'f', decimals_));
    editor_->selectAll();
    editor_->show();
    editor_->setFocus();
}

} // namespace studio
