// Internal: the recorded row of a corrected pixel is the fixed point y = F(y) of
// "the recorded point if the row were y". Plain iteration converges for real
// motions; secant steps on g(y) = F(y) - y make it fast, and keep it converging
// where a fast tilt brings the contraction close to one.
#pragma once

#include <cmath>

#include "ctab/compensation.h"

namespace ctab::detail {

/// `recordedIfRow(y, p)` sets p to the recorded point for row y, or returns false.
/// On success `out` is the fixed point's recorded point (|F(y) - y| < tolerance).
template <typename RecordedIfRow>
bool solveRecordedRow(RecordedIfRow&& recordedIfRow, double start, double tolerance, int maxSteps,
                      Point2& out) {
  double y0 = start;
  Point2 p;
  if (!recordedIfRow(y0, p)) return false;
  double g0 = p.y - y0;
  if (std::abs(g0) < tolerance) {
    out = p;
    return true;
  }
  double y1 = p.y;
  for (int step = 1; step < maxSteps; ++step) {
    if (!recordedIfRow(y1, p)) return false;
    const double g1 = p.y - y1;
    if (std::abs(g1) < tolerance) {
      out = p;
      return true;
    }
    const double slope = g1 - g0;
    double y2 = slope != 0 ? y1 - g1 * (y1 - y0) / slope : p.y;
    if (!std::isfinite(y2)) y2 = p.y;
    y0 = y1;
    g0 = g1;
    y1 = y2;
  }
  return false;
}

}  // namespace ctab::detail
