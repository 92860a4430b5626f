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

}  // namespace ctab::bench
