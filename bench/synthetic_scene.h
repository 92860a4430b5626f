// The benchmark's synthetic field scene (issue 3): drawn directly in YCbCr with one
// colour per class and a table that maps exactly those colours.
#pragma once

#include <cstdint>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab::bench {

struct SyntheticScene {
  ClassSet classes;
  ColorTable table;
  YcbcrImage image;
};

/// @param scale 1 for 640x480, 2 for 1280x960 (every length doubled).
/// @param halfAmbiguous put half of the scene's class colours in ambiguous cells.
SyntheticScene makeFieldScene(int scale, bool halfAmbiguous, std::uint32_t seed = 1);

/// @brief Issue 10's speckle scene: the 640x480 field scene in which half of every
/// class's pixels, chosen pixel by pixel at random, take a neighbouring colour whose
/// cell is ambiguous (the class and the next one), as camera noise and blur make
/// ambiguity appear: single pixels and short runs, not areas.
SyntheticScene makeSpeckleScene(std::uint32_t seed = 1);

/// @brief Every class of the table grown by `cells` cells at once (the core's grow):
/// where two classes meet, the cells between them become ambiguous, as a coarser
/// calibration leaves them (B-Human's real table has no ambiguous cells of its own).
ColorTable dilateClasses(const ColorTable& table, int cells);

}  // namespace ctab::bench
