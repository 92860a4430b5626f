// Reading the frames that segment, bench and later commands take as INPUT...: image
// files by default, headerless camera frames with --raw FORMAT --size WxH.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "ctab/image_io.h"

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

/// "dir/name.ext" -> "name": what output files of an input are named after.
std::string stemOf(const std::string& path);

}  // namespace ctab::cli
