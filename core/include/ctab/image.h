// Camera images as the segmenter reads them: views onto YCbCr bytes owned by the
// caller (no copy), and a small owning buffer for images loaded from files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ctab/class_set.h"
#include "ctab/result.h"

namespace ctab {

enum class PixelFormat {
  Ycbcr444,  ///< `Y Cb Cr` per pixel, 3 bytes
  Yuyv422,   ///< `Y0 Cb Y1 Cr` per pair of pixels, 2 bytes a pixel; width even
  /// A YUYV buffer read as one pixel (Y0, Cb, Cr) per 4-byte macro-pixel, as B-Human
  /// processed the Nao's camera: width = macro-pixels per row.
  YuyvMacroPixel,
};

/// @brief Bytes that one pixel row of `width` pixels occupies.
int rowBytes(PixelFormat format, int width);
const char* formatName(PixelFormat format);

/// @brief A read-only view of YCbCr pixels. The caller keeps the bytes alive.
struct ImageView {
  PixelFormat format = PixelFormat::Ycbcr444;
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  ///< bytes from one row to the next (>= rowBytes)

  const std::uint8_t* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride; }
};

/// @brief Checks a view once at the API boundary: sizes 1..65535, stride large
/// enough, an even width for YUYV. Kernels below trust a checked view.
Status validate(const ImageView& view);

/// @brief An owned, packed YCbCr 4:4:4 image.
struct YcbcrImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< Y Cb Cr, row after row, no padding

  ImageView view() const {
    return {PixelFormat::Ycbcr444, pixels.data(), width, height, width * 3};
  }
};

/// @brief One byte per pixel: a class image (bitsets) or any other label image.
struct ClassImage {
  int width = 0, height = 0;
  std::vector<ClassBits> pixels;

  ClassImage() = default;
  ClassImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, 0) {}
  ClassBits at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  ClassBits& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  bool operator==(const ClassImage& o) const {
    return width == o.width && height == o.height && pixels == o.pixels;
  }
};

/// @brief The YCbCr of an 8-bit RGB colour: full-range BT.601 (JPEG) equations,
/// rounded to nearest (halves up) and clamped, exactly as the segmentation spec says.
void rgbToYcbcr(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t out[3]);

/// @brief The order of a packed colour pixel's channels.
enum class ChannelOrder { Rgb, Bgr };

/// @brief A row of packed 8-bit colour pixels (`channels` bytes each, 3 or 4, the
/// first three in `order`) to YCbCr 4:4:4, exactly as rgbToYcbcr per pixel but fast
/// enough for live video (a table per channel, one division by a constant).
void colourRowToYcbcr(const std::uint8_t* src, int pixels, int channels, ChannelOrder order,
                      std::uint8_t* out);

/// @brief Reads one pixel's (Y, Cb, Cr) from a view; slow, for references and tools.
void pixelAt(const ImageView& view, int x, int y, std::uint8_t out[3]);

/// @brief A packed 4:4:4 copy of any view (YUYV's chroma repeated for both pixels).
YcbcrImage toYcbcr444(const ImageView& view);

}  // namespace ctab
