#include "RampEditor.h"

#include <QColorDialog>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "ColorButton.h"

namespace studio {

namespace {
constexpr double kHit = 7.0;  // pixels
constexpr int kStrip = 12;    // colour strip under the plot
}

RampEditor::RampEditor(Mode mode, QWidget* parent) : QWidget(parent), mode_(mode) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    if (mode_ == Mode::Scalar) emptyValue_ = 1.0;
}

void RampEditor::setRamp(const halo::ColorRamp& r) {
    if (r == ramp_) return;
    ramp_ = r;
    if (selected_ >= int(ramp_.points().size())) setSelected(int(ramp_.points().size()) - 1);
    update();
}

void RampEditor::setAxis(double lo, double hi, const QString& unit) {
    axis_ = true;
    axisLo_ = lo;
    axisHi_ = hi;
    unit_ = unit;
    setMouseTracking(true);  // the readout follows the cursor
    update();
}

QString RampEditor::valueText(double pos) const {
    const double v = axisLo_ + pos * (axisHi_ - axisLo_);
    // Whole numbers for ranges of scan values (HU, 0..4095); three significant digits otherwise.
    const QString n = std::abs(axisHi_ - axisLo_) >= 20 ? QString::number(std::lround(v)) : QString::number(v, 'g', 3);
    return unit_.isEmpty() ? n : n + " " + unit_;
}

QStringList RampEditor::axisLabels() const {
    QStringList l;
    if (!axis_) return l;
    for (int i = 0; i <= 4; ++i) l << valueText(i / 4.0);
    return l;
}

QString RampEditor::readout() const {
    if (!axis_) return {};
    QStringList parts;
    if (hover_ >= 0) parts << tr("%1, opacity %2").arg(valueText(hover_)).arg(ramp_.evaluate(hover_).a, 0, 'f', 2);
    if (selected_ >= 0 && selected_ < int(ramp_.points().size())) {
        const auto& cp = ramp_.points()[std::size_t(selected_)];
        parts << tr("point %1, %2").arg(valueText(cp.pos)).arg(cp.rgba.a, 0, 'f', 2);
    }
    return parts.join(QStringLiteral(" · "));
}

void RampEditor::leaveEvent(QEvent* e) {
    hover_ = -1;
    update();
    QWidget::leaveEvent(e);
}

void RampEditor::setHistogram(std::vector<std::uint64_t> bins) {
    hist_ = std::move(bins);
    update();
}

void RampEditor::setLogScale(bool on) {
    log_ = on;
    update();
}

void RampEditor::setSelected(int index) {
    if (index < -1 || index >= int(ramp_.points().size())) index = -1;
    if (index == selected_) return;
    selected_ = index;
    update();
    emit selectionChanged(selected_);
}

QRectF RampEditor::plotRect() const {
    const double bottom = mode_ == Mode::Color ? kStrip + 18 : 16;
    return QRectF(8, 6, std::max(10, width() - 16), std::max(10.0, height() - 6 - bottom));
}

QPointF RampEditor::toWidget(double pos, double value) const {
    const QRectF r = plotRect();
    return {r.left() + pos * r.width(), r.bottom() - value * r.height()};
}

glm::dvec2 RampEditor::fromWidget(QPointF p) const {
    const QRectF r = plotRect();
    return {std::clamp((p.x() - r.left()) / r.width(), 0.0, 1.0),
            std::clamp((r.bottom() - p.y()) / r.height(), 0.0, 1.0)};
}

int RampEditor::pointAt(QPointF p) const {
    int best = -1;
    double bestD = kHit;
    const auto& pts = ramp_.points();
    for (int i = 0; i < int(pts.size()); ++i) {
        const QPointF q = toWidget(pts[std::size_t(i)].pos, pts[std::size_t(i)].rgba.a);
        const double d = std::hypot(q.x() - p.x(), q.y() - p.y());
        if (d <= bestD) { bestD = d; best = i; }
    }
    return best;
}

void RampEditor::emitEdit(halo::ColorRamp r) {
    ramp_ = std::move(r);
    update();
    emit edited(ramp_);
}

