// A ball measured from a segmentation: the edge points of its blob, a circle fitted
// to them, and its bearing; optionally corrected for the rolling shutter, either
// the edge points before the fit (the paper's best method) or the centre after it.
#pragma once

#include <vector>

#include "ctab/circle_fit.h"
#include "ctab/compensation.h"
#include "ctab/image.h"
#include "ctab/segmentation.h"

namespace ctab {

/// @brief The midpoints of the pixel edges between a blob and everything else (so
/// they lie on the blob's outline, not half a pixel inside it), except along the
/// image border: a ball cut by the border has no edge there. The blob's pixels are
/// its 4-connected component of the resolved class image (the one with its area).
std::vector<Point2> blobEdgePoints(const ClassImage& resolved, const Blob& blob);

/// @brief The horizontal angle of a pixel from the optical axis by the spec's
/// projection, radians, > 0 to the left: atan((cx - x) / f).
double bearingOf(Point2 pixel, const PinholeCamera& camera);

enum class BallCorrection { None, CentreAfterFit, EdgesBeforeFit };
const char* correctionName(BallCorrection correction);

struct BallMeasurement {
  CircleFit circle;    ///< in corrected pixels when corrected
  double bearing = 0;  ///< radians, from the optical axis at the reference time
};

/// @brief Fits the ball and takes its bearing. With BallCorrection::None the motion
/// may be null.
Result<BallMeasurement> measureBall(std::vector<Point2> edges, const PinholeCamera& camera,
                                    BallCorrection correction, const RollingShutterMotion* motion,
                                    CompensationModel model);

}  // namespace ctab
