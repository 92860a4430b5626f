// The simulated bearing experiment: its head motion and frames, determinism, the
// ordering the paper found, and its CSV and plot.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "ctab/image_io.h"
#include "ctab/rolling_shutter_experiment.h"
#include "ctab/segmentation.h"

namespace ctab {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

RollingShutterExperimentParams quick() {
  RollingShutterExperimentParams p;
  p.sweeps = 6;  // a quarter of the default: enough frames, a fraction of the time
  return p;
}

TEST(RollingShutterExperiment, TheHeadSweepsAtItsRateAndStopsInTheMiddle) {
  const auto p = quick();
  const double half = p.sweepDeg / 2 / p.panRateDegPerS;  // seconds from an end to the middle
  EXPECT_NEAR(headPan(p, false, 0) / kDeg, -p.sweepDeg / 2, 1e-9);
  EXPECT_NEAR(headPan(p, false, half) / kDeg, 0, 1e-9);
  EXPECT_NEAR(headPan(p, false, 2 * half) / kDeg, p.sweepDeg / 2, 1e-9);
  EXPECT_NEAR(headPan(p, false, 3 * half) / kDeg, 0, 1e-9);  // and back
  // With the stop: still in the middle for stopSeconds, then on at the same rate.
  EXPECT_NEAR(headPan(p, true, half + p.stopSeconds / 2), 0, 1e-12);
  EXPECT_NEAR(headPan(p, true, half + p.stopSeconds + 0.01) / kDeg, p.panRateDegPerS * 0.01, 1e-9);
  for (double t = 0.001; t < 1; t += 0.0137) {  // continuous, never faster than the rate
    const double rate = std::abs(headPan(p, true, t + 1e-4) - headPan(p, true, t)) / 1e-4 / kDeg;
    EXPECT_LE(rate, p.panRateDegPerS + 1e-6);
  }
}

TEST(RollingShutterExperiment, AStillHeadSeesTheBallWhereThePinholeSaysInEveryRow) {
  auto p = quick();
  p.cameraTiltDeg = 0;
  p.ballElevationDeg = 0;
  p.noise = 0;
  // At the middle of a stop the head is still: no rolling-shutter distortion, and
  // the ball is centred on the optical axis.
  const double half = p.sweepDeg / 2 / p.panRateDegPerS;
  const YcbcrImage img = renderRollingShutterFrame(p, true, half + p.stopSeconds / 2, 1);
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.pixels[(std::size_t(y) * img.width + x) * 3 + 2] > 150) sx += x, sy += y, ++n;
  ASSERT_GT(n, 100);
  EXPECT_NEAR(sx / n, p.camera.cx, 0.3);
  EXPECT_NEAR(sy / n, p.camera.cy, 0.3);
  const double radius = std::sqrt(n / 3.14159265358979323846);
  EXPECT_NEAR(radius, p.camera.f * std::tan(std::asin(p.ballRadius / p.ballDistance)), 0.5);
}

TEST(RollingShutterExperiment, TheSameSeedGivesTheSameResultAnotherSeedAnother) {
  const auto a = runRollingShutterExperiment(quick());
  const auto b = runRollingShutterExperiment(quick());
  auto other = quick();
  other.seed = 2;
  const auto c = runRollingShutterExperiment(other);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (int m = 0; m < kBearingMethods; ++m) {
    EXPECT_EQ(a->withStop.stdDeg[std::size_t(m)], b->withStop.stdDeg[std::size_t(m)]);
    EXPECT_EQ(a->withoutStop.stdDeg[std::size_t(m)], b->withoutStop.stdDeg[std::size_t(m)]);
  }
  EXPECT_NE(a->withStop.stdDeg[0], c->withStop.stdDeg[0]);
}

TEST(RollingShutterExperiment, CompensationOrdersTheMethodsAsThePaperFound) {
  const auto r = runRollingShutterExperiment(quick());
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (const ExperimentRun* run : {&r->withStop, &r->withoutStop}) {
    SCOPED_TRACE(run->motion);
    ASSERT_GE(run->measured, 24);
    const auto& s = run->stdDeg;
    // Without compensation the bearing swings by degrees; compensated, far less.
    EXPECT_GT(s[0], 2.0);
    EXPECT_LT(s[1], s[0] / 4);
    EXPECT_LT(s[2], s[0] / 4);
    // The tilted camera turns about an axis that is not its own: equation (1) leaves
    // the roll part alone, the exact model does not.
    EXPECT_LT(s[3], s[1] / 3);
    EXPECT_LT(s[4], s[2] / 3);
  }
  // The stop in the middle gives still frames: a smaller spread, as in the paper
  // (3.59 against 5.54 degrees).
  EXPECT_LT(r->withStop.stdDeg[0], r->withoutStop.stdDeg[0]);
}

TEST(RollingShutterExperiment, ALevelCameraNeedsNoMoreThanThePapersModel) {
  auto p = quick();
  p.cameraTiltDeg = 0;
  p.ballElevationDeg = 0;
  const auto r = runRollingShutterExperiment(p);
  ASSERT_TRUE(r.ok());
  const auto& s = r->withoutStop.stdDeg;
  EXPECT_GT(s[0], 1.0);
  EXPECT_NEAR(s[1], s[3], 0.01);  // a pure pan: equation (1) is exact in x
  EXPECT_NEAR(s[2], s[4], 0.01);
}

TEST(RollingShutterExperiment, WritesItsCsvAndPlot) {
  const auto r = runRollingShutterExperiment(quick());
  ASSERT_TRUE(r.ok());
  const auto dir = std::filesystem::temp_directory_path() / "ctab_rs_experiment_test";
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "rs.csv").string(), png = (dir / "rs.png").string();
  ASSERT_TRUE(writeExperimentCsv(csv, r.value()).ok());
  ASSERT_TRUE(writeExperimentPlot(png, r.value()).ok());
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "motion,frame,time_s,pan_deg,pan_rate_deg_s,true_bearing_deg,none,centre-paper,"
            "edges-paper,centre-exact,edges-exact");
  std::size_t rows = 0, measured = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 10) << line;
    if (line.back() != ',') ++measured;
  }
  EXPECT_EQ(rows, r->withStop.frames.size() + r->withoutStop.frames.size());
  EXPECT_EQ(measured, std::size_t(r->withStop.measured + r->withoutStop.measured));
  auto plot = loadImageFile(png);
  ASSERT_TRUE(plot.ok());
  EXPECT_EQ(plot->view.width, 1200);
  EXPECT_EQ(plot->view.height, 900);
  std::filesystem::remove_all(dir);
}

TEST(RollingShutterExperiment, BadParametersAreRefused) {
  auto p = quick();
  p.panRateDegPerS = 0;
  EXPECT_FALSE(runRollingShutterExperiment(p).ok());
  p = quick();
  p.camera.f = -1;
  auto r = runRollingShutterExperiment(p);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("focal length"), std::string::npos);
}

}  // namespace
}  // namespace ctab
