#include "ctab/image.h"

#include <algorithm>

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
