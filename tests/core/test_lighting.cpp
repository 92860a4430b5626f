// The camera lighting model (issue 31) against a slow, obvious per-pixel reference on
// many random frames; the original light changes nothing; white balance behaves as
// the colour of light does.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/lighting.h"

namespace ctab {
namespace {

// The model, spelled out pixel by pixel.
std::uint8_t slowByte(double v) {
  if (v < 0) return 0;
  if (v >= 254.5) return 255;
  return static_cast<std::uint8_t>(std::floor(v + 0.5));
}

std::array<std::uint8_t, 3> slowRelit(std::array<std::uint8_t, 3> rgb, int x, int width,
                                      const Lighting& l) {
  const ChannelGains wb = whiteBalanceGains(l.whiteBalance);
  const double u = width > 1 ? 1.0 + l.gradient * (2.0 * x / (width - 1) - 1.0) : 1.0;
  return {slowByte(rgb[0] * l.exposure * wb.r * u), slowByte(rgb[1] * l.exposure * wb.g * u),
          slowByte(rgb[2] * l.exposure * wb.b * u)};
}

std::array<std::uint8_t, 3> slowRgb(int y, int cb, int cr) {
  const double Y = y, u = cb - 128.0, v = cr - 128.0;
  return {slowByte(Y + 1.402 * v), slowByte(Y - 0.344136 * u - 0.714136 * v),
          slowByte(Y + 1.772 * u)};
}

Lighting randomLighting(std::mt19937& rng) {
  std::uniform_real_distribution<double> exposure(0.4, 1.8), kelvin(-2000, 2000), gradient(0, 0.6);
  Lighting l;
  l.exposure = exposure(rng);
  l.whiteBalance = rng() % 4 == 0 ? 0.0 : kelvin(rng);
  l.gradient = rng() % 2 == 0 ? 0.0 : gradient(rng);
  return l;
}

TEST(Lighting, RgbFramesMatchTheModelPixelByPixel) {
  std::mt19937 rng(31);
  for (int round = 0; round < 60; ++round) {
    const int width = 1 + int(rng() % 40), height = 1 + int(rng() % 9);
    const int channels = rng() % 2 ? 3 : 4, stride = width * channels + int(rng() % 5);
    const ChannelOrder order = rng() % 2 ? ChannelOrder::Rgb : ChannelOrder::Bgr;
    std::vector<std::uint8_t> pixels(std::size_t(stride) * height);
    for (auto& v : pixels)
      v = std::uint8_t(rng());
    const std::vector<std::uint8_t> before = pixels;
    const Lighting l = randomLighting(rng);
    relightRgb(pixels.data(), width, height, stride, channels, order, l);
    const int ri = order == ChannelOrder::Rgb ? 0 : 2;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t at = std::size_t(y) * stride + std::size_t(x) * channels;
        const auto want =
            slowRelit({before[at + ri], before[at + 1], before[at + 2 - ri]}, x, width, l);
        ASSERT_EQ(pixels[at + ri], want[0]) << l.describe() << " at " << x << "," << y;
        ASSERT_EQ(pixels[at + 1], want[1]);
        ASSERT_EQ(pixels[at + 2 - ri], want[2]);
        if (channels == 4) {
          ASSERT_EQ(pixels[at + 3], before[at + 3]);
        }
      }
    // Padding beyond each row's pixels is left alone.
    for (int y = 0; y < height; ++y)
      for (int k = width * channels; k < stride; ++k)
        ASSERT_EQ(pixels[std::size_t(y) * stride + k], before[std::size_t(y) * stride + k]);
  }
}

TEST(Lighting, YcbcrFramesOfEveryFormatMatchTheModel) {
  std::mt19937 rng(32);
  for (PixelFormat format :
       {PixelFormat::Ycbcr444, PixelFormat::Yuyv422, PixelFormat::YuyvMacroPixel})
    for (int round = 0; round < 20; ++round) {
      const int width = 2 * (1 + int(rng() % 20)), height = 1 + int(rng() % 6);
      const int packed = rowBytes(format, width), stride = packed + int(rng() % 4);
      std::vector<std::uint8_t> bytes(std::size_t(stride) * height);
      for (auto& v : bytes)
        v = std::uint8_t(rng());
      const ImageView view{format, bytes.data(), width, height, stride};
      const Lighting l = randomLighting(rng);
      const std::vector<std::uint8_t> out = relightFrame(view, l);
      ASSERT_EQ(out.size(), std::size_t(packed) * height);
      const int pixels = format == PixelFormat::YuyvMacroPixel ? 2 * width : width;
      for (int y = 0; y < height; ++y) {
        const std::uint8_t* in = view.row(y);
        const std::uint8_t* got = &out[std::size_t(y) * packed];
        if (format == PixelFormat::Ycbcr444) {
          for (int x = 0; x < width; ++x) {
            const auto rgb =
                slowRelit(slowRgb(in[3 * x], in[3 * x + 1], in[3 * x + 2]), x, width, l);
            std::uint8_t want[3];
            rgbToYcbcr(rgb[0], rgb[1], rgb[2], want);
            for (int k = 0; k < 3; ++k)
              ASSERT_EQ(got[3 * x + k], want[k]) << l.describe();
          }
          continue;
        }
        for (int x = 0; x < pixels; x += 2) {
          const std::uint8_t* p = in + 2 * x;
          std::uint8_t a[3], b[3];
          const auto first = slowRelit(slowRgb(p[0], p[1], p[3]), x, pixels, l);
          const auto second = slowRelit(slowRgb(p[2], p[1], p[3]), x + 1, pixels, l);
          rgbToYcbcr(first[0], first[1], first[2], a);
          rgbToYcbcr(second[0], second[1], second[2], b);
          const std::uint8_t* q = got + 2 * x;
          ASSERT_EQ(q[0], a[0]) << formatName(format) << " " << l.describe();
          ASSERT_EQ(q[2], b[0]);
          ASSERT_EQ(q[1], (a[1] + b[1] + 1) / 2);
          ASSERT_EQ(q[3], (a[2] + b[2] + 1) / 2);
        }
      }
    }
}

TEST(Lighting, TheOriginalLightChangesNothingInAnyFormat) {
  std::mt19937 rng(33);
  std::vector<std::uint8_t> bytes(48 * 5 * 4);
  for (auto& v : bytes)
    v = std::uint8_t(rng());
  for (PixelFormat format :
       {PixelFormat::Ycbcr444, PixelFormat::Yuyv422, PixelFormat::YuyvMacroPixel}) {
    const int packed = rowBytes(format, 16);
    const ImageView view{format, bytes.data(), 16, 5, packed};
    const auto out = relightFrame(view, Lighting{});
    EXPECT_EQ(out,
              std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + std::ptrdiff_t(packed) * 5))
        << formatName(format);
  }
  std::vector<std::uint8_t> rgb = bytes;
  relightRgb(rgb.data(), 48, 5, 48 * 4, 4, ChannelOrder::Bgr, Lighting{});
  EXPECT_EQ(rgb, bytes);
}

