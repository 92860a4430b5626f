#include "ctab/image.h"

#include <algorithm>

#include "colour_row_kernels.h"
#include "segmentation/cpu_features.h"

namespace ctab {

int rowBytes(PixelFormat format, int width) {
  switch (format) {
    case PixelFormat::Ycbcr444:
      return width * 3;
    case PixelFormat::Yuyv422:
      return width * 2;
    case PixelFormat::YuyvMacroPixel:
      return width * 4;
  }
  return 0;
}

const char* formatName(PixelFormat format) {
  switch (format) {
    case PixelFormat::Ycbcr444:
      return "yuv444";
    case PixelFormat::Yuyv422:
      return "yuyv";
    case PixelFormat::YuyvMacroPixel:
      return "yuyv-macro";
  }
  return "?";
}

Status validate(const ImageView& view) {
  if (!view.data) return Error{"image has no pixels"};
  if (view.width < 1 || view.height < 1 || view.width > 65535 || view.height > 65535)
    return Error{"image size " + std::to_string(view.width) + "x" + std::to_string(view.height) +
                 " is outside 1..65535"};
  // Runs and their indices are 32-bit: a frame may have at most 2^30 pixels (a 32768 x
  // 32768 image), far beyond any camera.
  if (static_cast<std::uint64_t>(view.width) * static_cast<std::uint64_t>(view.height) >
      (1ull << 30))
    return Error{"image of " + std::to_string(view.width) + "x" + std::to_string(view.height) +
                 " pixels is larger than 2^30 pixels"};
  if (view.format == PixelFormat::Yuyv422 && view.width % 2 != 0)
    return Error{"a YUYV image needs an even width, not " + std::to_string(view.width)};
  if (view.stride < rowBytes(view.format, view.width))
    return Error{"row stride " + std::to_string(view.stride) + " is less than a row's " +
                 std::to_string(rowBytes(view.format, view.width)) + " bytes"};
  return {};
}

void rgbToYcbcr(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t out[3]) {
  // The spec's coefficients scaled by 10^6 are integers, so the rounding is exact.
  const std::int64_t R = r, G = g, B = b;
  const std::int64_t y = 299000 * R + 587000 * G + 114000 * B;
  const std::int64_t cb = 128000000 - 168736 * R - 331264 * G + 500000 * B;
  const std::int64_t cr = 128000000 + 500000 * R - 418688 * G - 81312 * B;
  auto round = [](std::int64_t v) {
    // floor((v + 0.5e6) / 1e6) for any sign, then clamp.
    std::int64_t q = v + 500000;
    q = q >= 0 ? q / 1000000 : -((-q + 999999) / 1000000);
    return static_cast<std::uint8_t>(std::clamp<std::int64_t>(q, 0, 255));
  };
  out[0] = round(y);
  out[1] = round(cb);
  out[2] = round(cr);
}

namespace {

// rgbToYcbcr's sums split by channel: sum[c][v] is channel c's term at value v, the
// constant offsets and the rounding half folded into the first. Every sum lies in
// [0, 256.5e6], so unsigned 32-bit arithmetic holds it and no negative rounding occurs.
struct ConversionTables {
  std::uint32_t y[3][256], cb[3][256], cr[3][256];
  ConversionTables() {
    const std::int64_t ky[3] = {299000, 587000, 114000};
    const std::int64_t kcb[3] = {-168736, -331264, 500000};
    const std::int64_t kcr[3] = {500000, -418688, -81312};
    for (int c = 0; c < 3; ++c)
      for (int v = 0; v < 256; ++v) {
        // The negative terms are shifted up by their largest magnitude and the shift
        // is taken back from the offset carried by channel 0.
        y[c][v] = std::uint32_t(ky[c] * v + (c == 0 ? 500000 : 0));
        cb[c][v] = std::uint32_t(kcb[c] * v + (kcb[c] < 0 ? -kcb[c] * 255 : 0));
        cr[c][v] = std::uint32_t(kcr[c] * v + (kcr[c] < 0 ? -kcr[c] * 255 : 0));
      }
    // Offsets: 128e6 + 0.5e6, less what the shifts added (168736 + 331264 and
    // 418688 + 81312, each times 255, is 127.5e6 for both).
    for (int v = 0; v < 256; ++v) {
      cb[0][v] += 128500000u - 127500000u;
      cr[0][v] += 128500000u - 127500000u;
    }
  }
};

const ConversionTables& conversionTables() {
  static const ConversionTables tables;
  return tables;
}

inline std::uint8_t roundMillionths(std::uint32_t v) {
  const std::uint32_t q = v / 1000000u;
  return static_cast<std::uint8_t>(q > 255u ? 255u : q);
}

}  // namespace

namespace detail {

void colourRowToYcbcrTables(const std::uint8_t* src, int pixels, int channels,
                            ChannelOrder order, std::uint8_t* out) {
  const ConversionTables& t = conversionTables();
  const int ri = order == ChannelOrder::Rgb ? 0 : 2, bi = 2 - ri;
  for (int i = 0; i < pixels; ++i, src += channels, out += 3) {
    const std::uint8_t r = src[ri], g = src[1], b = src[bi];
    out[0] = roundMillionths(t.y[0][r] + t.y[1][g] + t.y[2][b]);
    out[1] = roundMillionths(t.cb[0][r] + t.cb[1][g] + t.cb[2][b]);
    out[2] = roundMillionths(t.cr[0][r] + t.cr[1][g] + t.cr[2][b]);
  }
}

}  // namespace detail

void colourRowToYcbcr(const std::uint8_t* src, int pixels, int channels, ChannelOrder order,
                      std::uint8_t* out) {
#if defined(__x86_64__)
  if (channels == 4 && detail::supportsColourRowAvx2(detail::cpuFeatures()))
    return detail::quadRowToYcbcrAvx2(src, pixels, order, out);
#endif
  detail::colourRowToYcbcrTables(src, pixels, channels, order, out);
}

void pixelAt(const ImageView& view, int x, int y, std::uint8_t out[3]) {
  const std::uint8_t* row = view.row(y);
  switch (view.format) {
    case PixelFormat::Ycbcr444:
      out[0] = row[3 * x];
      out[1] = row[3 * x + 1];
      out[2] = row[3 * x + 2];
      return;
    case PixelFormat::Yuyv422: {
      const std::uint8_t* pair = row + 4 * (x / 2);
      out[0] = pair[(x % 2) * 2];
      out[1] = pair[1];
      out[2] = pair[3];
      return;
    }
    case PixelFormat::YuyvMacroPixel:
      out[0] = row[4 * x];
      out[1] = row[4 * x + 1];
      out[2] = row[4 * x + 3];
      return;
  }
}

YcbcrImage toYcbcr444(const ImageView& view) {
  YcbcrImage out;
  out.width = view.width;
  out.height = view.height;
  out.pixels.resize(static_cast<std::size_t>(view.width) * view.height * 3);
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x)
      pixelAt(view, x, y, &out.pixels[(static_cast<std::size_t>(y) * view.width + x) * 3]);
  return out;
}

}  // namespace ctab
