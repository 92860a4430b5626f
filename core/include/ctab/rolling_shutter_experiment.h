// The paper's bearing experiment (Röfer 2007, Fig. 6), reproduced by simulation: a
// static orange ball on a green field, seen by a camera whose head pans across it
// at a constant rate, recorded row by row with a rolling shutter, once with a short
// stop of the head in the middle of every sweep and once without. Every frame is
// segmented with the project's segmenter, the ball's circle fitted, and its bearing
// taken with and without compensation. Deterministic by seed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ctab/compensation.h"
#include "ctab/image.h"
#include "ctab/result.h"

namespace ctab {

struct RollingShutterExperimentParams {
  std::uint64_t seed = 1;
  double panRateDegPerS = 300;
  /// The AIBO ERS-7's camera, as in the paper: 208x160, 56.9 degrees across.
  PinholeCamera camera{192.2, 103.5, 79.5, 208, 160};
  double frameRate = 30;
  double refFraction = 0.75;
  double sweepDeg = 100;      ///< the head pans between -sweepDeg/2 and +sweepDeg/2
  int sweeps = 24;            ///< half cycles of the head
  double stopSeconds = 0.1;   ///< the stop in the middle of every sweep (the "stop" motion)
  double noise = 1.0;         ///< camera noise; 1 = sigma 4 in Y, 3 in Cb and Cr
  double ballDistance = 1.0;  ///< metres from the camera, straight ahead at pan 0
  double ballRadius = 0.043;  ///< metres
  /// The ball's direction above (> 0) or below the horizon. With the default tilt it
  /// is seen 15 degrees above the image centre, in rows exposed long before the
  /// reference row: where the rolling shutter bends most.
  double ballElevationDeg = -5;
  /// The camera's tilt on the head (> 0 looks down). A tilted camera turns about an
  /// axis that is not its own z: the pan becomes yaw and roll in the camera's frame,
  /// and equation (1) leaves the roll alone.
  double cameraTiltDeg = 20;
};

/// The five ways the bearing is taken, in the CSV's and the report's order.
enum class BearingMethod { None, CentrePaper, EdgesPaper, CentreExact, EdgesExact };
constexpr int kBearingMethods = 5;
const char* methodName(BearingMethod method);  ///< none, centre-paper, edges-paper, ...

struct ExperimentFrame {
  int frame = 0;
  double time = 0;  ///< seconds, the reference time of the frame
  double panDeg = 0;
  double panRateDegPerS = 0;  ///< the head's rate at the reference time
  double trueBearingDeg = 0;  ///< of the ball, in the world (0: straight ahead at pan 0)
  /// World bearing of the ball by each method; nullopt when the ball was not measured.
  std::array<std::optional<double>, kBearingMethods> bearingDeg{};
};

struct ExperimentRun {
  std::string motion;  ///< "stop" or "no-stop"
  std::vector<ExperimentFrame> frames;
  int measured = 0;  ///< frames where every method measured the ball
  /// Standard deviation and mean of the bearing error over the measured frames.
  std::array<double, kBearingMethods> stdDeg{}, meanDeg{};
};

struct ExperimentResult {
  RollingShutterExperimentParams params;
  ExperimentRun withStop, withoutStop;
};

Result<ExperimentResult> runRollingShutterExperiment(const RollingShutterExperimentParams& params);

/// @brief One frame of the simulation (exposed for the tests and the editor's demo):
/// the rendered frame at reference time `time` of the given head motion.
YcbcrImage renderRollingShutterFrame(const RollingShutterExperimentParams& params, bool withStop,
                                     double time, std::uint64_t frameSeed);
/// @brief The head's pan (radians) at time t of the given motion.
double headPan(const RollingShutterExperimentParams& params, bool withStop, double t);
/// @brief The camera's orientation at a pan of the head: Rz(pan) Ry(tilt).
Eigen::Matrix3d cameraOrientation(const RollingShutterExperimentParams& params, double pan);

/// @brief motion,frame,time_s,pan_deg,pan_rate_deg_s,true_bearing_deg, then one
/// column per method (bearing in degrees; empty when not measured).
Status writeExperimentCsv(const std::string& path, const ExperimentResult& result);
/// @brief A PNG like the paper's Fig. 6: the bearing error against the frame, one
/// line per method, a panel per head motion, axes labelled.
Status writeExperimentPlot(const std::string& path, const ExperimentResult& result);

}  // namespace ctab
