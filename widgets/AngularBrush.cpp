#include "AngularBrush.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace studio {

namespace {
constexpr double kHandle = 8.0;  // pixels
constexpr double kInner = 0.3;   // radius fraction of h_d = 0
double wrap360(double a) {
    a = std::fmod(a, 360.0);
    return a < 0 ? a + 360.0 : a;
}
double rad(double deg) { return deg * std::numbers::pi / 180.0; }
} // namespace

double angleDiffDeg(double a, double b) {
    double d = std::fmod(b - a, 360.0);
    if (d <= -180) d += 360;
    if (d > 180) d -= 360;
    return d;
}

AngularBrush::AngularBrush(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setFocusPolicy(Qt::StrongFocus);
}

void AngularBrush::setFunction(const halo::AngularFunction& f) {
    if (f == fn_) return;
    fn_ = f;
    if (selected_ >= int(fn_.ranges.size())) setSelected(int(fn_.ranges.size()) - 1);
    update();
}

void AngularBrush::setSelected(int index) {
    if (index < -1 || index >= int(fn_.ranges.size())) index = -1;
    if (index == selected_) return;
    selected_ = index;
    update();
    emit selectionChanged(selected_);
}

QPointF AngularBrush::centre() const { return QPointF(width() / 2.0, height() / 2.0); }

double AngularBrush::radius() const { return std::max(10.0, std::min(width(), height()) / 2.0 - 12); }

QPointF AngularBrush::pointAt(double angleDeg, double f) const {
    const double a = rad(angleDeg), r = radius() * f;
    return centre() + QPointF(std::sin(a) * r, -std::cos(a) * r);
}

double AngularBrush::angleOf(QPointF p) const {
    const QPointF d = p - centre();
    return wrap360(std::atan2(d.x(), -d.y()) * 180.0 / std::numbers::pi);
}

int AngularBrush::rangeAt(QPointF p) const {
    const double a = angleOf(p);
    for (int i = 0; i < int(fn_.ranges.size()); ++i) {
        const auto& r = fn_.ranges[std::size_t(i)];
        if (std::fabs(angleDiffDeg(r.centerDeg, a)) <= r.widthDeg / 2 + r.softnessDeg) return i;
    }
    return -1;
}

void AngularBrush::emitEdit(halo::AngularFunction f) {
    fn_ = std::move(f);
    update();
    emit edited(fn_);
}

void AngularBrush::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Window));
    const QPointF c = centre();
    const double R = radius();
    p.setPen(QPen(pal.color(QPalette::Mid), 1));
    p.setBrush(pal.color(QPalette::Base));
    p.drawEllipse(c, R, R);
    p.setPen(QPen(pal.color(QPalette::Mid), 0.5, Qt::DotLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, R * kInner, R * kInner);
    for (int a = 0; a < 360; a += 45) p.drawLine(pointAt(a, kInner), pointAt(a, 1.0));
    p.setPen(pal.color(QPalette::PlaceholderText));
    p.drawText(QRectF(c.x() - 20, c.y() - R - 12, 40, 12), Qt::AlignCenter, tr("up"));

    // h_d as a polar curve between the inner circle (0) and the rim (1).
    QPainterPath path;
    for (int i = 0; i <= 360; ++i) {
        const double h = fn_.evaluate(rad(i));
        const QPointF q = pointAt(i, kInner + (1 - kInner) * std::clamp(h, 0.0, 1.0));
        if (i == 0) path.moveTo(q);
        else path.lineTo(q);
    }
    path.closeSubpath();
    QColor fill = pal.color(QPalette::Highlight);
    fill.setAlpha(90);
    p.fillPath(path, fill);
    p.setPen(QPen(pal.color(QPalette::Highlight), 1.5));
    p.drawPath(path);

    // Handles: centre dot and the two edges of each range.
    for (int i = 0; i < int(fn_.ranges.size()); ++i) {
        const auto& r = fn_.ranges[std::size_t(i)];
        const bool sel = i == selected_;
        p.setPen(QPen(sel ? pal.color(QPalette::Highlight) : pal.color(QPalette::Text), sel ? 2 : 1));
        p.setBrush(pal.color(QPalette::Base));
        p.drawEllipse(pointAt(r.centerDeg, 1.0), 5, 5);
        p.setBrush(pal.color(QPalette::Mid));
        p.drawEllipse(pointAt(r.centerDeg - r.widthDeg / 2, 1.0), 4, 4);
        p.drawEllipse(pointAt(r.centerDeg + r.widthDeg / 2, 1.0), 4, 4);
        p.setPen(QPen(pal.color(QPalette::Mid), 1, Qt::DashLine));
        p.drawLine(pointAt(r.centerDeg - r.widthDeg / 2 - r.softnessDeg, kInner),
                   pointAt(r.centerDeg - r.widthDeg / 2 - r.softnessDeg, 1.0));
        p.drawLine(pointAt(r.centerDeg + r.widthDeg / 2 + r.softnessDeg, kInner),
                   pointAt(r.centerDeg + r.widthDeg / 2 + r.softnessDeg, 1.0));
    }
    if (fn_.ranges.empty()) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        p.drawText(QRectF(c.x() - R, c.y() - 10, 2 * R, 20), Qt::AlignCenter, tr("all directions"));
    }
    if (!isEnabled()) p.fillRect(rect(), QColor(128, 128, 128, 90));
}

