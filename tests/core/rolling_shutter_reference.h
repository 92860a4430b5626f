// A slow, obviously correct rolling-shutter camera for the compensation tests: a
// static world direction seen by a camera turning at constant angular velocity,
// each row exposed at its own time. The recorded row is found by bisection on the
// continuous row (not by the fixed-point iteration under test), orientations by
// Eigen's AngleAxis (not the Rodrigues formula under test).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "ctab/compensation.h"

namespace ctab::test {

struct TurningCamera {
  PinholeCamera camera;
  Eigen::Matrix3d rRef = Eigen::Matrix3d::Identity();  ///< orientation at the reference time
  Eigen::Vector3d bodyRate = Eigen::Vector3d::Zero();  ///< angular velocity, camera frame, rad/s
  double frameRate = 30;
  double refFraction = 0.75;

  Eigen::Matrix3d orientationAt(double t) const {  // t relative to the reference time
    const double angle = bodyRate.norm() * t;
    if (bodyRate.norm() == 0) return rRef;
    return rRef * Eigen::AngleAxisd(angle, bodyRate.normalized()).toRotationMatrix();
  }
  double rowTime(double y) const { return (y / camera.height - refFraction) / frameRate; }

  std::optional<Point2> project(const Eigen::Matrix3d& r, const Eigen::Vector3d& world) const {
    const Eigen::Vector3d v = r.transpose() * world;
    if (v.x() <= 1e-9) return std::nullopt;
    return Point2{camera.cx - camera.f * v.y() / v.x(), camera.cy - camera.f * v.z() / v.x()};
  }
  /// Where the point would be seen had the whole frame been taken at the reference time.
  std::optional<Point2> seenAtReference(const Eigen::Vector3d& world) const {
    return project(rRef, world);
  }
  /// Where the rolling shutter records it: the row y at which the point, seen with
  /// the orientation of time rowTime(y), projects onto row y.
  std::optional<Point2> recorded(const Eigen::Vector3d& world) const {
    auto gap = [&](double y) -> std::optional<double> {
      auto p = project(orientationAt(rowTime(y)), world);
      if (!p) return std::nullopt;
      return p->y - y;
    };
    double lo = -camera.height, hi = 2.0 * camera.height;
    auto glo = gap(lo), ghi = gap(hi);
    if (!glo || !ghi || (*glo > 0) == (*ghi > 0)) return std::nullopt;
    for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      auto g = gap(mid);
      if (!g) return std::nullopt;
      if ((*g > 0) == (*glo > 0)) {
        lo = mid;
        glo = g;
      } else {
        hi = mid;
      }
    }
    const double y = 0.5 * (lo + hi);
    auto p = project(orientationAt(rowTime(y)), world);
    if (!p) return std::nullopt;
    return Point2{p->x, y};
  }
  /// Where a recorded pixel's point would have been seen at the reference time.
  std::optional<Point2> truthOfRecorded(Point2 recorded) const {
    const Eigen::Vector3d ray(1, (camera.cx - recorded.x) / camera.f,
                              (camera.cy - recorded.y) / camera.f);
    return project(rRef, orientationAt(rowTime(recorded.y)) * ray);
  }
  /// The world direction of a pixel seen at the reference time.
  Eigen::Vector3d worldDirection(Point2 pixel) const {
    return rRef *
           Eigen::Vector3d(1, (camera.cx - pixel.x) / camera.f, (camera.cy - pixel.y) / camera.f);
  }
  /// The two measurements the compensator gets: at the reference time, and dt before.
  MotionSpec motion(double dt) const {
    MotionSpec m;
    m.camera = camera;
    m.rCur = rRef;
    m.rPrev = orientationAt(-dt);
    m.dt = dt;
    m.frameRate = frameRate;
    m.refFraction = refFraction;
    return m;
  }
};

}  // namespace ctab::test
