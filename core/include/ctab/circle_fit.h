// Circles fitted to edge points (a ball's boundary in the image): an algebraic
// (Kåsa) fit as the start, refined by Levenberg-Marquardt on the geometric
// distances |p - c| - r (Eigen's unsupported LevenbergMarquardt module).
#pragma once

#include <vector>

#include "ctab/compensation.h"
#include "ctab/result.h"

namespace ctab {

struct CircleFit {
  Point2 centre;
  double radius = 0;
  double rms = 0;      ///< root mean square of the geometric residuals, pixels
  int iterations = 0;  ///< Levenberg-Marquardt iterations (0 for the algebraic fit)
};

/// @brief Kåsa's fit: least squares of x² + y² + D x + E y + F over the points.
/// Needs three points not on one line.
Result<CircleFit> fitCircleAlgebraic(const std::vector<Point2>& points);

/// @brief The least-squares circle (geometric residuals), started from Kåsa's fit.
/// A quarter of the circumference recovers a circle well; fewer than three points,
/// collinear points or NaNs are errors.
Result<CircleFit> fitCircle(const std::vector<Point2>& points);

}  // namespace ctab
