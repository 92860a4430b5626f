// Whole-frame correction: the grid of recorded positions against the per-point
// inverse, and a warped rolling-shutter frame against the frame a still camera sees.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/correction_warp.h"
#include "ctab/rolling_shutter_experiment.h"

namespace ctab {
namespace {

TEST(CorrectionWarp, TheGridIsThePerPointInverseAtEveryPixel) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-0.3, 0.3), rate(-0.2, 0.2);
  for (int trial = 0; trial < 6; ++trial) {
    MotionSpec spec;
    spec.camera = {500, 319.5, 239.5, 640, 480};
    const double pan = angle(rng), tilt = angle(rng), roll = angle(rng);
    spec.rCur = rotationFromPanTiltRoll(pan, tilt, roll);
    spec.rPrev = rotationFromPanTiltRoll(pan + rate(rng), tilt + rate(rng), roll + rate(rng) / 2);
    const auto motion = RollingShutterMotion::create(spec).value();
    for (CompensationModel model : {CompensationModel::Paper, CompensationModel::Exact}) {
      std::vector<float> xs, ys;
      motion.recordedGrid(model, xs, ys);
      ASSERT_EQ(xs.size(), std::size_t(640 * 480));
      int mapped = 0;
      for (int v = 0; v < 480; v += 7)
        for (int u = 0; u < 640; u += 5) {
          const std::size_t i = std::size_t(v) * 640 + u;
          Point2 p;
          if (motion.uncorrectPoint({double(u), double(v)}, model, p)) {
            // Where the per-point inverse has an answer, the grid has the same one.
            // To 5e-3 px where the remap reads the frame; farther out, outside too.
            if (p.x > -2 && p.x < 641 && p.y > -2 && p.y < 481) {
              EXPECT_NEAR(xs[i], p.x, 5e-3) << modelName(model) << " at " << u << "," << v;
              EXPECT_NEAR(ys[i], p.y, 5e-3) << modelName(model) << " at " << u << "," << v;
            } else {
              EXPECT_FALSE(xs[i] > -1 && xs[i] < 640 && ys[i] > -1 && ys[i] < 480) << u << "," << v;
            }
          }
          if (xs[i] == -1.0f) continue;
          // Every position in the frame that the grid gives corrects to its pixel.
          ++mapped;
          if (!(xs[i] > -2 && xs[i] < 641 && ys[i] > -2 && ys[i] < 481)) continue;
          Point2 back;
          ASSERT_TRUE(motion.correctPoint({xs[i], ys[i]}, model, back));
          EXPECT_NEAR(back.x, u, 6e-3) << modelName(model) << " at " << u << "," << v;
          EXPECT_NEAR(back.y, v, 6e-3) << modelName(model) << " at " << u << "," << v;
        }
      EXPECT_GT(mapped, 8000);
    }
  }
}

// The centroid of the ball's pixels (Cr above 150) in a frame.
Point2 ballCentroid(const YcbcrImage& img) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.pixels[(std::size_t(y) * img.width + x) * 3 + 2] > 150) sx += x, sy += y, ++n;
  return n > 0 ? Point2{sx / n, sy / n} : Point2{-1, -1};
}

TEST(CorrectionWarp, AWarpedFrameShowsTheBallWhereAStillCameraSeesIt) {
  RollingShutterExperimentParams p;
  p.noise = 0;
  const double t = 0.1;  // the head pans at 300 deg/s through pan = -20 degrees
  const YcbcrImage recorded = renderRollingShutterFrame(p, false, t, 1);
  // The same scene taken at once, at the reference time: a still head at that pan.
  RollingShutterExperimentParams still = p;
  const double pan = headPan(p, false, t);
  MotionSpec spec;
  spec.camera = p.camera;
  spec.rCur = cameraOrientation(p, pan);
  spec.rPrev = cameraOrientation(p, headPan(p, false, t - 1 / p.frameRate));
  const auto motion = RollingShutterMotion::create(spec).value();
  // Where the ball's centre is seen at the reference time, by the pinhole.
  const Eigen::Vector3d ballDir(std::cos(p.ballElevationDeg * M_PI / 180), 0,
                                std::sin(p.ballElevationDeg * M_PI / 180));
  const Eigen::Vector3d v = spec.rCur.transpose() * ballDir;
  const Point2 truth{p.camera.cx - p.camera.f * v.y() / v.x(),
                     p.camera.cy - p.camera.f * v.z() / v.x()};
  const Point2 before = ballCentroid(recorded);
  EXPECT_GT(std::hypot(before.x - truth.x, before.y - truth.y), 10);  // the shutter moved it
  for (CompensationModel model : {CompensationModel::Paper, CompensationModel::Exact}) {
    auto warp = CorrectionWarp::build(motion, model);
    ASSERT_TRUE(warp.ok());
    YcbcrImage corrected;
    ASSERT_TRUE(warp->apply(recorded.view(), corrected).ok());
    const Point2 after = ballCentroid(corrected);
    // The exact model puts it back to a fraction of a pixel; equation (1) leaves the
    // tilted camera's roll, a pixel or two.
    const double tolerance = model == CompensationModel::Exact ? 0.5 : 3.0;
    EXPECT_NEAR(after.x, truth.x, tolerance) << modelName(model);
    EXPECT_NEAR(after.y, truth.y, tolerance) << modelName(model);
  }
  (void)still;
}

TEST(CorrectionWarp, AFrameOfAnotherSizeIsRefused) {
  MotionSpec spec;
  spec.camera = {289, 160, 120, 320, 240};
  auto warp =
      CorrectionWarp::build(RollingShutterMotion::create(spec).value(), CompensationModel::Exact);
  ASSERT_TRUE(warp.ok());
  YcbcrImage small;
  small.width = 160;
  small.height = 120;
  small.pixels.assign(160 * 120 * 3, 0);
  YcbcrImage out;
  auto s = warp->apply(small.view(), out);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("160x120"), std::string::npos);
}

}  // namespace
}  // namespace ctab
