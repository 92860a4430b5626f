// Orientations: Euler angles to matrices, and the check that a matrix is one.
#include <Eigen/Geometry>
#include <cmath>

#include "ctab/compensation.h"

#include "compensation/rotation_checks.h"

namespace ctab {

const char* modelName(CompensationModel model) {
  return model == CompensationModel::Paper ? "paper" : "exact";
}

std::optional<CompensationModel> parseCompensationModel(const std::string& name) {
  if (name == "paper") return CompensationModel::Paper;
  if (name == "exact") return CompensationModel::Exact;
  return std::nullopt;
}

Eigen::Matrix3d rotationFromPanTiltRoll(double pan, double tilt, double roll) {
  return (Eigen::AngleAxisd(pan, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace detail {

std::optional<std::string> rotationProblem(const Eigen::Matrix3d& r) {
  if (!r.allFinite()) return std::string("has a NaN or infinite entry");
  const double orthogonality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > kRotationTolerance)
    return "is not orthonormal (R^T R differs from I by " + std::to_string(orthogonality) + ")";
  const double det = r.determinant();
  if (std::abs(det - 1) > kRotationTolerance)
    return "is not a rotation (determinant " + std::to_string(det) + ", not +1)";
  return std::nullopt;
}

}  // namespace detail
}  // namespace ctab
