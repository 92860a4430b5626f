// Circle fits on known circles (full and partial arcs, with noise), the edge points
// of a rasterised ball, and the bearing of the fitted centre.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/ball_measurement.h"
#include "ctab/circle_fit.h"

namespace ctab {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Point2> arc(Point2 c, double r, double from, double span, int n, double noise,
                        std::mt19937& rng) {
  std::normal_distribution<double> e(0, noise);
  std::vector<Point2> points;
  for (int i = 0; i < n; ++i) {
    const double a = from + span * i / (n - 1);
    const double rr = r + (noise > 0 ? e(rng) : 0);
    points.push_back({c.x + rr * std::cos(a), c.y + rr * std::sin(a)});
  }
  return points;
}

TEST(CircleFit, ExactPointsGiveTheCircle) {
  std::mt19937 rng(1);
  for (double span : {2 * kPi, kPi, kPi / 2}) {
    const auto points = arc({37.25, -12.5}, 9.75, 0.3, span, 25, 0, rng);
    for (auto fit : {fitCircleAlgebraic(points), fitCircle(points)}) {
      ASSERT_TRUE(fit.ok());
      EXPECT_NEAR(fit->centre.x, 37.25, 1e-9);
      EXPECT_NEAR(fit->centre.y, -12.5, 1e-9);
      EXPECT_NEAR(fit->radius, 9.75, 1e-9);
      EXPECT_LT(fit->rms, 1e-9);
    }
  }
}

TEST(CircleFit, AQuarterArcWithNoiseIsEnough) {
  // 200 random circles, a quarter of each seen with 0.3 px noise: the geometric fit
  // finds the centre to a fraction of a pixel, and better than Kåsa's on average
  // (the algebraic fit shrinks circles seen on short arcs).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-50, 50), rad(6, 30), start(0, 2 * kPi);
  double sumGeometric = 0, sumAlgebraic = 0, worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Point2 c{pos(rng), pos(rng)};
    const double r = rad(rng);
    const auto points = arc(c, r, start(rng), kPi / 2, 40, 0.3, rng);
    auto g = fitCircle(points);
    auto a = fitCircleAlgebraic(points);
    ASSERT_TRUE(g.ok() && a.ok());
    const double eg = std::hypot(g->centre.x - c.x, g->centre.y - c.y);
    sumGeometric += eg;
    sumAlgebraic += std::hypot(a->centre.x - c.x, a->centre.y - c.y);
    worst = std::max(worst, eg);
    EXPECT_LE(g->rms, a->rms + 1e-12);  // never worse than its start
    EXPECT_NEAR(g->rms, 0.3, 0.12);
  }
  EXPECT_LT(sumGeometric / 200, 1.0);
  EXPECT_LT(worst, 4.0);
  EXPECT_LT(sumGeometric, sumAlgebraic);
}

TEST(CircleFit, DegenerateInputIsAnError) {
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 1}}).ok());
  auto line = fitCircle({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  ASSERT_FALSE(line.ok());
  EXPECT_NE(line.error().message.find("line"), std::string::npos);
  EXPECT_FALSE(fitCircle({{0, 0}, {1, 0}, {std::nan(""), 1}}).ok());
}

// A disc of class 1 rasterised into a class image, with its blob record.
struct Disc {
  ClassImage image;
  Blob blob;
};
Disc disc(int w, int h, Point2 c, double r) {
  Disc d{ClassImage(w, h), {}};
  d.blob.cls = 1;
  d.blob.x0 = w;
  d.blob.y0 = h;
  d.blob.x1 = d.blob.y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (std::hypot(x - c.x, y - c.y) <= r) {
        d.image.at(x, y) = 1;
        ++d.blob.area;
        d.blob.x0 = std::min(d.blob.x0, x);
        d.blob.y0 = std::min(d.blob.y0, y);
        d.blob.x1 = std::max(d.blob.x1, x);
        d.blob.y1 = std::max(d.blob.y1, y);
      }
  return d;
}

TEST(BallMeasurement, EdgePointsLieOnTheOutlineAndTheFitFindsTheBall) {
  const Point2 c{60.3, 41.7};
  Disc d = disc(120, 90, c, 12.4);
  // A second blob of the same class inside the ball's box corner must not count.
  d.image.at(d.blob.x0, d.blob.y0) = 1;
  const auto edges = blobEdgePoints(d.image, d.blob);
  ASSERT_GT(edges.size(), 60u);
  for (const Point2& p : edges)
    EXPECT_NEAR(std::hypot(p.x - c.x, p.y - c.y), 12.4, 0.75);
  auto fit = fitCircle(edges);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->centre.x, c.x, 0.1);
  EXPECT_NEAR(fit->centre.y, c.y, 0.1);
  EXPECT_NEAR(fit->radius, 12.4, 0.3);
}

TEST(BallMeasurement, ABallCutByTheBorderHasNoEdgeThere) {
  const Point2 c{4.0, 30.0};  // a third of the ball beyond the left border
  Disc d = disc(100, 60, c, 10);
  const auto edges = blobEdgePoints(d.image, d.blob);
  for (const Point2& p : edges)
    EXPECT_GE(p.x, 0.0);  // none at x = -0.5
  auto fit = fitCircle(edges);
  ASSERT_TRUE(fit.ok());
  EXPECT_NEAR(fit->centre.x, c.x, 0.3);
  EXPECT_NEAR(fit->radius, 10, 0.5);
}

TEST(BallMeasurement, BearingAndCorrections) {
  const PinholeCamera cam{289, 160, 120, 320, 240};
  EXPECT_NEAR(bearingOf({160, 50}, cam), 0, 1e-15);
  EXPECT_NEAR(bearingOf({160 - 289, 0}, cam), kPi / 4, 1e-12);  // left is positive
  std::mt19937 rng(3);
  const auto edges = arc({200, 100}, 15, 0, 2 * kPi, 60, 0, rng);
  auto plain = measureBall(edges, cam, BallCorrection::None, nullptr, CompensationModel::Paper);
  ASSERT_TRUE(plain.ok());
  EXPECT_NEAR(plain->bearing, std::atan((160 - 200) / 289.0), 1e-9);
  EXPECT_FALSE(
      measureBall(edges, cam, BallCorrection::CentreAfterFit, nullptr, CompensationModel::Paper)
          .ok());
  // A pan: both corrections move the bearing the same way, by about the pan within
  // the rows' time offset.
  MotionSpec spec;
  spec.camera = cam;
  spec.rPrev = rotationFromPanTiltRoll(-0.1, 0, 0);
  const auto motion = RollingShutterMotion::create(spec).value();
  auto centre =
      measureBall(edges, cam, BallCorrection::CentreAfterFit, &motion, CompensationModel::Paper);
  auto edgesFirst =
      measureBall(edges, cam, BallCorrection::EdgesBeforeFit, &motion, CompensationModel::Paper);
  ASSERT_TRUE(centre.ok() && edgesFirst.ok());
  const double expected = plain->bearing - motion.rowOffset(100) * motion.alpha();
  EXPECT_NEAR(centre->bearing, expected, 1e-9);
  EXPECT_NEAR(edgesFirst->bearing, expected, 2e-3);
}

}  // namespace
}  // namespace ctab
