#include "ctab/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ctab {
namespace {

// Bits of ClassSet::defaults().
constexpr ClassBits kOrange = 1, kYellow = 2, kSkyblue = 4, kRed = 8, kBlue = 16, kGreen = 32,
                    kWhite = 64;

// SplitMix64: small, fast and the same everywhere (unlike std::*_distribution).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x1234567ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  /// Approximately standard normal: the sum of four uniforms (Irwin-Hall), rescaled.
  double gaussian() {
    return (uniform() + uniform() + uniform() + uniform() - 2.0) * 1.7320508075688772;
  }

 private:
  std::uint64_t state_;
};

struct Colour {
  double r, g, b;
  Colour operator*(double k) const { return {r * k, g * k, b * k}; }
  Colour mix(const Colour& o, double t) const {
    return {r + (o.r - r) * t, g + (o.g - g) * t, b + (o.b - b) * t};
  }
};

const Colour kFieldGreen{40, 135, 55}, kLineWhite{232, 235, 230}, kWallWhite{222, 222, 215},
    kBallOrange{240, 105, 20}, kGoalYellow{225, 205, 35}, kGoalSkyblue{55, 165, 225},
    kRobotRed{200, 30, 45}, kRobotBlue{35, 55, 185}, kRobotBody{62, 62, 68},
    kBackground{75, 72, 78};

// The scene before the camera: linear RGB (0..255) and ground truth per pixel.
struct Canvas {
  int w, h;
  std::vector<Colour> rgb;
  ClassImage truth;
  Canvas(int width, int height)
      : w(width), h(height), rgb(static_cast<std::size_t>(width) * height), truth(width, height) {}
  void set(int x, int y, const Colour& c, ClassBits cls) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    rgb[static_cast<std::size_t>(y) * w + x] = c;
    truth.at(x, y) = cls;
  }
  Colour& at(int x, int y) { return rgb[static_cast<std::size_t>(y) * w + x]; }
};

// Smooth value noise in [0, 1): random values on a grid, interpolated bilinearly.
class ValueNoise {
 public:
  ValueNoise(Random& rng, int w, int h, int cell)
      : cell_(cell), gw_(w / cell + 2), gh_(h / cell + 2) {
    grid_.resize(static_cast<std::size_t>(gw_) * gh_);
    for (double& v : grid_)
      v = rng.uniform();
  }
  double at(int x, int y) const {
    const double fx = static_cast<double>(x) / cell_, fy = static_cast<double>(y) / cell_;
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const double tx = fx - ix, ty = fy - iy;
    auto g = [&](int gx, int gy) { return grid_[static_cast<std::size_t>(gy) * gw_ + gx]; };
    const double top = g(ix, iy) * (1 - tx) + g(ix + 1, iy) * tx;
    const double bottom = g(ix, iy + 1) * (1 - tx) + g(ix + 1, iy + 1) * tx;
    return top * (1 - ty) + bottom * ty;
  }

 private:
  int cell_, gw_, gh_;
  std::vector<double> grid_;
};

bool inEllipse(double x, double y, double cx, double cy, double rx, double ry) {
  const double dx = (x - cx) / rx, dy = (y - cy) / ry;
  return dx * dx + dy * dy <= 1.0;
}

void drawEllipse(Canvas& c, double cx, double cy, double rx, double ry, const Colour& colour,
                 ClassBits cls) {
  for (int y = static_cast<int>(cy - ry) - 1; y <= static_cast<int>(cy + ry) + 1; ++y)
    for (int x = static_cast<int>(cx - rx) - 1; x <= static_cast<int>(cx + rx) + 1; ++x)
      if (inEllipse(x, y, cx, cy, rx, ry)) c.set(x, y, colour, cls);
}

void drawRect(Canvas& c, int x0, int y0, int x1, int y1, const Colour& colour, ClassBits cls) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      c.set(x, y, colour, cls);
}

void drawField(Canvas& c, Random& rng, int horizon) {
  const ValueNoise coarse(rng, c.w, c.h, 24), fine(rng, c.w, c.h, 3);
  for (int y = horizon; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      // Carpet: large patches of wear and a fine pile texture.
      const double k = 0.82 + 0.22 * coarse.at(x, y) + 0.12 * fine.at(x, y);
      c.set(x, y, kFieldGreen * k, kGreen);
    }
  // Lines, thicker towards the camera: a sideline, a centre circle and a halfway line.
  const double scale = c.h / 240.0;
  auto thickness = [&](int y) { return (1.0 + 4.0 * (y - horizon) / (c.h - horizon)) * scale; };
  const int sideline = horizon + static_cast<int>(rng.uniform(4, 14) * scale);
  for (int y = sideline; y < sideline + thickness(sideline) + 1; ++y)
    for (int x = 0; x < c.w; ++x)
      c.set(x, y, kLineWhite * rng.uniform(0.95, 1.02), kWhite);
  const double cx = rng.uniform(0.25, 0.75) * c.w,
               cy = horizon + rng.uniform(0.45, 0.7) * (c.h - horizon);
  const double rx = rng.uniform(0.25, 0.4) * c.w, ry = rx * (cy - horizon) / c.h * 1.1;
  for (int y = horizon; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) {
      const double t = thickness(y);
      const bool ring = inEllipse(x, y, cx, cy, rx + t / 2, ry + t / 2) &&
                        !inEllipse(x, y, cx, cy, rx - t / 2, ry - t / 2);
      // The halfway line: through the circle's centre, vertical in the image.
      const bool halfway = y > sideline && std::abs(x - cx) < t / 2;
      if (ring || halfway) c.set(x, y, kLineWhite * rng.uniform(0.95, 1.02), kWhite);
    }
}

