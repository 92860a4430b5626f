// Internal: the rotation-matrix check shared by the motion and the CLI's parsers.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace ctab::detail {

constexpr double kRotationTolerance = 1e-6;

/// What makes r not a rotation ("is not orthonormal ..."), or nullopt.
std::optional<std::string> rotationProblem(const Eigen::Matrix3d& r);

}  // namespace ctab::detail
