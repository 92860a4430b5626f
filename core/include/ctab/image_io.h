// Camera frames from files, and class images to files.
#pragma once

#include <string>

#include "ctab/class_set.h"
#include "ctab/file_io.h"
#include "ctab/image.h"
#include "ctab/lighting.h"

namespace ctab {

/// @brief A frame read from a file: its bytes and a view onto them.
/// Images larger than this are refused from their header, before any pixel is
/// decoded (a 100-megapixel frame is 300 MB as YCbCr): a corrupt or hostile header
/// costs no memory. No camera frame a team uses comes near it.
constexpr std::uint64_t kMaxImagePixels = 100'000'000;

/// @brief Why a header's size cannot be read ("" when it can): no pixels, or over
/// kMaxImagePixels, or over 65535 a side.
std::string imageSizeProblem(std::uint64_t width, std::uint64_t height);

struct LoadedImage {
  Bytes bytes;
  ImageView view;
};

/// @brief Reads a PNG, JPEG or BMP file (decoded by OpenCV) and converts it to YCbCr
/// 4:4:4 with the spec's full-range BT.601 equations.
Result<LoadedImage> loadImageFile(const std::string& path);
/// @brief The same under other light (lighting.h): the file's own RGB relit before the
/// conversion, as ctab relight writes it.
Result<LoadedImage> loadImageFile(const std::string& path, const Lighting& lighting);

/// @brief Reads a headerless camera frame of the given format and size; the file
/// must hold exactly one frame.
Result<LoadedImage> loadRawImage(const std::string& path, PixelFormat format, int width,
                                 int height);

/// @brief Converts a view to RGB bytes (the inverse BT.601 equations), for display.
std::vector<std::uint8_t> toRgb(const ImageView& view);

/// @brief A PNG of a YCbCr image (converted to RGB by the inverse BT.601 equations),
/// written atomically.
Status writeImagePng(const std::string& path, const ImageView& image);

/// @brief A PNG of packed 8-bit colour pixels as they are (lossless: a live frame kept
/// as its decoder gave it), `channels` bytes a pixel (3, or 4 with the fourth unused),
/// the first three in `order`; written atomically. `compression` is zlib's level, 0-9:
/// 1 keeps up with a recorded stream.
Status writePackedPng(const std::string& path, const std::uint8_t* pixels, int width, int height,
                      int channels, ChannelOrder order, int compression = 6);

/// @brief An image file (PNG, JPEG or BMP, 8-bit colour) under other light
/// (lighting.h), written to `out` atomically in the input's own format (JPEG at
/// quality 95). A grey image has no colours to relight: refused.
Status relightImageFile(const std::string& in, const std::string& out, const Lighting& lighting);

/// @brief A headerless camera frame of the given format and size relit, written to
/// `out` atomically in the same format.
Status relightRawFile(const std::string& in, const std::string& out, PixelFormat format,
                      int width, int height, const Lighting& lighting);

/// @brief Reads a one-byte-per-pixel label image: binary PGM (P5, maxval 255) or an
/// 8-bit grey PNG.
Result<ClassImage> loadLabelImage(const std::string& path);

/// @brief Binary PGM (P5, maxval 255), one byte per pixel, written atomically.
Status writePgm(const std::string& path, const ClassImage& image);

/// @brief A PNG of the class image in the classes' display colours, written atomically.
Status writeClassPng(const std::string& path, const ClassImage& image, const ClassSet& classes);

}  // namespace ctab
