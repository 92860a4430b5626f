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

/// ARGB32 image of the class image; `stripe` is the stripe width in pixels.
QImage classOverlay(const ctab::ClassImage& classes, const ctab::ClassSet& set, int stripe = 2);

/// A swatch for a class set: its colour, or stripes for an ambiguous set.
QImage classSwatch(ctab::ClassBits bits, const ctab::ClassSet& set, int size);

}  // namespace studio
