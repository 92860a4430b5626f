// Reading the frames that segment, bench and later commands take as INPUT...: image
// files by default, headerless camera frames with --raw FORMAT --size WxH.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "ctab/image_io.h"
#include "ctab/lighting.h"

namespace ctab::cli {

struct FrameOptions {
  std::string raw;   ///< empty: image files; else yuv444, yuyv or yuyv-macro
  std::string size;  ///< WxH, with --raw
};

/// Adds --raw and --size to a command.
void addFrameOptions(CLI::App& command, FrameOptions& options);

/// The parsed --raw/--size; an error message when they do not fit together.
struct FrameFormat {
  std::optional<PixelFormat> raw;
  int width = 0, height = 0;
};
Result<FrameFormat> parseFrameFormat(const FrameOptions& options);

Result<LoadedImage> loadFrame(const std::string& path, const FrameFormat& format);

/// The frame at `path` under other light, as ctab relight writes it: an image file's
/// own RGB relit, a raw frame's bytes (`loaded`, the frame as loadFrame gave it).
Result<LoadedImage> loadFrameRelit(const std::string& path, const FrameFormat& format,
                                   const LoadedImage& loaded, const Lighting& lighting);

/// "dir/name.ext" -> "name": what output files of an input are named after.
std::string stemOf(const std::string& path);

}  // namespace ctab::cli
