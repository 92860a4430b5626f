// The experiment's world and camera: a level camera on a head that pans back and
// forth across a static orange ball, each image row exposed at its own time.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "ctab/rolling_shutter_experiment.h"

namespace ctab {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

// Camera noise from integers only (a sum of four uniform draws, nearly normal), so
// that a seed gives the same frames with any standard library.
class FrameNoise {
 public:
  explicit FrameNoise(std::uint64_t seed) : rng_(seed) {}
  /// Approximately normal with standard deviation sigma.
  double operator()(double sigma) {
    std::int64_t sum = 0;
    for (int i = 0; i < 4; ++i)
      sum += static_cast<std::int64_t>(rng_() >> 40) - (1LL << 23);
    // Each draw has variance (2^24)^2 / 12; four of them: (2^24)^2 / 3.
    return sigma * static_cast<double>(sum) / (16777216.0 / std::sqrt(3.0));
  }

 private:
  std::mt19937_64 rng_;
};

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

double headPan(const RollingShutterExperimentParams& p, bool withStop, double t) {
  const double a = p.sweepDeg / 2 * kDeg, w = p.panRateDegPerS * kDeg;
  const double half = a / w;  // seconds from one end to the middle
  const double stop = withStop ? p.stopSeconds : 0;
  const double sweep = 2 * half + stop;
  const int i = std::clamp(static_cast<int>(std::floor(t / sweep)), 0, std::max(0, p.sweeps - 1));
  const double tau = std::clamp(t - i * sweep, 0.0, sweep);
  const double dir = i % 2 == 0 ? 1 : -1;  // even sweeps turn left, from -a to +a
  double offset;                           // progress from the sweep's start, radians
  if (tau <= half)
    offset = w * tau;
  else if (tau <= half + stop)
    offset = a;
  else
    offset = a + w * (tau - half - stop);
  return dir * (offset - a);
}

Eigen::Matrix3d cameraOrientation(const RollingShutterExperimentParams& p, double pan) {
  return rotationFromPanTiltRoll(pan, p.cameraTiltDeg * kDeg, 0);
}

YcbcrImage renderRollingShutterFrame(const RollingShutterExperimentParams& p, bool withStop,
                                     double time, std::uint64_t frameSeed) {
  const PinholeCamera& cam = p.camera;
  YcbcrImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.pixels.resize(static_cast<std::size_t>(cam.width) * cam.height * 3);
  FrameNoise noise(frameSeed);
  const double elevation = p.ballElevationDeg * kDeg;
  const Eigen::Vector3d ball =
      p.ballDistance * Eigen::Vector3d(std::cos(elevation), 0, std::sin(elevation));
  const double r2 = p.ballRadius * p.ballRadius;
  const Eigen::Vector3d light =
      Eigen::Vector3d(-1, 0.3, 0.9).normalized();  // towards a lamp behind, above
  for (int y = 0; y < cam.height; ++y) {
    // Every row is exposed at its own time: the rolling shutter.
    const double rowTime = time + (double(y) / cam.height - p.refFraction) / p.frameRate;
    const Eigen::Matrix3d r = cameraOrientation(p, headPan(p, withStop, rowTime));
    for (int x = 0; x < cam.width; ++x) {
      double yy = 0, cb = 0, cr = 0;
      for (int s = 0; s < 4; ++s) {  // 2x2 samples: the edge of the ball is anti-aliased
        const double sx = x + ((s & 1) ? 0.25 : -0.25), sy = y + ((s & 2) ? 0.25 : -0.25);
        const Eigen::Vector3d dir =
            (r * Eigen::Vector3d(1, (cam.cx - sx) / cam.f, (cam.cy - sy) / cam.f)).normalized();
        const double along = dir.dot(ball);
        const double miss2 = ball.squaredNorm() - along * along;
        if (along > 0 && miss2 < r2) {
          const Eigen::Vector3d hit = dir * (along - std::sqrt(r2 - miss2));
          const double shade = 0.3 + 0.7 * std::max(0.0, (hit - ball).normalized().dot(light));
          yy += 60 + 120 * shade;
          cb += 62;
          cr += 190;
        } else {  // the green field
          yy += 95;
          cb += 78;
          cr += 62;
        }
      }
      std::uint8_t* px = &img.pixels[(static_cast<std::size_t>(y) * cam.width + x) * 3];
      px[0] = toByte(yy / 4 + noise(4 * p.noise));
      px[1] = toByte(cb / 4 + noise(3 * p.noise));
      px[2] = toByte(cr / 4 + noise(3 * p.noise));
    }
  }
  return img;
}

}  // namespace ctab
