// Rolling-shutter compensation against a simulated turning camera (the spec's "what
// works means"), by hand for each formula, and every bad parameter.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/compensation.h"

#include "rolling_shutter_reference.h"

namespace ctab {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

PinholeCamera naoCamera() {
  return PinholeCamera{289, 160, 120, 320, 240};
}

test::TurningCamera turning(const Eigen::Vector3d& ratesDegPerS,
                            const Eigen::Matrix3d& rRef = Eigen::Matrix3d::Identity()) {
  test::TurningCamera cam;
  cam.camera = naoCamera();
  cam.rRef = rRef;
  cam.bodyRate = ratesDegPerS * kDeg;
  return cam;
}

RollingShutterMotion motionOf(const test::TurningCamera& cam, double dt = 1.0 / 30) {
  auto m = RollingShutterMotion::create(cam.motion(dt));
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.value();
}

// Every pixel of a grid over the image as seen at the reference time, recorded.
struct Sample {
  Point2 truth, recorded;
};
std::vector<Sample> samples(const test::TurningCamera& cam, int step = 16) {
  std::vector<Sample> out;
  for (int y = 0; y <= cam.camera.height; y += step)
    for (int x = 0; x <= cam.camera.width; x += step) {
      const Point2 truth{double(x), double(y)};
      auto rec = cam.recorded(cam.worldDirection(truth));
      if (rec) out.push_back({truth, *rec});
    }
  return out;
}

TEST(Compensation, PaperModelMakesXExactForAPurePanAtAnyRate) {
  for (double rate : {-600.0, -300.0, 30.0, 100.0, 300.0, 600.0}) {
    const auto cam = turning({0, 0, rate});
    const auto motion = motionOf(cam);
    // A pan left (rate > 0) has alpha = -rate * dt.
    EXPECT_NEAR(motion.alpha(), -rate * kDeg / 30, 1e-12);
    for (const Sample& s : samples(cam)) {
      auto c = motion.correct(s.recorded, CompensationModel::Paper);
      ASSERT_TRUE(c.ok());
      EXPECT_NEAR(c->x, s.truth.x, 1e-6)
          << "rate " << rate << " at " << s.truth.x << "," << s.truth.y;
    }
  }
}

TEST(Compensation, PaperModelMakesYExactForAPureTiltAtAnyRate) {
  for (double rate : {-300.0, -50.0, 80.0, 300.0}) {
    const auto cam = turning({0, rate, 0});
    const auto motion = motionOf(cam);
    for (const Sample& s : samples(cam)) {
      auto c = motion.correct(s.recorded, CompensationModel::Paper);
      ASSERT_TRUE(c.ok());
      EXPECT_NEAR(c->y, s.truth.y, 1e-6) << "rate " << rate;
    }
  }
}

TEST(Compensation, TheSpecsFiguresForA300DegreePanOfTheNaoCamera) {
  // shared/spec/compensation.md: recorded up to 41 px off, mean 16 px in x; after
  // equation (1) x exact and the vertical error at most 5 px, mean 0.7 px. Those
  // figures come from a coarse grid of static points: here the centres of an 8x6
  // grid of 40-px cells, those the camera records inside the image. (Every pixel of
  // the recorded image gives 54 px, 17.5 px, 10.5 px and 1.05 px: the corners turn
  // furthest.)
  const auto cam = turning({0, 0, 300});
  const auto motion = motionOf(cam);
  double maxOff = 0, sumOffX = 0, maxLeftX = 0, maxLeftY = 0, sumLeftY = 0;
  int n = 0;
  for (int y = 20; y < 240; y += 40)
    for (int x = 20; x < 320; x += 40) {
      const Point2 truth{double(x), double(y)};
      const Point2 rec = cam.recorded(cam.worldDirection(truth)).value();
      if (rec.x < 0 || rec.x >= 320 || rec.y < 0 || rec.y >= 240) continue;
      ++n;
      maxOff = std::max(maxOff, std::hypot(rec.x - truth.x, rec.y - truth.y));
      sumOffX += std::abs(rec.x - truth.x);
      const Point2 c = motion.correct(rec, CompensationModel::Paper).value();
      maxLeftX = std::max(maxLeftX, std::abs(c.x - truth.x));
      maxLeftY = std::max(maxLeftY, std::abs(c.y - truth.y));
      sumLeftY += std::abs(c.y - truth.y);
    }
  ASSERT_GT(n, 40);
  EXPECT_NEAR(maxOff, 41, 1.0);
  EXPECT_NEAR(sumOffX / n, 16, 0.5);
  EXPECT_LT(maxLeftX, 1e-6);
  EXPECT_NEAR(maxLeftY, 5, 0.3);
  EXPECT_NEAR(sumLeftY / n, 0.7, 0.2);
}

TEST(Compensation, ExactModelIsExactForAnyConstantRotationRollIncluded) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rate(-400, 400), angle(-0.6, 0.6);
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Matrix3d rRef = rotationFromPanTiltRoll(angle(rng), angle(rng), angle(rng));
    const auto cam = turning({rate(rng), rate(rng), rate(rng)}, rRef);
    for (double dt : {1.0 / 30, 2.0 / 30, 0.01}) {
      const auto motion = motionOf(cam, dt);
      for (const Sample& s : samples(cam, 32)) {
        auto c = motion.correct(s.recorded, CompensationModel::Exact);
        ASSERT_TRUE(c.ok());
        EXPECT_NEAR(c->x, s.truth.x, 1e-6);
        EXPECT_NEAR(c->y, s.truth.y, 1e-6);
      }
    }
  }
}

