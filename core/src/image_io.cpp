#include "ctab/image_io.h"

#include <algorithm>
#include <cctype>
#include <opencv2/imgcodecs.hpp>

namespace ctab {
namespace {

Bytes encodePgm(const ClassImage& image) {
  const std::string header =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  Bytes bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), image.pixels.begin(), image.pixels.end());
  return bytes;
}

}  // namespace

Result<LoadedImage> loadImageFile(const std::string& path) {
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return fileError(path, "file is empty");
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(cv::Mat(1, static_cast<int>(bytes->size()), CV_8UC1, bytes->data()),
                       cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return fileError(path, "cannot decode image: " + e.msg);
  }
  if (bgr.empty() || bgr.type() != CV_8UC3)
    return fileError(path, "cannot decode image (not a PNG, JPEG or BMP file?)");
  if (bgr.cols > 65535 || bgr.rows > 65535)
    return fileError(path, "image of " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                               " is larger than 65535 pixels a side");
  LoadedImage out;
  out.bytes.resize(static_cast<std::size_t>(bgr.cols) * bgr.rows * 3);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* src = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* dst = &out.bytes[static_cast<std::size_t>(y) * bgr.cols * 3];
    for (int x = 0; x < bgr.cols; ++x)
      rgbToYcbcr(src[3 * x + 2], src[3 * x + 1], src[3 * x], dst + 3 * x);
  }
  out.view = {PixelFormat::Ycbcr444, out.bytes.data(), bgr.cols, bgr.rows, bgr.cols * 3};
  return out;
}

Result<LoadedImage> loadRawImage(const std::string& path, PixelFormat format, int width,
                                 int height) {
  ImageView probe{format, reinterpret_cast<const std::uint8_t*>(""), width, height,
                  rowBytes(format, width)};
  if (Status valid = validate(probe); !valid) return fileError(path, valid.error().message);
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  const std::size_t expected = static_cast<std::size_t>(rowBytes(format, width)) * height;
  if (bytes->size() != expected)
    return fileError(path, "is " + std::to_string(bytes->size()) + " bytes; a " +
                               std::to_string(width) + "x" + std::to_string(height) + " " +
                               formatName(format) + " frame has " + std::to_string(expected));
  LoadedImage out{std::move(bytes.value()), {}};
  out.view = {format, out.bytes.data(), width, height, rowBytes(format, width)};
  return out;
}

std::vector<std::uint8_t> toRgb(const ImageView& view) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(view.width) * view.height * 3);
  auto clamp = [](double v) { return static_cast<std::uint8_t>(std::clamp(v + 0.5, 0.0, 255.0)); };
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      std::uint8_t p[3];
      pixelAt(view, x, y, p);
      const double Y = p[0], cb = p[1] - 128.0, cr = p[2] - 128.0;
      std::uint8_t* out = &rgb[(static_cast<std::size_t>(y) * view.width + x) * 3];
      out[0] = clamp(Y + 1.402 * cr);
      out[1] = clamp(Y - 0.344136 * cb - 0.714136 * cr);
      out[2] = clamp(Y + 1.772 * cb);
    }
  return rgb;
}

Status writeImagePng(const std::string& path, const ImageView& image) {
  const std::vector<std::uint8_t> rgb = toRgb(image);
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* src = &rgb[static_cast<std::size_t>(y) * image.width * 3];
    for (int x = 0; x < image.width; ++x) {
      row[3 * x] = src[3 * x + 2];
      row[3 * x + 1] = src[3 * x + 1];
      row[3 * x + 2] = src[3 * x];
    }
  }
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", bgr, png)) return fileError(path, "cannot encode PNG");
  } catch (const cv::Exception& e) {
    return fileError(path, "cannot encode PNG: " + e.msg);
  }
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

Result<ClassImage> loadLabelImage(const std::string& path) {
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return fileError(path, "file is empty");
  const Bytes& b = bytes.value();
  if (b.size() >= 2 && b[0] == 'P' && b[1] == '5') {
    // P5 <w> <h> <maxval>, whitespace-separated, comments after '#', one space, pixels.
    std::size_t pos = 2;
    int fields[3] = {0, 0, 0};
    for (int& field : fields) {
      while (pos < b.size() && (std::isspace(b[pos]) || b[pos] == '#')) {
        if (b[pos] == '#')
          while (pos < b.size() && b[pos] != '\n')
            ++pos;
        else
          ++pos;
      }
      if (pos >= b.size() || !std::isdigit(b[pos])) return fileError(path, "malformed PGM header");
      long v = 0;
      while (pos < b.size() && std::isdigit(b[pos]) && v < 1000000)
        v = v * 10 + (b[pos++] - '0');
      field = static_cast<int>(v);
    }
    ++pos;  // the single whitespace byte before the pixels
    const int w = fields[0], h = fields[1];
    if (w < 1 || h < 1 || w > 65535 || h > 65535) return fileError(path, "PGM size out of range");
    if (fields[2] != 255) return fileError(path, "PGM maxval must be 255 (one byte per pixel)");
    const std::size_t need = static_cast<std::size_t>(w) * h;
    if (b.size() < pos + need)
      return fileError(
          path, "truncated PGM: " + std::to_string(b.size() - std::min(b.size(), pos)) + " of " +
                    std::to_string(need) + " pixel bytes");
    ClassImage img(w, h);
    std::copy(b.begin() + static_cast<long>(pos), b.begin() + static_cast<long>(pos + need),
              img.pixels.begin());
    return img;
  }
  cv::Mat grey;
  try {
    grey = cv::imdecode(
        cv::Mat(1, static_cast<int>(b.size()), CV_8UC1, const_cast<std::uint8_t*>(b.data())),
        cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return fileError(path, "cannot decode label image: " + e.msg);
  }
  if (grey.empty()) return fileError(path, "cannot decode label image (not a PGM or PNG file?)");
  if (grey.depth() != CV_8U) return fileError(path, "label image must have 8-bit values");
  // Grey levels saved as RGB or RGBA (as some datasets do) are accepted when the
  // colour channels agree everywhere.
  const int channels = grey.channels();
  ClassImage img(grey.cols, grey.rows);
  for (int y = 0; y < grey.rows; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const std::uint8_t* p = row + x * channels;
      if (channels >= 3 && (p[0] != p[1] || p[0] != p[2]))
        return fileError(path, "label image has colours at (" + std::to_string(x) + ", " +
                                   std::to_string(y) + "); expected grey label values");
      img.at(x, y) = p[0];
    }
  }
  return img;
}

Status writePgm(const std::string& path, const ClassImage& image) {
  return writeFileAtomically(path, encodePgm(image));
}

Status writeClassPng(const std::string& path, const ClassImage& image, const ClassSet& classes) {
  cv::Mat bgr(image.height, image.width, CV_8UC3);
  Rgb palette[256];
  for (int v = 0; v < 256; ++v)
    palette[v] = classes.displayColor(static_cast<ClassBits>(v));
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = palette[image.at(x, y)];
      row[3 * x] = c.b;
      row[3 * x + 1] = c.g;
      row[3 * x + 2] = c.r;
    }
  }
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", bgr, png)) return fileError(path, "cannot encode PNG");
  } catch (const cv::Exception& e) {
    return fileError(path, "cannot encode PNG: " + e.msg);
  }
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

}  // namespace ctab
