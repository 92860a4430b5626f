#include "ctab/live/captured_frame.h"

#include "colour_row_kernels.h"
#include "segmentation/cpu_features.h"

namespace ctab {

namespace {

// One row to B, G, R, 255; the channel count and order fixed at compile time so that
// the compiler can vectorise the loop.
template <int kChannels, bool kBgr>
void rowToBgrx(const std::uint8_t* src, int width, std::uint8_t* out) {
  constexpr int ri = kBgr ? 2 : 0, bi = 2 - ri;
  for (int x = 0; x < width; ++x, src += kChannels, out += 4) {
    out[0] = src[bi];
    out[1] = src[1];
    out[2] = src[ri];
    out[3] = 255;
  }
}

using RowToBgrx = void (*)(const std::uint8_t*, int, std::uint8_t*);

#if defined(__x86_64__)
void bgrRowToBgrxSsse3(const std::uint8_t* src, int width, std::uint8_t* out) {
  detail::tripleRowToQuadSsse3(src, width, false, out);
}
void rgbRowToBgrxSsse3(const std::uint8_t* src, int width, std::uint8_t* out) {
  detail::tripleRowToQuadSsse3(src, width, true, out);
}
#endif

RowToBgrx rowToBgrxFor(int channels, ChannelOrder order) {
  const bool bgr = order == ChannelOrder::Bgr;
#if defined(__x86_64__)
  if (channels == 3 && detail::supportsPixelWideningSsse3(detail::cpuFeatures()))
    return bgr ? bgrRowToBgrxSsse3 : rgbRowToBgrxSsse3;
#endif
  if (channels == 4) return bgr ? rowToBgrx<4, true> : rowToBgrx<4, false>;
  return bgr ? rowToBgrx<3, true> : rowToBgrx<3, false>;
}

}  // namespace

void captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride, int channels,
                       ChannelOrder order, CapturedFrame& into) {
  into.decodedAt = std::chrono::steady_clock::now();
  into.width = width;
  into.height = height;
  const std::size_t quadRow = static_cast<std::size_t>(width) * 4;
  const std::size_t ycbcrRow = static_cast<std::size_t>(width) * 3;
  into.bgrx.resize(quadRow * static_cast<std::size_t>(height));
  into.ycbcr.resize(ycbcrRow * static_cast<std::size_t>(height));
  const RowToBgrx toBgrx = rowToBgrxFor(channels, order);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* quad = &into.bgrx[quadRow * static_cast<std::size_t>(y)];
    toBgrx(pixels + static_cast<std::ptrdiff_t>(y) * stride, width, quad);
    // Converted while the row is still in the cache.
    colourRowToYcbcr(quad, width, 4, ChannelOrder::Bgr,
                     &into.ycbcr[ycbcrRow * static_cast<std::size_t>(y)]);
  }
}

CapturedFrame captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride,
                                int channels, ChannelOrder order) {
  CapturedFrame frame;
  captureFromPixels(pixels, width, height, stride, channels, order, frame);
  return frame;
}

}  // namespace ctab