TEST(Compensation, UncorrectInvertsCorrectForRealMotions) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rate(-300, 300), angle(-0.5, 0.5);
  std::uniform_real_distribution<double> px(-40, 360), py(-30, 270);
  for (int trial = 0; trial < 30; ++trial) {
    const auto cam = turning({rate(rng), rate(rng), rate(rng)},
                             rotationFromPanTiltRoll(angle(rng), angle(rng), angle(rng)));
    const auto motion = motionOf(cam);
    for (CompensationModel model : {CompensationModel::Paper, CompensationModel::Exact})
      for (int i = 0; i < 50; ++i) {
        const Point2 p{px(rng), py(rng)};
        auto c = motion.correct(p, model);
        ASSERT_TRUE(c.ok());
        auto back = motion.uncorrect(c.value(), model);
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_NEAR(back->x, p.x, 1e-6);
        EXPECT_NEAR(back->y, p.y, 1e-6);
      }
  }
}

TEST(Compensation, ListsAreCorrectedInOrderLikeSinglePoints) {
  const auto motion = motionOf(turning({40, -120, 250}));
  std::vector<Point2> points{{0, 0}, {319, 239}, {160.5, 12.25}, {-5, 300}};
  const auto original = points;
  for (CompensationModel model : {CompensationModel::Paper, CompensationModel::Exact}) {
    points = original;
    ASSERT_TRUE(motion.correctAll(points, model).ok());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Point2 one = motion.correct(original[i], model).value();
      EXPECT_EQ(points[i].x, one.x);
      EXPECT_EQ(points[i].y, one.y);
    }
    ASSERT_TRUE(motion.uncorrectAll(points, model).ok());
    for (std::size_t i = 0; i < points.size(); ++i)
      EXPECT_NEAR(points[i].x, original[i].x, 1e-6);
  }
}

