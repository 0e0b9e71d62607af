#pragma once
// The export's frame in the view: where a figure of another aspect than the window's lands. The
// camera spans its orthoHeight (or its field of view) across the image's shorter side
// (halo/Camera.h), so a figure keeps the view's scale across its shorter side and reaches further
// along its longer one: a landscape figure from a portrait view is as tall as the view is wide and
// wider than the view, a square one from a landscape view is the view's middle square.
#include <QRectF>
#include <QSize>

class QPainter;

namespace studio {

/// The rectangle, in the view's coordinates (same units as `view`, centred on it), that a figure
/// of `figure` pixels shows; it can reach beyond the view. The view's rectangle when either size
/// is empty.
QRectF exportFrameRect(QSizeF view, QSize figure);

/// Whether the frame differs visibly (by half a unit or more on a side) from the view's rectangle.
bool exportFrameDiffers(QSizeF view, QSize figure);

/// Dims the view outside the frame, outlines the frame and, where it reaches beyond the view,
/// says so on that side (the figure shows more there than the view).
void drawExportFrame(QPainter& p, QSizeF view, QSize figure);

} // namespace studio
