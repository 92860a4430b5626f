// Rolling-shutter motion compensation (Röfer, RoboCup 2007, section 3.2), with the
// conventions of shared/spec/compensation.md: a CMOS camera exposes its rows one
// after another, so a camera that turns while it records bends the image. Given the
// camera's orientation when the frame was taken (R_cur, at the reference row) and
// Δt earlier (R_prev), every recorded pixel maps to where it would have been seen
// had the whole frame been exposed at once, at the reference time, and back.
//
// Two models:
//  - Paper: equation (1), a first-order model: yaw and pitch of ΔR correct x and y
//    independently; roll and the cross terms are left alone.
//  - Exact: each row's own orientation R(y) = R_cur Exp(-d(y) Log ΔR) (constant
//    angular velocity between the two measurements); exact for any pure rotation.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ctab/result.h"

namespace ctab {

/// @brief A pinhole camera: camera direction (vx, vy, vz), vx > 0, projects to
/// x = cx - f vy / vx, y = cy - f vz / vx (x forward, y left, z up; image y down).
struct PinholeCamera {
  double f = 0;           ///< focal length, pixels
  double cx = 0, cy = 0;  ///< optical centre, pixels (pixel centres at integers)
  int width = 0, height = 0;
};

enum class CompensationModel { Paper, Exact };
const char* modelName(CompensationModel model);
std::optional<CompensationModel> parseCompensationModel(const std::string& name);

/// @brief The orientation for Z-Y-X Euler angles (radians): pan (yaw about z, > 0
/// turns left), then tilt (pitch about y, > 0 looks down), then roll (about x).
Eigen::Matrix3d rotationFromPanTiltRoll(double pan, double tilt, double roll = 0);

/// @brief Everything that defines one frame's motion.
struct MotionSpec {
  PinholeCamera camera;
  Eigen::Matrix3d rPrev = Eigen::Matrix3d::Identity();  ///< measured Δt before rCur
  Eigen::Matrix3d rCur = Eigen::Matrix3d::Identity();   ///< measured at the reference row
  double dt = 1.0 / 30;                                 ///< seconds between the two
  double frameRate = 30;                                ///< frames per second (rows take 1/rate)
  double refFraction = 0.75;  ///< fraction of the frame recorded when rCur was measured
};

struct Point2 {
  double x = 0, y = 0;
};

/// @brief One frame's motion, checked once: f, sizes, Δt and rate positive, the
/// reference fraction in [0, 1], both matrices rotations (orthonormal, det +1,
/// within 1e-6), nothing NaN or infinite. Cheap to copy.
class RollingShutterMotion {
 public:
  static Result<RollingShutterMotion> create(const MotionSpec& spec);

  const MotionSpec& spec() const { return spec_; }
  /// α and β of the spec: yaw and pitch (Z-Y-X) of ΔR = R_cur^-1 R_prev.
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  /// Log ΔR as a rotation vector (axis times angle, radians).
  const Eigen::Vector3d& rotationVector() const { return omega_; }
  /// d(y) = (y / H - refFraction) / (Δt frameRate): row y's time offset in units of Δt.
  double rowOffset(double y) const { return (y * invHeight_ - spec_.refFraction) * rowScale_; }

  /// Recorded pixel -> corrected pixel. Fails (never NaN) for a pixel whose ray the
  /// correction turns to 90 degrees or more from the optical axis.
  Result<Point2> correct(Point2 recorded, CompensationModel model) const;
  /// Corrected pixel -> recorded pixel, by fixed-point iteration on the recorded row
  /// (at most kMaxInverseSteps); fails when it does not converge to 1e-9 px.
  Result<Point2> uncorrect(Point2 corrected, CompensationModel model) const;
  /// Every point in place; on failure, the error names the first failing index and
  /// the points are left unchanged.
  Status correctAll(std::vector<Point2>& points, CompensationModel model) const;
  Status uncorrectAll(std::vector<Point2>& points, CompensationModel model) const;

  static constexpr int kMaxInverseSteps = 50;

  /// For every pixel (u, v) of the corrected image, the recorded position it comes
  /// from (row-major, width x height of the camera): the remap of a whole frame. To
  /// 5e-3 px where that position lies in the image or within two pixels of it (remap
  /// rounds to 1/32 px anyway); farther out it is outside too, which is all a remap
  /// needs to know there. Pixels without one get -1 (outside
  /// every image). Every other row and column is solved, starting from the rows
  /// above; the rest are means of their neighbours.
  void recordedGrid(CompensationModel model, std::vector<float>& xs, std::vector<float>& ys) const;

  // The same without an error message, for loops (false where the Result fails).
  bool correctPoint(Point2 recorded, CompensationModel model, Point2& out) const;
  bool uncorrectPoint(Point2 corrected, CompensationModel model, Point2& out) const;

 private:
  RollingShutterMotion() = default;
  bool correctPaper(Point2 p, Point2& out) const;
  bool correctExact(Point2 p, Point2& out) const;
  /// The exact model's rotation Exp(s * Log ΔR) applied to a camera direction.
  Eigen::Vector3d rotateBy(double s, const Eigen::Vector3d& v) const;

  MotionSpec spec_;
  double alpha_ = 0, beta_ = 0;
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();  ///< unit axis of omega_ (any if zero)
  double angle_ = 0;                                 ///< |omega_|
  double invHeight_ = 0, rowScale_ = 0;
};

}  // namespace ctab
