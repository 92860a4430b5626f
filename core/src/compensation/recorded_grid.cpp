// The recorded position of every corrected pixel, for remapping whole frames: the
// per-point inverse made cheap by what neighbouring pixels share.
#include <Eigen/Geometry>  // cross products
#include <cmath>

#include "ctab/compensation.h"

#include "compensation/row_solver.h"

namespace ctab {
namespace {

constexpr float kUnmapped = -1.0f;
constexpr double kGridTolerance = 1e-4;  // pixels: far below what bilinear sampling resolves
constexpr int kGridMaxSteps = 20;

// cos and sin of phi(y) = phi0 + y * step for any real row y: a table over whole rows
// and, for the fraction of a row, the Taylor series of the small remaining angle.
class RowAngles {
 public:
  RowAngles(double phi0, double step, int height) : phi0_(phi0), step_(step), first_(-2 * height) {
    const int n = 5 * height + 1;
    cos_.resize(std::size_t(n));
    sin_.resize(std::size_t(n));
    for (int i = 0; i < n; ++i) {
      const double phi = phi0 + (first_ + i) * step;
      cos_[std::size_t(i)] = std::cos(phi);
      sin_[std::size_t(i)] = std::sin(phi);
    }
    exactFraction_ = std::abs(step) < 0.01;  // series error below 1e-14 for smaller steps
  }
  double step() const { return step_; }
  void at(double y, double& c, double& s) const {
    const double fl = std::floor(y);
    const long i = static_cast<long>(fl) - first_;
    if (!exactFraction_ || i < 0 || i >= static_cast<long>(cos_.size())) {
      const double phi = phi0_ + y * step_;
      c = std::cos(phi);
      s = std::sin(phi);
      return;
    }
    const double e = (y - fl) * step_, e2 = e * e;
    const double ce = 1 - e2 / 2 * (1 - e2 / 12), se = e * (1 - e2 / 6 * (1 - e2 / 20));
    const double c0 = cos_[std::size_t(i)], s0 = sin_[std::size_t(i)];
    c = c0 * ce - s0 * se;
    s = s0 * ce + c0 * se;
  }