TEST(Compensation, HandComputedPaperCase) {
  // f = 100, centre (50, 40), H = 80, dt = one frame: d(y) = y/80 - 0.75.
  // Pure yaw of -0.1 rad between the measurements (alpha = -0.1), pixel (50, 0):
  // d = -0.75, x' = 50 - 100 tan(0 - 0.075) = 50 + 100 tan(0.075) = 57.514...
  // (y stays: beta = 0, and y' = 40 + 100 tan(atan(-0.4)) = 0).
  MotionSpec spec;
  spec.camera = {100, 50, 40, 100, 80};
  spec.rCur = Eigen::Matrix3d::Identity();
  spec.rPrev = rotationFromPanTiltRoll(-0.1, 0, 0);
  auto motion = RollingShutterMotion::create(spec);
  ASSERT_TRUE(motion.ok());
  EXPECT_NEAR(motion->alpha(), -0.1, 1e-15);
  EXPECT_NEAR(motion->rowOffset(0), -0.75, 1e-15);
  const Point2 c = motion->correct({50, 0}, CompensationModel::Paper).value();
  EXPECT_NEAR(c.x, 50 + 100 * std::tan(0.075), 1e-9);
  EXPECT_NEAR(c.y, 0, 1e-9);
  // Off-centre: x = 70, d = -0.75: x' = 50 - 100 tan(atan(-0.2) - 0.075).
  const Point2 c2 = motion->correct({70, 0}, CompensationModel::Paper).value();
  EXPECT_NEAR(c2.x, 50 - 100 * std::tan(std::atan(-0.2) - 0.075), 1e-9);
  // The reference row (y = 60, d = 0) is left as it is.
  const Point2 c3 = motion->correct({12, 60}, CompensationModel::Paper).value();
  EXPECT_NEAR(c3.x, 12, 1e-12);
  EXPECT_NEAR(c3.y, 60, 1e-12);
}

TEST(Compensation, HandComputedExactCase) {
  // A pure roll of 0.2 rad between the measurements, about the optical axis:
  // Log dR = (0.2, 0, 0). Row y = 0 has d = -0.75, so its ray turns by
  // Exp(0.75 * 0.2 about x) = 0.15 rad about x: (1, a, b) -> (1, a cos - b sin,
  // a sin + b cos). The paper model leaves roll alone.
  MotionSpec spec;
  spec.camera = {100, 50, 40, 100, 80};
  spec.rCur = Eigen::Matrix3d::Identity();
  spec.rPrev = rotationFromPanTiltRoll(0, 0, 0.2);
  auto motion = RollingShutterMotion::create(spec);
  ASSERT_TRUE(motion.ok());
  EXPECT_NEAR(motion->rotationVector().x(), 0.2, 1e-12);
  const double a = (50 - 80.0) / 100, b = (40 - 0.0) / 100, t = 0.15;
  const Point2 c = motion->correct({80, 0}, CompensationModel::Exact).value();
  EXPECT_NEAR(c.x, 50 - 100 * (a * std::cos(t) - b * std::sin(t)), 1e-9);
  EXPECT_NEAR(c.y, 40 - 100 * (a * std::sin(t) + b * std::cos(t)), 1e-9);
  const Point2 p = motion->correct({80, 0}, CompensationModel::Paper).value();
  EXPECT_NEAR(p.x, 80, 1e-9);
  EXPECT_NEAR(p.y, 0, 1e-9);
}

TEST(Compensation, PanTiltRollAnglesFollowTheSpecsConventions) {
  // Pan > 0 turns the optical axis left (+y), tilt > 0 looks down (-z).
  const Eigen::Vector3d left = rotationFromPanTiltRoll(0.3, 0, 0) * Eigen::Vector3d::UnitX();
  EXPECT_GT(left.y(), 0.29);
  const Eigen::Vector3d down = rotationFromPanTiltRoll(0, 0.3, 0) * Eigen::Vector3d::UnitX();
  EXPECT_LT(down.z(), -0.29);
  // And alpha, beta are the yaw and pitch of dR = R_cur^-1 R_prev.
  MotionSpec spec;
  spec.camera = naoCamera();
  spec.rCur = rotationFromPanTiltRoll(0.2, 0.1, 0);
  spec.rPrev = rotationFromPanTiltRoll(0.25, 0.1, 0);
  auto motion = RollingShutterMotion::create(spec);
  ASSERT_TRUE(motion.ok());
  EXPECT_NEAR(motion->alpha(), 0.05, 1e-3);
}

MotionSpec validSpec() {
  MotionSpec spec;
  spec.camera = naoCamera();
  spec.rPrev = rotationFromPanTiltRoll(0.1, 0, 0);
  return spec;
}

void expectRejected(const MotionSpec& spec, const std::string& mentions) {
  auto m = RollingShutterMotion::create(spec);
  ASSERT_FALSE(m.ok()) << "accepted although " << mentions << " is bad";
  EXPECT_NE(m.error().message.find(mentions), std::string::npos) << m.error().message;
  EXPECT_EQ(m.error().message.find('\n'), std::string::npos);
}

