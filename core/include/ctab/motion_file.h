// The camera motion of a set of frames, for `ctab segment --motion` and the editor:
// one JSON file beside the frames (docs/COMPENSATION.md):
//   {"camera": {"f": 289, "cx": 160, "cy": 120, "width": 320, "height": 240},
//    "rate": 30, "ref_fraction": 0.75, "model": "paper",        (all three optional)
//    "frames": {"frame_001.png": {"r_prev": [9 numbers, row-major],
//                                 "r_cur": [9 numbers], "dt": 0.0333}, ...}}
// Frame entries may also stand at the top level, keyed by file name.
#pragma once

#include <map>
#include <string>

#include "ctab/compensation.h"

namespace ctab {

struct MotionFile {
  PinholeCamera camera;
  double frameRate = 30;
  double refFraction = 0.75;
  CompensationModel model = CompensationModel::Paper;
  /// Every frame's motion, checked when the file was read.
  std::map<std::string, RollingShutterMotion> frames;

  /// The motion of an input: by the path as given, else by its file name.
  const RollingShutterMotion* find(const std::string& path) const;
};

/// @brief Reads and checks a motion file; every problem is one line naming the file
/// and the entry.
Result<MotionFile> loadMotionFile(const std::string& path);

}  // namespace ctab