void RampEditor::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF r = plotRect();
    const QPalette& pal = palette();
    p.fillRect(rect(), pal.color(QPalette::Window));
    p.fillRect(r, pal.color(QPalette::Base));
    if (mode_ == Mode::Color && hist_.empty()) {
        // A faint checkerboard, so white and translucent colours (halo profiles) stay visible.
        for (int x = 0; x < int(r.width()); x += 12)
            for (int y = 0; y < int(r.height()); y += 12)
                if (((x + y) / 12) % 2)
                    p.fillRect(QRectF(r.left() + x, r.top() + y, std::min(12.0, r.width() - x), std::min(12.0, r.height() - y)),
                               QColor(0, 0, 0, 22));
    }

    // Histogram, linear or log.
    if (!hist_.empty()) {
        std::vector<double> h(hist_.size());
        for (std::size_t i = 0; i < hist_.size(); ++i) h[i] = log_ ? std::log1p(double(hist_[i])) : double(hist_[i]);
        // Linear: scale to a high bin that is not the air/background spike, so the rest shows.
        std::vector<double> sorted = h;
        std::sort(sorted.begin(), sorted.end());
        const double top = log_ ? sorted.back() : sorted[std::size_t(double(sorted.size() - 1) * 0.98)];
        if (top > 0) {
            QPainterPath path;
            path.moveTo(r.bottomLeft());
            const double bw = r.width() / double(h.size());
            for (std::size_t i = 0; i < h.size(); ++i) {
                const double y = r.bottom() - std::min(1.0, h[i] / top) * r.height();
                path.lineTo(r.left() + double(i) * bw, y);
                path.lineTo(r.left() + double(i + 1) * bw, y);
            }
            path.lineTo(r.bottomRight());
            path.closeSubpath();
            p.fillPath(path, QColor(150, 150, 150, 110));
        }
    }
    // Grid.
    p.setPen(QPen(pal.color(QPalette::Mid), 0.5, Qt::DotLine));
    for (int i = 1; i < 4; ++i) {
        p.drawLine(QPointF(r.left(), r.top() + r.height() * i / 4), QPointF(r.right(), r.top() + r.height() * i / 4));
        p.drawLine(QPointF(r.left() + r.width() * i / 4, r.top()), QPointF(r.left() + r.width() * i / 4, r.bottom()));
    }

    // The curve (opacity) filled with its colour.
    const auto& pts = ramp_.points();
    QPainterPath curve;
    const int n = std::max(2, int(r.width()));
    auto valueAt = [&](double x) { return pts.empty() ? emptyValue_ : ramp_.evaluate(x).a; };
    curve.moveTo(toWidget(0, valueAt(0)));
    for (int i = 1; i <= n; ++i) {
        const double x = double(i) / n;
        curve.lineTo(toWidget(x, valueAt(x)));
    }
    if (mode_ == Mode::Color) {
        QLinearGradient g(r.topLeft(), r.topRight());
        for (int i = 0; i <= 32; ++i) {
            glm::dvec4 c = ramp_.evaluate(i / 32.0);
            c.a = 0.55;
            g.setColorAt(i / 32.0, toQColor(c));
        }
        QPainterPath fill = curve;
        fill.lineTo(r.bottomRight());
        fill.lineTo(r.bottomLeft());
        fill.closeSubpath();
        p.fillPath(fill, g);
    }
    p.setPen(QPen(pal.color(QPalette::Text), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawPath(curve);
    p.setPen(QPen(pal.color(QPalette::Mid), 1));
    p.drawRect(r);

    // Control points.
    for (int i = 0; i < int(pts.size()); ++i) {
        const auto& cp = pts[std::size_t(i)];
        const QPointF q = toWidget(cp.pos, cp.rgba.a);
        const bool sel = i == selected_;
        p.setPen(QPen(sel ? pal.color(QPalette::Highlight) : pal.color(QPalette::Text), sel ? 2.5 : 1.2));
        p.setBrush(mode_ == Mode::Color ? toQColor({glm::dvec3(cp.rgba), 1.0}) : pal.color(QPalette::Base));
        p.drawEllipse(q, sel ? 5.5 : 4.5, sel ? 5.5 : 4.5);
    }

    // Colour strip over a checkerboard (colour and opacity as they will be used).
    if (mode_ == Mode::Color) {
        const QRectF s(r.left(), r.bottom() + 4, r.width(), kStrip);
        for (int x = 0; x < int(s.width()); x += 6)
            for (int y = 0; y < kStrip; y += 6)
                p.fillRect(QRectF(s.left() + x, s.top() + y, 6, 6), ((x + y) / 6) % 2 ? QColor(200, 200, 200) : Qt::white);
        QLinearGradient g(s.topLeft(), s.topRight());
        for (int i = 0; i <= 32; ++i) g.setColorAt(i / 32.0, toQColor(ramp_.evaluate(i / 32.0)));
        p.fillRect(s, g);
        p.setPen(pal.color(QPalette::Mid));
        p.setBrush(Qt::NoBrush);
        p.drawRect(s);
    }
    if (axis_) paintAxis(p, r);
    if (!caption_.isEmpty()) {
        p.setPen(pal.color(QPalette::PlaceholderText));
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 0.85);
        p.setFont(f);
        p.drawText(QRectF(0, height() - 15, width() - 8, 14), Qt::AlignRight | Qt::AlignVCenter, caption_);
    }
    if (!isEnabled()) p.fillRect(rect(), QColor(128, 128, 128, 90));
}

