#include "ctab/image_io.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <mutex>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "image_decoding.h"

namespace ctab {
namespace {

// compression: zlib's level, or -1 for OpenCV's default.
Status writeBgrPng(const std::string& path, const cv::Mat& bgr, int compression = -1) {
  std::vector<std::uint8_t> png;
  std::vector<int> params;
  if (compression >= 0) params = {cv::IMWRITE_PNG_COMPRESSION, compression};
  try {
    if (!cv::imencode(".png", bgr, png, params))
      return fileError(path, "cannot encode PNG");
  } catch (const cv::Exception& e) {
    return fileError(path, "cannot encode PNG: " + e.msg);
  }
  return writeFileAtomically(path, Bytes(png.begin(), png.end()));
}

Bytes encodePgm(const ClassImage& image) {
  const std::string header =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  Bytes bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), image.pixels.begin(), image.pixels.end());
  return bytes;
}

}  // namespace

std::string imageSizeProblem(std::uint64_t width, std::uint64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0) return "image of " + size + " has no pixels";
  if (width > 65535 || height > 65535) return "image of " + size + " is larger than 65535 pixels a side";
  if (width * height > kMaxImagePixels)
    return "image of " + size + " is over the limit of " + std::to_string(kMaxImagePixels / 1000000) +
           " megapixels";
  return {};
}

namespace {

// A BMP's size from its header (BITMAPINFOHEADER and later: signed 32-bit width and
// height, the height negative for top-down rows), so that OpenCV is not asked to
// allocate what the header claims.
std::string bmpSizeProblem(const Bytes& b) {
  if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return {};
  auto le32 = [&](std::size_t at) {
    return static_cast<std::int32_t>(std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 |
                                     std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24);
  };
  const std::int64_t w = le32(18), h = le32(22);
  return imageSizeProblem(static_cast<std::uint64_t>(w < 0 ? -w : w),
                          static_cast<std::uint64_t>(h < 0 ? -h : h));
}

// PNG and JPEG through their libraries directly (their messages become the error);
// anything else (BMP, ...) through OpenCV, with OpenCV's own logging silenced.
Result<detail::DecodedImage> decodeImage(const Bytes& bytes, const std::string& path) {
  if (detail::isPng(bytes)) return detail::decodePng(bytes, path);
  if (detail::isJpeg(bytes)) return detail::decodeJpeg(bytes, path);
  // Only BMP goes on to OpenCV, its size checked first: any other format OpenCV knows
  // (TIFF, WebP, ...) would be decoded at whatever size its header claims.
  if (bytes.size() < 2 || bytes[0] != 'B' || bytes[1] != 'M')
    return fileError(path, "cannot decode image (not a PNG, JPEG or BMP file)");
  if (const std::string problem = bmpSizeProblem(bytes); !problem.empty())
    return fileError(path, problem);
  static const bool silenced = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)silenced;
  cv::Mat mat;
  std::string complaint;
  {
    // OpenCV 4.6 writes decoding failures straight to std::cerr; they are caught
    // here (one decode at a time) so that the caller's error stays one line.
    static std::mutex cerrMutex;
    std::lock_guard<std::mutex> lock(cerrMutex);
    std::ostringstream caught;
    std::streambuf* const original = std::cerr.rdbuf(caught.rdbuf());
    try {
      mat = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1,
                                 const_cast<std::uint8_t*>(bytes.data())),
                         cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      complaint = e.msg;
    }
    std::cerr.rdbuf(original);
    if (complaint.empty()) complaint = caught.str();
  }
  if (mat.empty()) {
    // OpenCV's message is long and multi-line: keep its gist, on one line.
    const auto says = complaint.find("error: ");
    std::string gist = says == std::string::npos ? "" : complaint.substr(says + 7);
    gist = gist.substr(0, gist.find_first_of("\n"));
    return fileError(path, gist.empty() ? "cannot decode image (not a PNG, JPEG or BMP file?)"
                                        : "cannot decode image: " + gist);
  }
  if (mat.depth() != CV_8U) return fileError(path, "image must have 8-bit channels");
  if (const std::string problem = imageSizeProblem(mat.cols, mat.rows); !problem.empty())
    return fileError(path, problem);
  detail::DecodedImage out;
  out.width = mat.cols;
  out.height = mat.rows;
  out.channels = mat.channels();
  out.pixels.resize(static_cast<std::size_t>(mat.cols) * mat.rows * out.channels);
  for (int y = 0; y < mat.rows; ++y) {
    const std::uint8_t* src = mat.ptr<std::uint8_t>(y);
    std::uint8_t* dst = &out.pixels[static_cast<std::size_t>(y) * mat.cols * out.channels];
    for (int x = 0; x < mat.cols; ++x)
      for (int c = 0; c < out.channels; ++c) {
        // OpenCV orders colour channels BGR(A); ours are RGB(A).
        const int from = out.channels >= 3 && c < 3 ? 2 - c : c;
        dst[x * out.channels + c] = src[x * out.channels + from];
      }
  }
  return out;
}

}  // namespace