void drawBackground(Canvas& c, Random& rng, int horizon) {
  const int wallTop = static_cast<int>(horizon * rng.uniform(0.2, 0.45));
  const ValueNoise stains(rng, c.w, c.h, 16);
  for (int y = 0; y < horizon; ++y)
    for (int x = 0; x < c.w; ++x) {
      if (y < wallTop)
        c.set(x, y, kBackground * (0.8 + 0.3 * stains.at(x, y)), 0);
      else
        c.set(x, y, kWallWhite * (0.93 + 0.08 * stains.at(x, y)), kWhite);
    }
}

void drawGoal(Canvas& c, Random& rng, int horizon) {
  const bool yellow = rng.uniform() < 0.5;
  const Colour colour = yellow ? kGoalYellow : kGoalSkyblue;
  const ClassBits cls = yellow ? kYellow : kSkyblue;
  const double scale = c.h / 240.0;
  const int w = static_cast<int>(rng.uniform(50, 90) * scale),
            h = static_cast<int>(rng.uniform(24, 36) * scale);
  const int x0 =
      rng.uniform() < 0.5 ? rng.integer(-w / 3, c.w / 4) : rng.integer(c.w / 2, c.w - w / 2);
  drawRect(c, x0, horizon - h, x0 + w, horizon + 2, colour, cls);
  // The inside of the goal is in shade: darker, still the goal's colour.
  drawRect(c, x0 + w / 8, horizon - h + h / 5, x0 + w - w / 8, horizon + 1, colour * 0.62, cls);
}

void drawRobot(Canvas& c, Random& rng, int horizon, bool red) {
  const double scale = c.h / 240.0;
  const double y = rng.uniform(horizon + 10 * scale, c.h - 25 * scale);
  const double size = (10 + 30 * (y - horizon) / (c.h - horizon)) * scale;
  const double x = rng.uniform(size, c.w - size);
  drawEllipse(c, x, y, size * 1.3, size * 0.75, kRobotBody * rng.uniform(0.85, 1.1), 0);
  drawEllipse(c, x, y - size * 0.8, size * 0.55, size * 0.45, kRobotBody * 1.15, 0);  // head
  const Colour uniform = red ? kRobotRed : kRobotBlue;
  drawEllipse(c, x - size * 0.45, y - size * 0.1, size * 0.45, size * 0.35, uniform,
              red ? kRed : kBlue);
  drawEllipse(c, x + size * 0.5, y + size * 0.05, size * 0.4, size * 0.3, uniform * 0.9,
              red ? kRed : kBlue);
}

// A shaded sphere lit from the upper left, with a highlight, and its shadow.
void drawBall(Canvas& c, Random& rng, int horizon) {
  const double scale = c.h / 240.0;
  const double cy = rng.uniform(horizon + 15 * scale, c.h - 12 * scale);
  const double r = (6 + 14 * (cy - horizon) / (c.h - horizon)) * scale;
  const double cx = rng.uniform(r + 2, c.w - r - 2);
  for (int y = static_cast<int>(cy + r * 0.2); y <= static_cast<int>(cy + r * 1.25); ++y)
    for (int x = static_cast<int>(cx - r * 1.3); x <= static_cast<int>(cx + r * 1.5); ++x)
      if (inEllipse(x, y, cx + r * 0.25, cy + r * 0.8, r * 1.25, r * 0.45) && y >= horizon)
        c.at(std::clamp(x, 0, c.w - 1), std::clamp(y, 0, c.h - 1)) =
            c.at(std::clamp(x, 0, c.w - 1), std::clamp(y, 0, c.h - 1)) * 0.55;
  const double lx = -0.5, ly = -0.6, lz = 0.62;  // light direction, normalised
  for (int y = static_cast<int>(cy - r) - 1; y <= static_cast<int>(cy + r) + 1; ++y)
    for (int x = static_cast<int>(cx - r) - 1; x <= static_cast<int>(cx + r) + 1; ++x) {
      const double nx = (x - cx) / r, ny = (y - cy) / r, d2 = nx * nx + ny * ny;
      if (d2 > 1.0) continue;
      const double nz = std::sqrt(1.0 - d2);
      const double diffuse = std::max(0.0, nx * lx + ny * ly + nz * lz);
      Colour colour = kBallOrange * (0.45 + 0.7 * diffuse);
      // Specular highlight: towards white where the normal meets the half vector.
      const double hx = lx, hy = ly, hz = lz + 1.0, hn = std::sqrt(hx * hx + hy * hy + hz * hz);
      const double spec = std::max(0.0, (nx * hx + ny * hy + nz * hz) / hn);
      const double s2 = spec * spec, s4 = s2 * s2, s8 = s4 * s4;
      colour = colour.mix(Colour{255, 250, 240}, std::min(1.0, 1.3 * s8 * s4));
      c.set(x, y, colour, kOrange);
    }
}

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::clamp(v + 0.5, 0.0, 255.0));
}

