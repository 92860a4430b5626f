// A frame from a live source (a video, a stream, a camera): the decoder's colours for
// display and recording, and their YCbCr 4:4:4 for the segmenter, converted exactly as
// an image file's are, so that a frame saved losslessly segments the same again.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "ctab/image.h"

namespace ctab {

struct CapturedFrame {
  std::uint64_t sequence = 0;  ///< 0, 1, 2... in the order the source gave them
  double sourceMs = 0;         ///< a file's position; a stream's time since it opened
  std::chrono::steady_clock::time_point decodedAt;
  int width = 0, height = 0;
  /// The decoder's colours as B, G, R, 255, four bytes a pixel: the order a display
  /// draws without converting (Qt's RGB32 on a little-endian machine, OpenCV's BGRA),
  /// and what the vector conversion to YCbCr reads fastest.
  std::vector<std::uint8_t> bgrx;
  std::vector<std::uint8_t> ycbcr;  ///< bgrx converted by colourRowToYcbcr

  ImageView view() const {
    return {PixelFormat::Ycbcr444, ycbcr.data(), width, height, width * 3};
  }
  /// @brief The decoder's (R, G, B) of one pixel.
  std::array<std::uint8_t, 3> rgbAt(int x, int y) const {
    const std::uint8_t* p = &bgrx[(static_cast<std::size_t>(y) * width + x) * 4];
    return {p[2], p[1], p[0]};
  }
  /// The memory the frame holds (a recorder's budget counts it).
  std::size_t bytes() const { return bgrx.size() + ycbcr.size() + sizeof(*this); }
};

/// Frames are shared, never changed once made: the display, the recorder's history
/// and the file writer may hold the same one.
using FramePtr = std::shared_ptr<const CapturedFrame>;

/// @brief Fills `into` from a frame of packed pixels (3 or 4 channels a pixel, rows
/// `stride` bytes apart) in the given order, reusing its buffers when they are of the
/// size: a live source's frames then cost no fresh memory (frame_pool.h).
void captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride,
                       int channels, ChannelOrder order, CapturedFrame& into);

/// @brief The same into a new frame.
CapturedFrame captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride,
                                int channels, ChannelOrder order);

}  // namespace ctab
