#include "ColorButton.h"

#include <QColorDialog>
#include <QPainter>
#include <QPixmap>

#include <algorithm>

namespace studio {

ColorButton::ColorButton(const QString& text, QWidget* parent, bool withAlpha)
    : QToolButton(parent), alpha_(withAlpha) {
    setText(text);
    setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    setColor(color_);
    connect(this, &QToolButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(color_, this, this->text(),
                                                alpha_ ? QColorDialog::ShowAlphaChannel : QColorDialog::ColorDialogOptions());
        if (!c.isValid()) return;
        setColor(c);
        emit colorPicked(c);
    });
}

void ColorButton::setColor(const QColor& c) {
    color_ = c;
    QPixmap pm(16, 16);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setPen(Qt::black);
    p.setBrush(QColor(c.red(), c.green(), c.blue()));
    p.drawRect(0, 0, 15, 15);
    setIcon(QIcon(pm));
}

QColor toQColor(glm::dvec4 c) {
    auto u = [](double x) { return std::clamp(x, 0.0, 1.0); };
    return QColor::fromRgbF(float(u(c.r)), float(u(c.g)), float(u(c.b)), float(u(c.a)));
}

glm::dvec4 fromQColor(const QColor& c) { return {c.redF(), c.greenF(), c.blueF(), c.alphaF()}; }

} // namespace studio