 private:
  double phi0_, step_;
  long first_;
  bool exactFraction_ = false;
  std::vector<double> cos_, sin_;
};

}  // namespace

void RollingShutterMotion::recordedGrid(CompensationModel model, std::vector<float>& xs,
                                        std::vector<float>& ys) const {
  const PinholeCamera& cam = spec_.camera;
  const int w = cam.width, h = cam.height;
  xs.assign(std::size_t(w) * h, kUnmapped);
  ys.assign(std::size_t(w) * h, kUnmapped);
  if (model == CompensationModel::Paper) {
    // Equation (1)'s recorded row depends on the corrected row alone; then x has a
    // closed form, tan(atan(a) + b) = (a + tan b) / (1 - a tan b), per column.
    for (int v = 0; v < h; ++v) {
      Point2 p;
      if (!uncorrectPoint({cam.cx, double(v)}, model, p)) continue;
      const double b = rowOffset(p.y) * alpha_;
      if (!(std::abs(b) < 1.5707963267948966)) continue;
      const double tb = std::tan(b);
      for (int u = 0; u < w; ++u) {
        const double a = (cam.cx - u) / cam.f, denominator = 1 - a * tb;
        if (!(denominator > 0)) continue;
        const std::size_t i = std::size_t(v) * w + u;
        xs[i] = static_cast<float>(cam.cx - cam.f * (a + tb) / denominator);
        ys[i] = static_cast<float>(p.y);
      }
    }
    return;
  }
  // Exact: the recorded ray is Exp(d(y) Log dR) applied to the corrected ray, with y
  // its own row: a fixed point on y. Each pixel starts from the two rows above,
  // extrapolated (the map is smooth: that lands within ~1e-4 px), and takes one
  // Newton step, whose derivative comes from Rodrigues' formula; the pixels of a row
  // are independent, so the processor overlaps them. Pixels without a prediction
  // (the first rows, and after a gap) are solved one by one. Only every other row
  // and column is solved; the rest are means of their neighbours.
  const RowAngles angles(-spec_.refFraction * rowScale_ * angle_, rowScale_ * invHeight_ * angle_,
                         h);
  const double phi0 = -spec_.refFraction * rowScale_ * angle_, dphi = angles.step();
  // Every angle the grid can meet is below 0.5 rad for real motions: then a Taylor
  // series gives cos and sin to 1e-15 without a table.
  const bool smallAngles = std::abs(phi0) + 3 * h * std::abs(dphi) < 0.5;
  const double kx = axis_.x(), ky = axis_.y(), kz = axis_.z(), invF = 1 / cam.f;
  std::vector<double> above(std::size_t(w), NAN), twoAbove(std::size_t(w), NAN);
  std::vector<unsigned char> solved(static_cast<std::size_t>(w), 0);
  // One pixel solved on its own, from a start (the fall-back of the fast path).
  auto solvePixel = [&](int u, int v, double start, Point2& p) {
    const Eigen::Vector3d ray(1, (cam.cx - u) * invF, (cam.cy - v) * invF);
    const Eigen::Vector3d across = axis_.cross(ray), along = axis_ * axis_.dot(ray);
    auto recordedIfRow = [&](double row, Point2& q) {
      double cc, ss;
      angles.at(row, cc, ss);
      const Eigen::Vector3d r = ray * cc + across * ss + along * (1 - cc);
      if (!(r.x() > 1e-9)) return false;
      const double inv = 1 / r.x();
      q = {cam.cx - cam.f * r.y() * inv, cam.cy - cam.f * r.z() * inv};
      return std::isfinite(q.x) && std::isfinite(q.y);
    };
    return detail::solveRecordedRow(recordedIfRow, start, kGridTolerance, kGridMaxSteps, p);
  };
  // Even rows (and the last) are solved, extrapolating from the solved rows above;
  // an odd row between two solved ones is their mean, like the odd columns.
  auto nextSolvedRow = [h](int v) { return v + 2 < h ? v + 2 : v == h - 1 ? h : h - 1; };
  for (int v = 0; v < h; v = nextSolvedRow(v)) {
    const double rz = (cam.cy - v) * invF;
    float* rowX = &xs[std::size_t(v) * w];
    float* rowY = &ys[std::size_t(v) * w];
    std::fill(solved.begin(), solved.end(), 0);
    // Even columns (and the last) are solved; an odd one between two solved ones is
    // their mean. With the odd rows' means below, that is off by at most a few
    // thousandths of a pixel for the fastest motions tested (the map's curvature is
    // about twice the turn over the focal length), a tenth of the 1/32 px to which
    // remap's fixed-point maps round anyway.
    for (int u = 0; u < w; u += (u + 2 < w || u == w - 1) ? 2 : w - 1 - u) {
      const std::size_t k = std::size_t(u);
      const double a1 = above[k], a2 = twoAbove[k];
      if (!(std::isfinite(a1) && std::isfinite(a2))) continue;
      const double y0 = v + 2 * a1 - a2;
      const double ry = (cam.cx - u) * invF;  // the corrected ray (1, ry, rz)
      double c, sn;
      const double phi = phi0 + y0 * dphi;
      if (smallAngles) {
        const double p2 = phi * phi;
        // Multiplications by constant reciprocals: a division each would cost more
        // than the rest of the pixel. The series' error is below 1e-15 for |phi| < 0.5.
        constexpr double i2 = 1.0 / 2, i12 = 1.0 / 12, i30 = 1.0 / 30, i56 = 1.0 / 56,
                         i90 = 1.0 / 90, i132 = 1.0 / 132, i6 = 1.0 / 6, i20 = 1.0 / 20,
                         i42 = 1.0 / 42, i72 = 1.0 / 72, i110 = 1.0 / 110, i156 = 1.0 / 156;
        c = 1 -
            p2 * i2 *
                (1 - p2 * i12 * (1 - p2 * i30 * (1 - p2 * i56 * (1 - p2 * i90 * (1 - p2 * i132)))));
        sn =
            phi *
            (1 - p2 * i6 *
                     (1 - p2 * i20 *
                              (1 - p2 * i42 * (1 - p2 * i72 * (1 - p2 * i110 * (1 - p2 * i156))))));
      } else {
        angles.at(y0, c, sn);
      }
      // across = k x ray, along = k (k . ray); r = ray c + across s + along (1 - c).
      const double ax = ky * rz - kz * ry, ay = kz - kx * rz, az = kx * ry - ky;
      const double kd = kx + ky * ry + kz * rz;
      const double oc = 1 - c;
      const double rxv = c + ax * sn + kx * kd * oc, ryv = ry * c + ay * sn + ky * kd * oc,
                   rzv = rz * c + az * sn + kz * kd * oc;
      // dr/dy = (across c + (along - ray) s) dphi.
      const double dxv = (ax * c + (kx * kd - 1) * sn) * dphi,
                   dyv = (ay * c + (ky * kd - ry) * sn) * dphi,
                   dzv = (az * c + (kz * kd - rz) * sn) * dphi;
      if (!(rxv > 1e-9)) continue;
      const double inv = 1 / rxv, inv2 = inv * inv;
      const double x0 = cam.cx - cam.f * ryv * inv, yy = cam.cy - cam.f * rzv * inv;
      const double gx = -cam.f * (dyv * rxv - ryv * dxv) * inv2,
                   gy = -cam.f * (dzv * rxv - rzv * dxv) * inv2;
      const double delta = (yy - y0) / (1 - gy);
      if (!(std::abs(delta) < 0.01)) continue;
      const double px = x0 + gx * delta, py = y0 + delta;
      if (!std::isfinite(px) || !std::isfinite(py)) continue;
      rowX[u] = static_cast<float>(px);
      rowY[u] = static_cast<float>(py);
      solved[k] = 1;
      twoAbove[k] = a1;
      above[k] = py - v;
    }
    for (int u = 1; u + 1 < w; u += 2) {
      const std::size_t k = std::size_t(u);
      if (!solved[k - 1] || !solved[k + 1]) continue;
      rowX[u] = 0.5f * (rowX[u - 1] + rowX[u + 1]);
      rowY[u] = 0.5f * (rowY[u - 1] + rowY[u + 1]);
      solved[k] = 1;
      twoAbove[k] = above[k];
      above[k] = rowY[u] - v;
    }
    // The rest, one by one, each from its left neighbour's solution.
    double left = v;
    for (int u = 0; u < w; ++u) {
      const std::size_t k = std::size_t(u);
      if (solved[k]) {
        left = rowY[u];
        continue;
      }
      const double start = std::isfinite(above[k]) ? v + above[k] : left;
      Point2 p;
      twoAbove[k] = above[k];
      if (!solvePixel(u, v, start, p)) {
        above[k] = NAN;
        continue;
      }
      above[k] = p.y - v;  // the offset from the corrected row: smooth across rows
      left = p.y;
      rowX[u] = static_cast<float>(p.x);
      rowY[u] = static_cast<float>(p.y);
    }
  }
  for (int v = 1; v + 1 < h; v += 2) {
    const float *upX = &xs[std::size_t(v - 1) * w], *downX = &xs[std::size_t(v + 1) * w];
    const float *upY = &ys[std::size_t(v - 1) * w], *downY = &ys[std::size_t(v + 1) * w];
    float* rowX = &xs[std::size_t(v) * w];
    float* rowY = &ys[std::size_t(v) * w];
    for (int u = 0; u < w; ++u) {
      if (upX[u] != kUnmapped && downX[u] != kUnmapped) {
        rowX[u] = 0.5f * (upX[u] + downX[u]);
        rowY[u] = 0.5f * (upY[u] + downY[u]);
        continue;
      }
      Point2 p;
      const double start = upX[u] != kUnmapped     ? upY[u] + 1.0
                           : downX[u] != kUnmapped ? downY[u] - 1.0
                                                   : v;
      if (solvePixel(u, v, start, p)) {
        rowX[u] = static_cast<float>(p.x);
        rowY[u] = static_cast<float>(p.y);
      }
    }
  }
}

}  // namespace ctab
