#include "ctab/live/captured_frame.h"

namespace ctab {

CapturedFrame captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride,
                                int channels, ChannelOrder order) {
  CapturedFrame frame;
  frame.decodedAt = std::chrono::steady_clock::now();
  frame.width = width;
  frame.height = height;
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  frame.rgb.resize(row * static_cast<std::size_t>(height));
  frame.ycbcr.resize(frame.rgb.size());
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = pixels + static_cast<std::ptrdiff_t>(y) * stride;
    std::uint8_t* rgb = &frame.rgb[row * static_cast<std::size_t>(y)];
    const int ri = order == ChannelOrder::Rgb ? 0 : 2;
    for (int x = 0; x < width; ++x, src += channels, rgb += 3) {
      rgb[0] = src[ri];
      rgb[1] = src[1];
      rgb[2] = src[2 - ri];
    }
    colourRowToYcbcr(&frame.rgb[row * static_cast<std::size_t>(y)], width, 3, ChannelOrder::Rgb,
                     &frame.ycbcr[row * static_cast<std::size_t>(y)]);
  }
  return frame;
}

}  // namespace ctab
