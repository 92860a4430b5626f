// Synthetic robot-soccer frames with ground truth: a field with texture and lines, an
// orange ball with shading, highlight and shadow, a goal, robots and walls, seen
// through a camera with noise, blur, vignetting with bluish corners (as on the
// AIBO), uneven lighting and optionally a rolling shutter. Deterministic by seed on
// every machine: integer random numbers and no libm beyond sqrt.
#pragma once

#include <cstdint>

#include "ctab/image.h"

namespace ctab {

struct SceneParams {
  std::uint64_t seed = 1;
  int width = 320;
  int height = 240;
  double noise = 1.0;         ///< sensor noise, 1 = a typical robot camera (sigma ~4 in Y)
  double blur = 1.0;          ///< 0 = sharp, 1 = a slightly soft lens
  double vignetting = 1.0;    ///< darker, bluish corners; 0 = none
  double unevenLight = 1.0;   ///< brightness gradient across the frame; 0 = none
  double rollingShutter = 0;  ///< horizontal skew from top to bottom row, in pixels
};

/// @brief A frame and its ground truth, both width x height.
struct RenderedScene {
  YcbcrImage image;
  /// Class bitsets of ClassSet::defaults(): orange ball (highlight included), yellow
  /// or sky-blue goal, red and blue robot uniforms, green field (shadows included),
  /// white lines and walls; none for robot bodies and the background above the walls.
  ClassImage truth;
};

RenderedScene renderScene(const SceneParams& params);

}  // namespace ctab