void AngularBrush::mousePressEvent(QMouseEvent* e) {
    const QPointF pos = e->position();
    const double a = angleOf(pos);
    if (e->button() == Qt::RightButton) {
        const int i = rangeAt(pos);
        if (i < 0) return;
        halo::AngularFunction f = fn_;
        f.ranges.erase(f.ranges.begin() + i);
        selected_ = -2;
        emitEdit(std::move(f));
        setSelected(std::min(i, int(fn_.ranges.size()) - 1));
        return;
    }
    if (e->button() != Qt::LeftButton) return;
    pressAngle_ = a;
    drag_ = Drag::None;
    auto near = [&](double angle) {
        const QPointF q = pointAt(angle, 1.0);
        return std::hypot(q.x() - pos.x(), q.y() - pos.y()) <= kHandle;
    };
    for (int i = 0; i < int(fn_.ranges.size()) && drag_ == Drag::None; ++i) {
        const auto& r = fn_.ranges[std::size_t(i)];
        if (near(r.centerDeg)) drag_ = Drag::Centre;
        else if (near(r.centerDeg - r.widthDeg / 2) || near(r.centerDeg + r.widthDeg / 2))
            drag_ = e->modifiers() & Qt::ShiftModifier ? Drag::Softness : Drag::Edge;
        if (drag_ != Drag::None) {
            setSelected(i);
            pressRange_ = r;
        }
    }
    emit interactionStarted();
    if (drag_ == Drag::None) {
        // A new range starts as a narrow wedge at the press and grows with the drag.
        halo::AngularFunction f = fn_;
        f.ranges.push_back({a, 0.0, 30.0});
        pressRange_ = f.ranges.back();
        drag_ = Drag::New;
        emitEdit(std::move(f));
        setSelected(int(fn_.ranges.size()) - 1);
    }
}

void AngularBrush::mouseMoveEvent(QMouseEvent* e) {
    if (drag_ == Drag::None || selected_ < 0) return;
    const double a = angleOf(e->position());
    halo::AngularFunction f = fn_;
    halo::AngularRange& r = f.ranges[std::size_t(selected_)];
    switch (drag_) {
    case Drag::New: {
        const double span = angleDiffDeg(pressAngle_, a);
        r.centerDeg = wrap360(pressAngle_ + span / 2);
        r.widthDeg = std::fabs(span);
        break;
    }
    case Drag::Centre:
        r.centerDeg = wrap360(pressRange_.centerDeg + angleDiffDeg(pressAngle_, a));
        break;
    case Drag::Edge:
        r.widthDeg = std::clamp(2 * std::fabs(angleDiffDeg(r.centerDeg, a)), 0.0, 360.0);
        break;
    case Drag::Softness:
        r.softnessDeg = std::clamp(std::fabs(angleDiffDeg(r.centerDeg, a)) - r.widthDeg / 2, 0.0, 180.0);
        break;
    case Drag::None:
        break;
    }
    if (f != fn_) emitEdit(std::move(f));
}

void AngularBrush::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || drag_ == Drag::None) return;
    if (drag_ == Drag::New && selected_ >= 0 && fn_.ranges[std::size_t(selected_)].widthDeg < 5) {
        // A click without a drag brushes a default-sized range.
        halo::AngularFunction f = fn_;
        f.ranges[std::size_t(selected_)].widthDeg = 60;
        emitEdit(std::move(f));
    }
    drag_ = Drag::None;
    emit interactionFinished();
}

void AngularBrush::wheelEvent(QWheelEvent* e) {
    const int i = rangeAt(e->position());
    const int steps = e->angleDelta().y() / 120;
    if (i < 0 || steps == 0) return;
    halo::AngularFunction f = fn_;
    auto& r = f.ranges[std::size_t(i)];
    r.softnessDeg = std::clamp(r.softnessDeg + 5.0 * steps, 0.0, 180.0);
    setSelected(i);
    emitEdit(std::move(f));
    e->accept();
}

} // namespace studio
