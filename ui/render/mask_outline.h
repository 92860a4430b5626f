// A set of pixels (or slice cells) drawn as its outline: a light line over a dark halo
// along the set's boundary, so that what is painted inside stays visible.
#pragma once

#include <QColor>
#include <QTransform>

#include "ctab/pixel_mask.h"

class QPainter;

namespace studio {

/// Draws the boundary of `mask` (pixel-corner coordinates mapped by `toView`).
void drawMaskOutline(QPainter& painter, const ctab::PixelMask& mask, const QTransform& toView,
                     const QColor& colour = Qt::white, double width = 1.0);

}  // namespace studio