TEST(Lighting, WhiteBalanceShiftsMakeTheLightBluerOrWarmerSmoothly) {
  const ChannelGains none = whiteBalanceGains(0);
  EXPECT_EQ(none.r, 1);
  EXPECT_EQ(none.g, 1);
  EXPECT_EQ(none.b, 1);
  double lastR = 10, lastB = 0;
  for (double shift = -4500; shift <= 6000; shift += 250) {
    const ChannelGains g = whiteBalanceGains(shift);
    EXPECT_EQ(g.g, 1);
    EXPECT_LT(g.r, lastR) << shift;  // bluer light: less red, more blue
    EXPECT_GT(g.b, lastB) << shift;
    // The spline's pieces meet at 4000 K (a shift of -2500): no jump there.
    const ChannelGains near = whiteBalanceGains(shift + 1);
    EXPECT_NEAR(near.r, g.r, 0.01) << shift;
    EXPECT_NEAR(near.b, g.b, 0.01) << shift;
    lastR = g.r, lastB = g.b;
    if (shift < 0) {
      EXPECT_TRUE(g.r > 1 && g.b < 1) << shift;
    }
    if (shift > 0) {
      EXPECT_TRUE(g.r < 1 && g.b > 1) << shift;
    }
  }
  // About what a camera's presets differ by: 600 K bluer is some percent, not double.
  const ChannelGains plus = whiteBalanceGains(600);
  EXPECT_GT(plus.b, 1.02);
  EXPECT_LT(plus.b, 1.3);
}

TEST(Lighting, ExposureClipsAtTheSensorsWhiteAndBadSettingsAreRefused) {
  std::vector<std::uint8_t> rgb{100, 128, 200};
  Lighting twice;
  twice.exposure = 2;
  relightRgb(rgb.data(), 1, 1, 3, 3, ChannelOrder::Rgb, twice);
  EXPECT_EQ(rgb, (std::vector<std::uint8_t>{200, 255, 255}));
  EXPECT_TRUE(validate(Lighting{}).ok());
  for (const Lighting bad : {Lighting{0, 0, 0}, Lighting{9, 0, 0}, Lighting{1, -5000, 0},
                             Lighting{1, 0, 1}, Lighting{1, 0, -0.1}})
    EXPECT_FALSE(validate(bad).ok()) << bad.describe();
}

}  // namespace
}  // namespace ctab