Result<LoadedImage> loadImageFile(const std::string& path) {
  return loadImageFile(path, Lighting{});
}

Result<LoadedImage> loadImageFile(const std::string& path, const Lighting& lighting) {
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return fileError(path, "file is empty");
  auto decoded = decodeImage(bytes.value(), path);
  if (!decoded) return decoded.error();
  detail::DecodedImage& d = decoded.value();
  if (!lighting.original()) {
    if (d.channels < 3) return fileError(path, "a grey image has no colours to relight");
    relightRgb(d.pixels.data(), d.width, d.height, d.width * d.channels, d.channels,
               ChannelOrder::Rgb, lighting);
  }
  LoadedImage out;
  out.bytes.resize(static_cast<std::size_t>(d.width) * d.height * 3);
  const std::size_t pixels = static_cast<std::size_t>(d.width) * d.height;
  if (d.channels >= 3) {
    colourRowToYcbcr(d.pixels.data(), static_cast<int>(pixels), d.channels, ChannelOrder::Rgb,
                     out.bytes.data());
  } else {
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint8_t grey = d.pixels[i * static_cast<std::size_t>(d.channels)];
      rgbToYcbcr(grey, grey, grey, &out.bytes[i * 3]);
    }
  }
  out.view = {PixelFormat::Ycbcr444, out.bytes.data(), d.width, d.height, d.width * 3};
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
  return writeBgrPng(path, bgr);
}

Status writePackedPng(const std::string& path, const std::uint8_t* pixels, int width, int height,
                      int channels, ChannelOrder order, int compression) {
  const int ri = order == ChannelOrder::Rgb ? 0 : 2, bi = 2 - ri;
  cv::Mat bgr(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* src = pixels + static_cast<std::size_t>(y) * width * channels;
    for (int x = 0; x < width; ++x, src += channels) {
      row[3 * x] = src[bi];
      row[3 * x + 1] = src[1];
      row[3 * x + 2] = src[ri];
    }
  }
  return writeBgrPng(path, bgr, compression);
}

Status relightImageFile(const std::string& in, const std::string& out, const Lighting& lighting) {
  auto bytes = readFileBytes(in);
  if (!bytes) return bytes.error();
  if (bytes->empty()) return fileError(in, "file is empty");
  auto decoded = decodeImage(bytes.value(), in);
  if (!decoded) return decoded.error();
  detail::DecodedImage& d = decoded.value();
  if (d.channels < 3) return fileError(in, "a grey image has no colours to relight");
  relightRgb(d.pixels.data(), d.width, d.height, d.width * d.channels, d.channels,
             ChannelOrder::Rgb, lighting);
  // OpenCV encodes B, G, R(, A).
  cv::Mat bgr(d.height, d.width, d.channels == 4 ? CV_8UC4 : CV_8UC3);
  for (int y = 0; y < d.height; ++y) {
    const std::uint8_t* src = &d.pixels[static_cast<std::size_t>(y) * d.width * d.channels];
    std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < d.width; ++x, src += d.channels, row += d.channels) {
      row[0] = src[2], row[1] = src[1], row[2] = src[0];
      if (d.channels == 4) row[3] = src[3];
    }
  }
  const bool png = detail::isPng(bytes.value()), jpeg = detail::isJpeg(bytes.value());
  std::vector<std::uint8_t> encoded;
  std::vector<int> params;
  if (jpeg) params = {cv::IMWRITE_JPEG_QUALITY, 95};
  try {
    if (!cv::imencode(png ? ".png" : jpeg ? ".jpg" : ".bmp", bgr, encoded, params))
      return fileError(out, "cannot encode the relit image");
  } catch (const cv::Exception& e) {
    return fileError(out, "cannot encode the relit image: " + e.msg);
  }
  return writeFileAtomically(out, Bytes(encoded.begin(), encoded.end()));
}

Status relightRawFile(const std::string& in, const std::string& out, PixelFormat format,
                      int width, int height, const Lighting& lighting) {
  auto frame = loadRawImage(in, format, width, height);
  if (!frame) return frame.error();
  const std::vector<std::uint8_t> relit = relightFrame(frame->view, lighting);
  return writeFileAtomically(out, Bytes(relit.begin(), relit.end()));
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
    if (const std::string problem = imageSizeProblem(w, h); !problem.empty())
      return fileError(path, "PGM " + problem);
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
  auto decoded = decodeImage(b, path);
  if (!decoded) return decoded.error();
  const detail::DecodedImage& d = decoded.value();
  // Grey levels saved as RGB or RGBA (as some datasets do) are accepted when the
  // colour channels agree everywhere.
  ClassImage img(d.width, d.height);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      const std::uint8_t* p = &d.pixels[(static_cast<std::size_t>(y) * d.width + x) * d.channels];
      if (d.channels >= 3 && (p[0] != p[1] || p[0] != p[2]))
        return fileError(path, "label image has colours at (" + std::to_string(x) + ", " +
                                   std::to_string(y) + "); expected grey label values");
      img.at(x, y) = p[0];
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
  return writeBgrPng(path, bgr);
}

}  // namespace ctab