// A separable blur over one YCbCr channel: kernel (1, k, 1) / (k + 2) in x and y.
void blurChannel(std::vector<double>& plane, int w, int h, double strength) {
  if (strength <= 0) return;
  const double side = std::min(1.0, strength) * 0.5, centre = 1.0 - 2 * side;
  std::vector<double> tmp(plane.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      tmp[i] = centre * plane[i] + side * plane[i - (x > 0)] + side * plane[i + (x + 1 < w)];
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const std::size_t up = y > 0 ? i - w : i, down = y + 1 < h ? i + w : i;
      plane[i] = centre * tmp[i] + side * tmp[up] + side * tmp[down];
    }
}

}  // namespace

RenderedScene renderScene(const SceneParams& p) {
  Random rng(p.seed);
  Canvas canvas(p.width, p.height);
  const int horizon = static_cast<int>(p.height * rng.uniform(0.28, 0.42));
  drawBackground(canvas, rng, horizon);
  drawField(canvas, rng, horizon);
  drawGoal(canvas, rng, horizon);
  const int robots = rng.integer(1, 3);
  for (int i = 0; i < robots; ++i)
    drawRobot(canvas, rng, horizon, rng.uniform() < 0.5);
  drawBall(canvas, rng, horizon);

  // Uneven light: a gradient of brightness across the frame.
  const double gx = rng.uniform(-0.18, 0.18) * p.unevenLight,
               gy = rng.uniform(-0.12, 0.12) * p.unevenLight;
  const int w = p.width, h = p.height;
  std::vector<double> planes[3];
  for (auto& plane : planes)
    plane.resize(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double k = 1.0 + gx * (2.0 * x / w - 1.0) + gy * (2.0 * y / h - 1.0);
      const Colour c = canvas.at(x, y) * k;
      std::uint8_t ycc[3];
      rgbToYcbcr(toByte(c.r), toByte(c.g), toByte(c.b), ycc);
      for (int ch = 0; ch < 3; ++ch)
        planes[ch][static_cast<std::size_t>(y) * w + x] = ycc[ch];
    }
  // The camera, in YCbCr: lens blur, vignetting with bluish corners, sensor noise.
  for (auto& plane : planes)
    blurChannel(plane, w, h, p.blur);
  RenderedScene out;
  out.image.width = w;
  out.image.height = h;
  out.image.pixels.resize(static_cast<std::size_t>(w) * h * 3);
  const double halfDiagonal2 = (w * w + h * h) / 4.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const double dx = x - w / 2.0, dy = y - h / 2.0, r2 = (dx * dx + dy * dy) / halfDiagonal2;
      const double v = p.vignetting * r2 * r2;
      const double Y = planes[0][i] * (1.0 - 0.35 * v) + 4.0 * p.noise * rng.gaussian();
      const double cb = planes[1][i] + 22.0 * v + 2.5 * p.noise * rng.gaussian();
      const double cr = planes[2][i] - 6.0 * v + 2.5 * p.noise * rng.gaussian();
      std::uint8_t* px = &out.image.pixels[i * 3];
      px[0] = toByte(Y);
      px[1] = toByte(cb);
      px[2] = toByte(cr);
    }
  out.truth = canvas.truth;

  // Rolling shutter: each row recorded a little later, while the camera pans.
  if (p.rollingShutter != 0) {
    const YcbcrImage src = out.image;
    const ClassImage truth = out.truth;
    for (int y = 0; y < h; ++y) {
      const int shift =
          static_cast<int>(p.rollingShutter * y / h + (p.rollingShutter >= 0 ? 0.5 : -0.5));
      for (int x = 0; x < w; ++x) {
        const int sx = std::clamp(x - shift, 0, w - 1);
        std::copy_n(&src.pixels[(static_cast<std::size_t>(y) * w + sx) * 3], 3,
                    &out.image.pixels[(static_cast<std::size_t>(y) * w + x) * 3]);
        out.truth.at(x, y) = truth.at(sx, y);
      }
    }
  }
  return out;
}

}  // namespace ctab
