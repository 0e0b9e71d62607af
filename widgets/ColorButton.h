#pragma once
// A button showing a colour; clicking opens a colour dialog.
#include <QColor>
#include <QToolButton>

#include <glm/glm.hpp>

namespace studio {

class ColorButton : public QToolButton {
    Q_OBJECT
public:
    explicit ColorButton(const QString& text, QWidget* parent = nullptr, bool withAlpha = false);
    QColor color() const { return color_; }
    /// Sets the shown colour without emitting anything.
    void setColor(const QColor& c);

signals:
    void colorPicked(const QColor& c);

private:
    QColor color_{Qt::black};
    bool alpha_;
};

/// Conversions between straight doubles and QColor.
QColor toQColor(glm::dvec4 rgba);
glm::dvec4 fromQColor(const QColor& c);

} // namespace studio
