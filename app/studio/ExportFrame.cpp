#include "ExportFrame.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace studio {

QRectF exportFrameRect(QSizeF view, QSize figure) {
    const QRectF all(QPointF(0, 0), view);
    if (view.isEmpty() || figure.isEmpty()) return all;
    // One view unit per shorter-side unit of the figure: both span the camera's orthoHeight (or
    // field of view) across their shorter side.
    const double scale = std::min(view.width(), view.height()) / double(std::min(figure.width(), figure.height()));
    const QSizeF size(figure.width() * scale, figure.height() * scale);
    return QRectF(all.center() - QPointF(size.width() / 2, size.height() / 2), size);
}

bool exportFrameDiffers(QSizeF view, QSize figure) {
    const QRectF f = exportFrameRect(view, figure);
    return std::abs(f.width() - view.width()) >= 1.0 || std::abs(f.height() - view.height()) >= 1.0;
}

void drawExportFrame(QPainter& p, QSizeF view, QSize figure) {
    if (!exportFrameDiffers(view, figure)) return;
    const QRectF all(QPointF(0, 0), view);
    const QRectF f = exportFrameRect(view, figure);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    QPainterPath outside;
    outside.addRect(all);
    QPainterPath inside;
    inside.addRect(f);
    p.fillPath(outside.subtracted(inside), QColor(0, 0, 0, 150));
    p.setPen(QPen(QColor(255, 255, 255, 220), 1.0, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    // The frame's edges that lie in the view (one beyond it is not drawn at the view's edge).
    const double l = f.left(), r = f.right() - 1, t = f.top(), b = f.bottom() - 1;
    const double x0 = std::max(l, 0.0), x1 = std::min(r, view.width() - 1);
    const double y0 = std::max(t, 0.0), y1 = std::min(b, view.height() - 1);
    if (l >= 0) p.drawLine(QPointF(l, y0), QPointF(l, y1));
    if (r <= view.width() - 1) p.drawLine(QPointF(r, y0), QPointF(r, y1));
    if (t >= 0) p.drawLine(QPointF(x0, t), QPointF(x1, t));
    if (b <= view.height() - 1) p.drawLine(QPointF(x0, b), QPointF(x1, b));
    // A side the figure reaches beyond: the view cannot show what the figure adds there.
    QFont font = p.font();
    font.setPixelSize(12);
    p.setFont(font);
    QString note = QCoreApplication::translate("ExportFrame", "Export %1×%2").arg(figure.width()).arg(figure.height());
    if (f.width() > view.width() + 0.5)
        note += "\n" + QCoreApplication::translate("ExportFrame", "wider than the view: more shows left and right");
    else if (f.height() > view.height() + 0.5)
        note += "\n" + QCoreApplication::translate("ExportFrame", "taller than the view: more shows above and below");
    // In the dimmed band above the frame when there is room, else just inside the frame's top.
    const double top = f.top() >= 38 ? f.top() - 36 : std::max(0.0, f.top()) + 4;
    const QRectF label(6, top, view.width() - 12, 34);
    const int flags = Qt::AlignHCenter | (f.top() >= 38 ? Qt::AlignBottom : Qt::AlignTop) | Qt::TextWordWrap;
    p.setPen(QColor(0, 0, 0, 200));
    p.drawText(label.translated(1, 1), flags, note);
    p.setPen(QColor(255, 255, 255, 235));
    p.drawText(label, flags, note);
    p.restore();
}

} // namespace studio
