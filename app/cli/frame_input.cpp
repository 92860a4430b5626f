#include "frame_input.h"

#include <filesystem>

namespace ctab::cli {

void addFrameOptions(CLI::App& command, FrameOptions& options) {
  command
      .add_option("--raw", options.raw,
                  "Inputs are headerless camera frames: yuv444 (Y Cb Cr per pixel), yuyv "
                  "(Y0 Cb Y1 Cr per pixel pair) or yuyv-macro (one pixel per YUYV macro-pixel, "
                  "as B-Human's Nao code read them)")
      ->check(CLI::IsMember({"yuv444", "yuyv", "yuyv-macro"}));
  command.add_option("--size", options.size, "Frame size WxH in pixels, with --raw");
}

Result<FrameFormat> parseFrameFormat(const FrameOptions& options) {
  FrameFormat format;
  if (options.raw.empty()) {
    if (!options.size.empty()) return Error{"--size goes with --raw"};
    return format;
  }
  if (options.size.empty()) return Error{"--raw needs --size WxH"};
  const auto x = options.size.find('x');
  try {
    std::size_t used = 0;
    format.width = std::stoi(options.size.substr(0, x), &used);
    if (x == std::string::npos || used != x) throw std::invalid_argument("size");
    format.height = std::stoi(options.size.substr(x + 1), &used);
    if (used != options.size.size() - x - 1) throw std::invalid_argument("size");
  } catch (const std::exception&) {
    return Error{"--size '" + options.size + "' is not of the form WxH"};
  }
  if (format.width < 1 || format.height < 1 || format.width > 65535 || format.height > 65535)
    return Error{"--size '" + options.size + "' is outside 1x1..65535x65535"};
  format.raw = options.raw == "yuv444" ? PixelFormat::Ycbcr444
               : options.raw == "yuyv" ? PixelFormat::Yuyv422
                                       : PixelFormat::YuyvMacroPixel;
  if (*format.raw == PixelFormat::Yuyv422 && format.width % 2)
    return Error{"--size: a YUYV frame needs an even width, not " + std::to_string(format.width)};
  return format;
}

Result<LoadedImage> loadFrame(const std::string& path, const FrameFormat& format) {
  if (format.raw) return loadRawImage(path, *format.raw, format.width, format.height);
  return loadImageFile(path);
}

Result<LoadedImage> loadFrameRelit(const std::string& path, const FrameFormat& format,
                                   const LoadedImage& loaded, const Lighting& lighting) {
  if (!format.raw) return loadImageFile(path, lighting);
  LoadedImage out;
  const std::vector<std::uint8_t> relit = relightFrame(loaded.view, lighting);
  out.bytes.assign(relit.begin(), relit.end());
  out.view = loaded.view;
  out.view.data = out.bytes.data();
  out.view.stride = rowBytes(out.view.format, out.view.width);
  return out;
}

std::string stemOf(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

}  // namespace ctab::cli