void RampEditor::paintAxis(QPainter& p, const QRectF& r) const {
    const QPalette& pal = palette();
    // The axis's numbers inside the plot's bottom edge, at the grid lines; the readout at
    // its top left.
    p.setPen(pal.color(QPalette::PlaceholderText));
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 0.8);
    p.setFont(f);
    const QStringList labels = axisLabels();
    for (int i = 0; i <= 4; ++i) {
        const double x = r.left() + r.width() * i / 4;
        const Qt::Alignment a = i == 0 ? Qt::AlignLeft : i == 4 ? Qt::AlignRight : Qt::AlignHCenter;
        const double left = i == 0 ? x + 2 : i == 4 ? x - 82 : x - 40;
        p.drawText(QRectF(left, r.bottom() - 15, 80, 14), a | Qt::AlignVCenter, labels[i]);
    }
    p.setPen(pal.color(QPalette::Text));
    p.drawText(QRectF(r.left() + 4, r.top() + 2, r.width() - 8, 14), Qt::AlignLeft | Qt::AlignVCenter, readout());
}

void RampEditor::mousePressEvent(QMouseEvent* e) {
    const QPointF pos = e->position();
    const int hit = pointAt(pos);
    if (e->button() == Qt::RightButton) {
        if (hit >= 0) {
            setSelected(hit);
            removeSelected();
        }
        return;
    }
    if (e->button() != Qt::LeftButton) return;
    emit interactionStarted();
    if (hit >= 0) {
        setSelected(hit);
        dragging_ = hit;
        return;
    }
    if (!plotRect().adjusted(-kHit, -kHit, kHit, kHit).contains(pos)) {
        emit interactionFinished();
        return;
    }
    const glm::dvec2 v = fromWidget(pos);
    glm::dvec3 rgb = mode_ == Mode::Color ? glm::dvec3(ramp_.evaluate(v.x)) : glm::dvec3(1.0);
    if (mode_ == Mode::Color && ramp_.points().empty()) rgb = glm::dvec3(1.0);
    halo::ColorRamp r = ramp_;
    const int index = r.addPoint({v.x, {rgb, v.y}});
    emitEdit(std::move(r));
    setSelected(index);
    dragging_ = index;
}

void RampEditor::mouseMoveEvent(QMouseEvent* e) {
    if (axis_) {
        const bool inside = plotRect().contains(e->position());
        const double h = inside ? fromWidget(e->position()).x : -1;
        if (h != hover_) { hover_ = h; update(); }
    }
    if (dragging_ < 0 || dragging_ >= int(ramp_.points().size())) return;
    const glm::dvec2 v = fromWidget(e->position());
    halo::ColorPoint cp = ramp_.points()[std::size_t(dragging_)];
    cp.pos = v.x;
    cp.rgba.a = v.y;
    halo::ColorRamp r = ramp_;
    r.setPoint(dragging_, cp);
    if (r != ramp_) emitEdit(std::move(r));
}

void RampEditor::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || dragging_ < 0) return;
    dragging_ = -1;
    emit interactionFinished();
}

void RampEditor::mouseDoubleClickEvent(QMouseEvent* e) {
    const int hit = pointAt(e->position());
    if (hit < 0 || mode_ != Mode::Color) return;
    setSelected(hit);
    const glm::dvec4 c = ramp_.points()[std::size_t(hit)].rgba;
    const QColor picked = QColorDialog::getColor(toQColor({glm::dvec3(c), 1.0}), this, tr("Point colour"));
    if (picked.isValid()) setSelectedColor(glm::dvec3(fromQColor(picked)));
}

void RampEditor::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) removeSelected();
    else QWidget::keyPressEvent(e);
}

void RampEditor::setSelectedColor(glm::dvec3 rgb) {
    if (selected_ < 0 || selected_ >= int(ramp_.points().size())) return;
    halo::ColorPoint cp = ramp_.points()[std::size_t(selected_)];
    cp.rgba = {rgb, cp.rgba.a};
    halo::ColorRamp r = ramp_;
    r.setPoint(selected_, cp);
    if (r != ramp_) emitEdit(std::move(r));
}

void RampEditor::setSelectedPoint(double pos, double alpha) {
    if (selected_ < 0 || selected_ >= int(ramp_.points().size())) return;
    halo::ColorPoint cp = ramp_.points()[std::size_t(selected_)];
    cp.pos = std::clamp(pos, 0.0, 1.0);
    cp.rgba.a = std::clamp(alpha, 0.0, 1.0);
    halo::ColorRamp r = ramp_;
    r.setPoint(selected_, cp);
    if (r != ramp_) emitEdit(std::move(r));
}

void RampEditor::removeSelected() {
    if (selected_ < 0 || selected_ >= int(ramp_.points().size())) return;
    halo::ColorRamp r = ramp_;
    r.removePoint(selected_);
    const int next = std::min(selected_, int(r.points().size()) - 1);
    emitEdit(std::move(r));
    selected_ = -2;  // force the signal
    setSelected(next);
}

} // namespace studio
