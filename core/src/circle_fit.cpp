#include "ctab/circle_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace ctab {
namespace {

// Residuals r_i = |p_i - c| - R and their Jacobian, for parameters (cx, cy, R).
struct GeometricResiduals : Eigen::DenseFunctor<double> {
  const std::vector<Point2>& points;
  explicit GeometricResiduals(const std::vector<Point2>& p)
      : DenseFunctor<double>(3, static_cast<int>(p.size())), points(p) {}
  int operator()(const InputType& c, ValueType& r) const {
    for (std::size_t i = 0; i < points.size(); ++i)
      r[Eigen::Index(i)] = std::hypot(points[i].x - c[0], points[i].y - c[1]) - c[2];
    return 0;
  }
  int df(const InputType& c, JacobianType& j) const {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double dx = points[i].x - c[0], dy = points[i].y - c[1];
      const double d = std::max(std::hypot(dx, dy), 1e-12);
      const auto row = Eigen::Index(i);
      j(row, 0) = -dx / d;
      j(row, 1) = -dy / d;
      j(row, 2) = -1;
    }
    return 0;
  }
};

double rmsOf(const std::vector<Point2>& points, Point2 c, double r) {
  double sum = 0;
  for (const Point2& p : points) {
    const double e = std::hypot(p.x - c.x, p.y - c.y) - r;
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(points.size()));
}

}  // namespace

Result<CircleFit> fitCircleAlgebraic(const std::vector<Point2>& points) {
  if (points.size() < 3)
    return Error{"circle fit: needs at least 3 points, got " + std::to_string(points.size())};
  // Centred on the points' mean, so that the normal equations stay well conditioned.
  double mx = 0, my = 0;
  for (const Point2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return Error{"circle fit: a point is NaN or infinite"};
    mx += p.x;
    my += p.y;
  }
  mx /= double(points.size());
  my /= double(points.size());
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].x - mx, y = points[i].y - my;
    a.row(Eigen::Index(i)) << x, y, 1;
    b[Eigen::Index(i)] = -(x * x + y * y);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) return Error{"circle fit: the points lie on one line"};
  const Eigen::Vector3d def = qr.solve(b);
  const double cx = -def[0] / 2, cy = -def[1] / 2;
  const double r2 = cx * cx + cy * cy - def[2];
  if (!(r2 > 0) || !std::isfinite(r2)) return Error{"circle fit: the points lie on no circle"};
  CircleFit fit;
  fit.centre = {cx + mx, cy + my};
  fit.radius = std::sqrt(r2);
  fit.rms = rmsOf(points, fit.centre, fit.radius);
  return fit;
}

Result<CircleFit> fitCircle(const std::vector<Point2>& points) {
  auto start = fitCircleAlgebraic(points);
  if (!start) return start;
  GeometricResiduals residuals(points);
  Eigen::LevenbergMarquardt<GeometricResiduals> lm(residuals);
  lm.setMaxfev(200);
  Eigen::VectorXd c(3);
  c << start->centre.x, start->centre.y, start->radius;
  lm.minimize(c);
  if (!c.allFinite() || !(c[2] > 0)) return start;  // keep the algebraic circle
  CircleFit fit;
  fit.centre = {c[0], c[1]};
  fit.radius = c[2];
  fit.rms = rmsOf(points, fit.centre, fit.radius);
  fit.iterations = static_cast<int>(lm.iterations());
  // Levenberg-Marquardt only ever lowers the cost; guard against a failed start.
  return fit.rms <= start->rms + 1e-12 ? fit : start.value();
}

}  // namespace ctab
