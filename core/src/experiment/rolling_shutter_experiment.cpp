// Runs the bearing experiment: render, segment, fit, compare five ways of taking
// the ball's bearing.
#include "ctab/rolling_shutter_experiment.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ctab/ball_measurement.h"
#include "ctab/class_set.h"
#include "ctab/segmentation.h"

namespace ctab {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr ClassBits kOrange = 1, kGreen = 1 << 5;  // ClassSet::defaults()

// The table the experiment segments with: the ball's and the field's colours,
// generously (shading and noise), nothing else.
ColorTable experimentTable() {
  ColorTable t;
  auto fill = [&](int y0, int y1, int cb0, int cb1, int cr0, int cr1, ClassBits c) {
    for (int y = y0; y <= y1; ++y)
      for (int cb = cb0; cb <= cb1; ++cb)
        for (int cr = cr0; cr <= cr1; ++cr)
          (void)t.setCell(cellIndex(CellCoord{y, cb, cr}), c);
  };
  fill(8, 60, 8, 24, 40, 56, kOrange);  // Y 32-243, Cb 32-99, Cr 160-227
  fill(14, 34, 12, 26, 8, 24, kGreen);  // Y 56-139, Cb 48-107, Cr 32-99
  return t;
}

// The ball's bearing in the world: the azimuth of the centre pixel's ray, turned by
// the camera's orientation at the reference time. For a level camera that is the
// pan plus atan((cx - x) / f).
double worldBearingDeg(const MotionSpec& spec, Point2 centre) {
  const PinholeCamera& c = spec.camera;
  const Eigen::Vector3d w =
      spec.rCur * Eigen::Vector3d(1, (c.cx - centre.x) / c.f, (c.cy - centre.y) / c.f);
  return std::atan2(w.y(), w.x()) / kDeg;
}

ExperimentRun runMotion(const RollingShutterExperimentParams& p, bool withStop) {
  ExperimentRun run;
  run.motion = withStop ? "stop" : "no-stop";
  const ColorTable table = experimentTable();
  Segmenter segmenter;
  Segmentation seg;
  const double a = p.sweepDeg / 2 * kDeg, w = p.panRateDegPerS * kDeg;
  const double total = p.sweeps * (2 * a / w + (withStop ? p.stopSeconds : 0));
  const double dt = 1.0 / p.frameRate;
  // The first frame's phase against the head's motion comes from the seed.
  const double phase = dt * static_cast<double>(p.seed % 997) / 997.0;
  std::vector<std::array<double, kBearingMethods>> errors;
  int index = 0;
  for (double t = dt + phase; t + dt * (1 - p.refFraction) <= total; t += dt, ++index) {
    ExperimentFrame f;
    f.frame = index;
    f.time = t;
    f.panDeg = headPan(p, withStop, t) / kDeg;
    f.panRateDegPerS =
        (headPan(p, withStop, t + 1e-6) - headPan(p, withStop, t - 1e-6)) / 2e-6 / kDeg;
    f.trueBearingDeg = 0;  // the ball lies straight ahead of the head's middle position
    const YcbcrImage img = renderRollingShutterFrame(
        p, withStop, t, p.seed * 1000003 + std::uint64_t(index) * 7919 + (withStop ? 1 : 2));
    if (!segmenter.segment(img.view(), table, seg)) continue;
    // The largest orange blob, wholly inside the image.
    const Blob* ball = nullptr;
    for (const Blob& b : seg.blobs)
      if (b.cls == kOrange && (!ball || b.area > ball->area)) ball = &b;
    if (ball && ball->area >= 30 && ball->x0 > 0 && ball->y0 > 0 && ball->x1 < p.camera.width - 1 &&
        ball->y1 < p.camera.height - 1) {
      ClassImage resolved;
      renderRuns(seg.runs, seg.width, seg.height, resolved);
      const std::vector<Point2> edges = blobEdgePoints(resolved, *ball);
      MotionSpec spec;
      spec.camera = p.camera;
      // The joint angles are measured exactly, at the reference row and a frame earlier.
      spec.rCur = cameraOrientation(p, headPan(p, withStop, t));
      spec.rPrev = cameraOrientation(p, headPan(p, withStop, t - dt));
      spec.dt = dt;
      spec.frameRate = p.frameRate;
      spec.refFraction = p.refFraction;
      auto motion = RollingShutterMotion::create(spec);
      const struct {
        BallCorrection correction;
        CompensationModel model;
      } ways[kBearingMethods] = {{BallCorrection::None, CompensationModel::Paper},
                                 {BallCorrection::CentreAfterFit, CompensationModel::Paper},
                                 {BallCorrection::EdgesBeforeFit, CompensationModel::Paper},
                                 {BallCorrection::CentreAfterFit, CompensationModel::Exact},
                                 {BallCorrection::EdgesBeforeFit, CompensationModel::Exact}};
      bool all = motion.ok();
      for (int m = 0; m < kBearingMethods && motion.ok(); ++m) {
        auto b = measureBall(edges, p.camera, ways[m].correction, &motion.value(), ways[m].model);
        if (b.ok())
          f.bearingDeg[std::size_t(m)] = worldBearingDeg(spec, b->circle.centre);
        else
          all = false;
      }
      if (all) {
        std::array<double, kBearingMethods> e{};
        for (int m = 0; m < kBearingMethods; ++m)
          e[std::size_t(m)] = *f.bearingDeg[std::size_t(m)] - f.trueBearingDeg;
        errors.push_back(e);
      }
    }
    run.frames.push_back(f);
  }
  run.measured = static_cast<int>(errors.size());
  for (int m = 0; m < kBearingMethods; ++m) {
    const auto i = std::size_t(m);
    double sum = 0, sq = 0;
    for (const auto& e : errors)
      sum += e[i];
    const double mean = errors.empty() ? 0 : sum / double(errors.size());
    for (const auto& e : errors)
      sq += (e[i] - mean) * (e[i] - mean);
    run.meanDeg[i] = mean;
    run.stdDeg[i] = errors.size() > 1 ? std::sqrt(sq / double(errors.size() - 1)) : 0;
  }
  return run;
}

}  // namespace

const char* methodName(BearingMethod method) {
  switch (method) {
    case BearingMethod::None:
      return "none";
    case BearingMethod::CentrePaper:
      return "centre-paper";
    case BearingMethod::EdgesPaper:
      return "edges-paper";
    case BearingMethod::CentreExact:
      return "centre-exact";
    case BearingMethod::EdgesExact:
      return "edges-exact";
  }
  return "?";
}

Result<ExperimentResult> runRollingShutterExperiment(const RollingShutterExperimentParams& p) {
  if (!(std::isfinite(p.panRateDegPerS) && p.panRateDegPerS > 0 && p.panRateDegPerS <= 3000))
    return Error{"experiment: the pan rate must be in (0, 3000] deg/s"};
  if (!(p.sweepDeg > 0 && p.sweepDeg < 340) || p.sweeps < 1 || !(p.stopSeconds >= 0) ||
      !(p.noise >= 0))
    return Error{"experiment: bad sweep, stop or noise"};
  MotionSpec check;
  check.camera = p.camera;
  check.frameRate = p.frameRate;
  check.refFraction = p.refFraction;
  if (auto m = RollingShutterMotion::create(check); !m) return m.error();
  ExperimentResult result;
  result.params = p;
  result.withStop = runMotion(p, true);
  result.withoutStop = runMotion(p, false);
  if (result.withStop.measured < 2 || result.withoutStop.measured < 2)
    return Error{"experiment: the ball was measured in fewer than 2 frames"};
  return result;
}

}  // namespace ctab
