// A frame from a live source (a video, a stream, a camera): the decoder's colours for
// display and recording, and their YCbCr 4:4:4 for the segmenter, converted exactly as
// an image file's are, so that a frame saved losslessly segments the same again.
#pragma once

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
  std::vector<std::uint8_t> rgb;     ///< as decoded, 3 bytes a pixel
  std::vector<std::uint8_t> ycbcr;   ///< rgb converted by colourRowToYcbcr

  ImageView view() const {
    return {PixelFormat::Ycbcr444, ycbcr.data(), width, height, width * 3};
  }
  /// The memory the frame holds (a recorder's budget counts it).
  std::size_t bytes() const { return rgb.size() + ycbcr.size() + sizeof(*this); }
};

/// Frames are shared, never changed once made: the display, the recorder's history
/// and the file writer may hold the same one.
using FramePtr = std::shared_ptr<const CapturedFrame>;

/// @brief A frame of packed pixels (3 or 4 channels a pixel, rows `stride` bytes
/// apart) in the given order.
CapturedFrame captureFromPixels(const std::uint8_t* pixels, int width, int height, int stride,
                                int channels, ChannelOrder order);

}  // namespace ctab
