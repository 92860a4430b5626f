#include "ctab/live/source_spec.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

namespace ctab {

SourceSpec classifySource(const std::string& text) {
  SourceSpec spec;
  spec.location = text;
  const auto scheme = text.find("://");
  std::error_code ec;
  if (scheme != std::string::npos && scheme > 0 &&
      std::all_of(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(scheme),
                  [](unsigned char c) { return std::isalnum(c) || c == '+' || c == '-'; })) {
    spec.kind = text.compare(0, 7, "file://") == 0 ? SourceKind::File : SourceKind::Url;
    if (spec.kind == SourceKind::File) spec.location = text.substr(7);
  } else if (text.compare(0, 10, "/dev/video") == 0) {
    spec.kind = SourceKind::Device;
  } else if (std::filesystem::is_directory(text, ec)) {
    spec.kind = SourceKind::Folder;
  }
  return spec;
}

const char* sourceKindName(SourceKind kind) {
  switch (kind) {
    case SourceKind::File:
      return "video file";
    case SourceKind::Url:
      return "stream";
    case SourceKind::Device:
      return "camera";
    case SourceKind::Folder:
      return "watched folder";
  }
  return "source";
}

bool isLossyCodec(const std::string& fourcc) {
  // Uncompressed pixel formats and lossless codecs, as OpenCV's FFmpeg and V4L2
  // back-ends name them (lower-cased, trailing spaces and NULs dropped; no code at
  // all is raw video).
  static const std::array<const char*, 22> lossless = {
      "",     "raw",  "rawv", "dib",  "bgr3", "rgb3", "bgr", "rgb",  "yuyv", "yuy2", "uyvy",
      "yvyu", "i420", "iyuv", "yv12", "nv12", "y800", "grey", "ffv1", "png",  "mpng", "hfyu"};
  std::string code;
  for (char c : fourcc)
    if (c != '\0') code += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  while (!code.empty() && code.back() == ' ') code.pop_back();
  return std::find(lossless.begin(), lossless.end(), code) == lossless.end();
}

std::string codecName(const std::string& fourcc) {
  std::string code;
  for (char c : fourcc)
    if (c != '\0' && c != ' ') code += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // FFmpeg's and V4L2's tags for the same codecs (an HTTP MJPEG stream says "mjpe").
  static const std::array<std::pair<const char*, const char*>, 21> known = {{
      {"mjpg", "MJPEG"}, {"mjpe", "MJPEG"}, {"mjpa", "MJPEG"}, {"mjpb", "MJPEG"},
      {"jpeg", "MJPEG"}, {"avrn", "MJPEG"}, {"dmb1", "MJPEG"}, {"h264", "H.264"},
      {"avc1", "H.264"}, {"x264", "H.264"}, {"hevc", "H.265"}, {"h265", "H.265"},
      {"hev1", "H.265"}, {"hvc1", "H.265"}, {"mp4v", "MPEG-4"}, {"fmp4", "MPEG-4"},
      {"xvid", "MPEG-4"}, {"divx", "MPEG-4"}, {"vp80", "VP8"}, {"vp90", "VP9"},
      {"av01", "AV1"}}};
  if (code.empty()) return "raw";
  for (const auto& [tag, name] : known)
    if (code == tag) return name;
  std::string upper = code;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return upper;
}

}  // namespace ctab
