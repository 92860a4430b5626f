// PNG and JPEG decoding with the libraries' messages caught and returned as errors
// (through OpenCV both libraries print their complaints to stderr, which would break
// the one-line error of the command-line tool). Other formats go through OpenCV.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ctab/file_io.h"

namespace ctab::detail {

/// 8-bit pixels, `channels` (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA) interleaved.
struct DecodedImage {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};

bool isPng(const Bytes& bytes);
bool isJpeg(const Bytes& bytes);

/// Errors say "path: cannot decode PNG: <libpng's words>".
Result<DecodedImage> decodePng(const Bytes& bytes, const std::string& path);
Result<DecodedImage> decodeJpeg(const Bytes& bytes, const std::string& path);

}  // namespace ctab::detail
