#include "ctab/lighting.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace ctab {

namespace {

constexpr double kReferenceKelvin = 6500;

// The Planckian locus's chromaticity at T kelvin: Kim et al.'s cubic spline (2002),
// valid from 1667 K to 25000 K.
std::array<double, 2> planckianXy(double t) {
  const double t2 = t * t, t3 = t2 * t;
  const double x = t <= 4000 ? -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.179910
                             : -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.240390;
  const double x2 = x * x, x3 = x2 * x;
  double y;
  if (t <= 2222)
    y = -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683;
  else if (t <= 4000)
    y = -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867;
  else
    y = 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
  return {x, y};
}

// Linear sRGB of the chromaticity at luminance 1 (IEC 61966-2-1's matrix).
std::array<double, 3> linearSrgb(std::array<double, 2> xy) {
  const double X = xy[0] / xy[1], Y = 1.0, Z = (1.0 - xy[0] - xy[1]) / xy[1];
  return {3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
          0.0557 * X - 0.2040 * Y + 1.0570 * Z};
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::uint8_t toByte(double v) {
  return static_cast<std::uint8_t>(std::min(255.0, std::max(0.0, std::floor(v + 0.5))));
}

// The three gains at each column: exposure, white balance and the column's light.
std::vector<std::array<double, 3>> columnGains(int width, const Lighting& lighting) {
  const ChannelGains wb = whiteBalanceGains(lighting.whiteBalance);
  std::vector<std::array<double, 3>> gains(static_cast<std::size_t>(width));
  for (int x = 0; x < width; ++x) {
    const double across = width > 1 ? 2.0 * x / (width - 1) - 1.0 : 0.0;
    const double g = lighting.exposure * (1.0 + lighting.gradient * across);
    gains[std::size_t(x)] = {g * wb.r, g * wb.g, g * wb.b};
  }
  return gains;
}

// One YCbCr colour to 8-bit RGB by the inverse BT.601 equations, as toRgb does.
std::array<std::uint8_t, 3> rgbOf(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  const double Y = y, u = cb - 128.0, v = cr - 128.0;
  return {toByte(Y + 1.402 * v), toByte(Y - 0.344136 * u - 0.714136 * v), toByte(Y + 1.772 * u)};
}

std::array<std::uint8_t, 3> relit(std::array<std::uint8_t, 3> rgb, const std::array<double, 3>& g) {
  return {toByte(rgb[0] * g[0]), toByte(rgb[1] * g[1]), toByte(rgb[2] * g[2])};
}

}  // namespace

std::string Lighting::describe() const {
  char text[96];
  std::snprintf(text, sizeof text, "exposure %.3g, white balance %+.0f K", exposure, whiteBalance);
  std::string out = text;
  if (gradient != 0) {
    std::snprintf(text, sizeof text, ", gradient %.3g", gradient);
    out += text;
  }
  return out;
}

Status validate(const Lighting& l) {
  if (!(l.exposure > 0 && l.exposure <= 8))
    return Error{"exposure " + number(l.exposure) + ": must be above 0 and at most 8"};
  if (!(l.whiteBalance >= -4500 && l.whiteBalance <= 15000))
    return Error{"white balance " + number(l.whiteBalance) +
                 " K: must be -4500 to 15000 K (the light from 2000 to 21500 K)"};
  if (!(l.gradient >= 0 && l.gradient < 1))
    return Error{"gradient " + number(l.gradient) + ": must be 0 to below 1"};
  return {};
}

ChannelGains whiteBalanceGains(double shiftKelvin) {
  if (shiftKelvin == 0) return {};
  const auto reference = linearSrgb(planckianXy(kReferenceKelvin));
  const auto light = linearSrgb(planckianXy(kReferenceKelvin + shiftKelvin));
  const double r = light[0] / reference[0], g = light[1] / reference[1],
               b = light[2] / reference[2];
  return {r / g, 1.0, b / g};
}

void relightRgb(std::uint8_t* pixels, int width, int height, int stride, int channels,
                ChannelOrder order, const Lighting& lighting) {
  if (lighting.original()) return;
  const auto gains = columnGains(width, lighting);
  const int ri = order == ChannelOrder::Rgb ? 0 : 2, bi = 2 - ri;
  for (int y = 0; y < height; ++y) {
    std::uint8_t* p = pixels + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < width; ++x, p += channels) {
      const auto out = relit({p[ri], p[1], p[bi]}, gains[std::size_t(x)]);
      p[ri] = out[0], p[1] = out[1], p[bi] = out[2];
    }
  }
}

std::vector<std::uint8_t> relightFrame(const ImageView& frame, const Lighting& lighting) {
  const int packed = rowBytes(frame.format, frame.width);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(packed) * frame.height);
  for (int y = 0; y < frame.height; ++y)
    std::copy_n(frame.row(y), packed, &out[static_cast<std::size_t>(y) * packed]);
  if (lighting.original()) return out;
  // A macro-pixel view's bytes are YUYV of twice the width: both Ys are relit.
  const bool pairs = frame.format != PixelFormat::Ycbcr444;
  const int pixels = frame.format == PixelFormat::YuyvMacroPixel ? 2 * frame.width : frame.width;
  const auto gains = columnGains(pixels, lighting);
  for (int y = 0; y < frame.height; ++y) {
    std::uint8_t* row = &out[static_cast<std::size_t>(y) * packed];
    if (!pairs) {
      for (int x = 0; x < pixels; ++x, row += 3) {
        const auto rgb = relit(rgbOf(row[0], row[1], row[2]), gains[std::size_t(x)]);
        rgbToYcbcr(rgb[0], rgb[1], rgb[2], row);
      }
      continue;
    }
    for (int x = 0; x + 1 < pixels; x += 2, row += 4) {
      std::uint8_t a[3], b[3];
      const auto first = relit(rgbOf(row[0], row[1], row[3]), gains[std::size_t(x)]);
      const auto second = relit(rgbOf(row[2], row[1], row[3]), gains[std::size_t(x) + 1]);
      rgbToYcbcr(first[0], first[1], first[2], a);
      rgbToYcbcr(second[0], second[1], second[2], b);
      row[0] = a[0], row[2] = b[0];
      row[1] = static_cast<std::uint8_t>((a[1] + b[1] + 1) / 2);
      row[3] = static_cast<std::uint8_t>((a[2] + b[2] + 1) / 2);
    }
  }
  return out;
}

}  // namespace ctab
