// The two compensation models and their inverses (shared/spec/compensation.md).
#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "ctab/compensation.h"

#include "compensation/rotation_checks.h"
#include "compensation/row_solver.h"

namespace ctab {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kInverseTolerance = 1e-9;  // pixels

Error motionError(const std::string& what) {
  return Error{"motion: " + what};
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// tan(atan(a) - b) by the addition formula: one tan instead of atan and tan, and
// the angle's leaving (-90, 90) degrees shows as a non-positive denominator.
bool tanOfAtanMinus(double a, double b, double& out) {
  if (!(std::abs(b) < kHalfPi)) return false;
  const double tb = std::tan(b);
  const double denominator = 1 + a * tb;
  if (!(denominator > 0)) return false;
  out = (a - tb) / denominator;
  return std::isfinite(out);
}

}  // namespace

Result<RollingShutterMotion> RollingShutterMotion::create(const MotionSpec& spec) {
  const PinholeCamera& c = spec.camera;
  if (!(std::isfinite(c.f) && c.f > 0))
    return motionError("focal length f must be positive and finite, not " + number(c.f));
  if (!std::isfinite(c.cx) || !std::isfinite(c.cy))
    return motionError("optical centre cx, cy must be finite");
  if (c.width <= 0 || c.height <= 0)
    return motionError("image width and height must be positive, not " + std::to_string(c.width) +
                       "x" + std::to_string(c.height));
  if (!(std::isfinite(spec.dt) && spec.dt > 0))
    return motionError("dt must be positive and finite, not " + number(spec.dt));
  if (!(std::isfinite(spec.frameRate) && spec.frameRate > 0))
    return motionError("frame rate must be positive and finite, not " + number(spec.frameRate));
  if (!(spec.refFraction >= 0 && spec.refFraction <= 1))
    return motionError("reference fraction must be in [0, 1], not " + number(spec.refFraction));
  if (auto problem = detail::rotationProblem(spec.rPrev)) return motionError("r_prev " + *problem);
  if (auto problem = detail::rotationProblem(spec.rCur)) return motionError("r_cur " + *problem);

  RollingShutterMotion m;
  m.spec_ = spec;
  const Eigen::Matrix3d delta = spec.rCur.inverse() * spec.rPrev;
  m.alpha_ = std::atan2(delta(1, 0), delta(0, 0));
  m.beta_ = std::atan2(-delta(2, 0), std::hypot(delta(2, 1), delta(2, 2)));
  const Eigen::AngleAxisd log(delta);  // via a normalised quaternion: a true rotation
  m.angle_ = log.angle();
  m.axis_ = m.angle_ > 0 ? log.axis() : Eigen::Vector3d::UnitX();
  m.omega_ = m.axis_ * m.angle_;
  m.invHeight_ = 1.0 / c.height;
  m.rowScale_ = 1.0 / (spec.dt * spec.frameRate);
  return m;
}

Eigen::Vector3d RollingShutterMotion::rotateBy(double s, const Eigen::Vector3d& v) const {
  // Rodrigues' formula for Exp(s * omega) about the fixed axis.
  const double phi = s * angle_;
  const double c = std::cos(phi), sn = std::sin(phi);
  return v * c + axis_.cross(v) * sn + axis_ * (axis_.dot(v) * (1 - c));
}

bool RollingShutterMotion::correctPaper(Point2 p, Point2& out) const {
  const PinholeCamera& cam = spec_.camera;
  const double d = rowOffset(p.y);
  double tx, ty;
  if (!tanOfAtanMinus((cam.cx - p.x) / cam.f, d * alpha_, tx)) return false;
  if (!tanOfAtanMinus((p.y - cam.cy) / cam.f, d * beta_, ty)) return false;
  out = {cam.cx - cam.f * tx, cam.cy + cam.f * ty};
  return true;
}

bool RollingShutterMotion::correctExact(Point2 p, Point2& out) const {
  const PinholeCamera& cam = spec_.camera;
  // The recorded pixel's ray in its row's camera frame, turned into the reference
  // frame: R_cur^-1 R(y) = Exp(-d(y) Log ΔR).
  const Eigen::Vector3d ray(1, (cam.cx - p.x) / cam.f, (cam.cy - p.y) / cam.f);
  const Eigen::Vector3d v = rotateBy(-rowOffset(p.y), ray);
  if (!(v.x() > 1e-12 * v.norm())) return false;
  out = {cam.cx - cam.f * v.y() / v.x(), cam.cy - cam.f * v.z() / v.x()};
  return std::isfinite(out.x) && std::isfinite(out.y);
}

bool RollingShutterMotion::correctPoint(Point2 recorded, CompensationModel model,
                                        Point2& out) const {
  if (!std::isfinite(recorded.x) || !std::isfinite(recorded.y)) return false;
  return model == CompensationModel::Paper ? correctPaper(recorded, out)
                                           : correctExact(recorded, out);
}

bool RollingShutterMotion::uncorrectPoint(Point2 corrected, CompensationModel model,
                                          Point2& out) const {
  if (!std::isfinite(corrected.x) || !std::isfinite(corrected.y)) return false;
  const PinholeCamera& cam = spec_.camera;
  // The recorded point if the recorded row were y; the answer is its fixed point.
  const double ax = (cam.cx - corrected.x) / cam.f, ay = (corrected.y - cam.cy) / cam.f;
  const Eigen::Vector3d ray(1, ax, -ay);
  auto recordedIfRow = [&](double y, Point2& p) {
    if (model == CompensationModel::Paper) {
      // Equation (1) solved for the recorded pixel: atan((y - cy) / f) = atan(ay) + d beta.
      double tx, ty;
      if (!tanOfAtanMinus(ay, -rowOffset(y) * beta_, ty) ||
          !tanOfAtanMinus(ax, -rowOffset(y) * alpha_, tx))
        return false;
      p = {cam.cx - cam.f * tx, cam.cy + cam.f * ty};
      return true;
    }
    const Eigen::Vector3d v = rotateBy(rowOffset(y), ray);
    if (!(v.x() > 1e-12 * v.norm())) return false;
    p = {cam.cx - cam.f * v.y() / v.x(), cam.cy - cam.f * v.z() / v.x()};
    return std::isfinite(p.x) && std::isfinite(p.y);
  };
  return detail::solveRecordedRow(recordedIfRow, corrected.y, kInverseTolerance, kMaxInverseSteps,
                                  out);
}

Result<Point2> RollingShutterMotion::correct(Point2 recorded, CompensationModel model) const {
  Point2 out;
  if (correctPoint(recorded, model, out)) return out;
  if (!std::isfinite(recorded.x) || !std::isfinite(recorded.y))
    return motionError("a point is NaN or infinite");
  return motionError("cannot correct (" + number(recorded.x) + ", " + number(recorded.y) +
                     "): its ray turns 90 degrees or more from the optical axis");
}

Result<Point2> RollingShutterMotion::uncorrect(Point2 corrected, CompensationModel model) const {
  Point2 out;
  if (uncorrectPoint(corrected, model, out)) return out;
  if (!std::isfinite(corrected.x) || !std::isfinite(corrected.y))
    return motionError("a point is NaN or infinite");
  return motionError("cannot invert (" + number(corrected.x) + ", " + number(corrected.y) +
                     "): the recorded row does not converge in " +
                     std::to_string(kMaxInverseSteps) + " steps");
}

Status RollingShutterMotion::correctAll(std::vector<Point2>& points,
                                        CompensationModel model) const {
  std::vector<Point2> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!correctPoint(points[i], model, out[i]))
      return Error{correct(points[i], model).error().message + " (point " + std::to_string(i) +
                   ")"};
  points.swap(out);
  return {};
}

Status RollingShutterMotion::uncorrectAll(std::vector<Point2>& points,
                                          CompensationModel model) const {
  std::vector<Point2> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!uncorrectPoint(points[i], model, out[i]))
      return Error{uncorrect(points[i], model).error().message + " (point " + std::to_string(i) +
                   ")"};
  points.swap(out);
  return {};
}

}  // namespace ctab
