// Class images as pictures: each pixel in its class's display colour, an ambiguous
// set as diagonal stripes of its members' colours (so red|orange reads as both),
// none transparent so the camera image shows through.
#pragma once

#include <QColor>
#include <QImage>

#include "ctab/class_set.h"
#include "ctab/image.h"

namespace studio {

QColor toQColor(ctab::Rgb rgb);

/// The class image as a premultiplied ARGB32 picture, its class colours at `opacity`
/// (none is transparent); `stripe` is the stripe width in pixels.
QImage classOverlay(const ctab::ClassImage& classes, const ctab::ClassSet& set, int stripe = 2,
                    double opacity = 1.0);

/// A swatch for a class set: its colour, or stripes for an ambiguous set.
QImage classSwatch(ctab::ClassBits bits, const ctab::ClassSet& set, int size);

}  // namespace studio
