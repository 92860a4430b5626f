// A table judged over a range of light (issue 31): the sweep's steps, parsed from
// `exposure=0.6:1.4:0.1,white-balance=-1500:1500:500`, and its results written as
// sweep.csv and a plot. The sweep is the grid of every exposure with every white
// balance; a table is judged by its worst step, not only its best.
#pragma once

#include <string>
#include <vector>

#include "ctab/lighting.h"
#include "ctab/result.h"

namespace ctab {

struct LightingSweep {
  std::vector<double> exposures{1.0};      ///< ascending
  std::vector<double> whiteBalances{0.0};  ///< kelvin, ascending

  /// @brief Every step: each exposure with each white balance.
  std::vector<Lighting> steps() const;
};

/// @brief Parses `NAME=LO:HI:STEP[,NAME=LO:HI:STEP]`, NAME exposure or white-balance:
/// LO at most HI, STEP above 0, at most 200 steps an axis, every step a valid light
/// (lighting.h). The axis not named stays at the original light. An axis whose range
/// leaves out its original light (exposure 1, white balance 0) gets that step added,
/// so the sweep always shows where the table was made. Errors name the spec's part.
Result<LightingSweep> parseLightingSweep(const std::string& spec);

/// A range of light a table is made for (`--lighting`): each axis from LO to HI.
struct LightingRange {
  double exposureLo = 1, exposureHi = 1;
  double whiteBalanceLo = 0, whiteBalanceHi = 0;

  /// @brief `steps` evenly spaced values an axis (one where LO equals HI), every
  /// exposure with every white balance.
  std::vector<Lighting> steps(int stepsPerAxis) const;
  /// @brief "exposure 0.6-1.4, white balance -1000 to +1000 K" for metadata.
  std::string describe() const;
};

/// @brief Parses `exposure=LO:HI[,white-balance=LO:HI]` (either or both; LO at most
/// HI, both ends valid light). Errors name the spec's part.
Result<LightingRange> parseLightingRange(const std::string& spec);

/// One step's score in one segmentation mode.
struct SweepScore {
  Lighting lighting;
  std::string mode;
  double accuracy = 0, meanIou = 0;
  int ballFound = 0, framesWithBall = 0;
};

/// @brief sweep.csv: `exposure,white_balance,mode,accuracy,mean_iou,ball_found,
/// frames_with_ball`, one row per step and mode, written atomically.
Status writeSweepCsv(const std::string& path, const std::vector<SweepScore>& scores);

/// @brief sweep.png: mean IoU against exposure (at the white balance nearest 0) and
/// against white balance (at the exposure nearest 1), one curve per mode, the
/// original light marked; an axis with one step is left out.
Status writeSweepPlot(const std::string& path, const std::vector<SweepScore>& scores);

}  // namespace ctab
