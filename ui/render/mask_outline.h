// A set of pixels (or slice cells) drawn as its outline: a light line over a dark halo
// along the set's boundary, so that what is painted inside stays visible; or as a tint,
// an ARGB image of the mask's box with its pixels in one translucent colour.
#pragma once

#include <QColor>
#include <QImage>
#include <QTransform>

#include "ctab/pixel_mask.h"

class QPainter;

namespace studio {

/// Draws the boundary of `mask` (pixel-corner coordinates mapped by `toView`).
void drawMaskOutline(QPainter& painter, const ctab::PixelMask& mask, const QTransform& toView,
                     const QColor& colour = Qt::white, double width = 1.0);

/// The mask's box as an image: its pixels in `colour` (with its alpha), the rest clear.
QImage maskTint(const ctab::PixelMask& mask, const QColor& colour);

}  // namespace studio