TEST(Compensation, EveryBadParameterIsRejectedWithItsName) {
  const double nan = std::nan(""), inf = INFINITY;
  for (double f : {0.0, -1.0, nan, inf}) {
    auto s = validSpec();
    s.camera.f = f;
    expectRejected(s, "focal length");
  }
  for (auto wh : {std::pair{0, 240}, std::pair{320, -1}}) {
    auto s = validSpec();
    s.camera.width = wh.first;
    s.camera.height = wh.second;
    expectRejected(s, "width and height");
  }
  {
    auto s = validSpec();
    s.camera.cx = nan;
    expectRejected(s, "optical centre");
  }
  for (double dt : {0.0, -0.01, nan, inf}) {
    auto s = validSpec();
    s.dt = dt;
    expectRejected(s, "dt");
  }
  for (double rate : {0.0, -30.0, nan}) {
    auto s = validSpec();
    s.frameRate = rate;
    expectRejected(s, "frame rate");
  }
  for (double ref : {-0.01, 1.01, nan}) {
    auto s = validSpec();
    s.refFraction = ref;
    expectRejected(s, "reference fraction");
  }
  {
    auto s = validSpec();
    s.rPrev(0, 0) *= 1.001;  // no longer orthonormal
    expectRejected(s, "r_prev is not orthonormal");
  }
  {
    auto s = validSpec();
    s.rCur = -Eigen::Matrix3d::Identity();  // orthonormal, determinant -1
    expectRejected(s, "r_cur is not a rotation");
  }
  {
    auto s = validSpec();
    s.rCur(1, 2) = inf;
    expectRejected(s, "r_cur has a NaN");
  }
  // Within the tolerance of 1e-6 is still a rotation.
  auto s = validSpec();
  s.rCur(0, 1) += 4e-7;
  EXPECT_TRUE(RollingShutterMotion::create(s).ok());
}

TEST(Compensation, PointsItCannotMapFailWithAMessageNotANaN) {
  // Nearly half a turn of tilt within one frame: the top row's rays turn by 129
  // degrees (exact), and the paper's yaw of that rotation is 180 degrees.
  MotionSpec spec;
  spec.camera = naoCamera();
  spec.rPrev = rotationFromPanTiltRoll(0, 3.0, 0);
  auto motion = RollingShutterMotion::create(spec).value();
  for (CompensationModel model : {CompensationModel::Paper, CompensationModel::Exact}) {
    auto c = motion.correct({160, 0}, model);
    ASSERT_FALSE(c.ok()) << modelName(model) << " gave " << c->x << "," << c->y;
    EXPECT_NE(c.error().message.find("cannot correct"), std::string::npos);
    auto nan = motion.correct({std::nan(""), 3}, model);
    ASSERT_FALSE(nan.ok());
    EXPECT_NE(nan.error().message.find("NaN"), std::string::npos);
  }
  // So fast that the row iteration diverges: the inverse says so.
  spec.rPrev = rotationFromPanTiltRoll(0, 1.4, 0);
  auto wild = RollingShutterMotion::create(spec).value();
  bool anyFailed = false;
  for (double y = -3000; y <= 3000; y += 100) {
    auto r = wild.uncorrect({160, y}, CompensationModel::Paper);
    if (!r.ok()) {
      anyFailed = true;
      EXPECT_NE(r.error().message.find("cannot invert"), std::string::npos);
    } else {
      EXPECT_TRUE(std::isfinite(r->x) && std::isfinite(r->y));
    }
  }
  EXPECT_TRUE(anyFailed);
  std::vector<Point2> list{{1, 239}, {160, 0}};
  const Status s = motion.correctAll(list, CompensationModel::Exact);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("point 1"), std::string::npos);
  EXPECT_EQ(list[0].x, 1);  // unchanged on failure
  EXPECT_TRUE(motion.correct({1, 239}, CompensationModel::Exact).ok());
}

}  // namespace
}  // namespace ctab
