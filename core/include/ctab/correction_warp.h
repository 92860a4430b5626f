// A whole frame corrected for the rolling shutter, as the editor shows it: the
// recorded position of every corrected pixel is computed once per motion, and each
// frame is then resampled with OpenCV's remap (bilinear, fixed-point maps).
#pragma once

#include <memory>

#include "ctab/compensation.h"
#include "ctab/image.h"

namespace ctab {

class CorrectionWarp {
 public:
  /// The maps of one motion and model; fails only for an unusable camera size.
  static Result<CorrectionWarp> build(const RollingShutterMotion& motion, CompensationModel model);

  /// The corrected frame (4:4:4, the camera's size) of a recorded one of that size.
  /// Pixels that no recorded pixel maps to are black (Y 0, Cb Cr 128).
  Status apply(const ImageView& recorded, YcbcrImage& corrected) const;

  int width() const;
  int height() const;

 private:
  struct Maps;
  std::shared_ptr<const Maps> maps_;
};

}  // namespace ctab
