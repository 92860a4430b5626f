// What a live source is, from the one string a user types or a script passes: a URL
// (a robot's or an IP camera's stream: HTTP MJPEG, RTSP...), a camera device
// (/dev/videoN), a folder to watch as frames arrive in it, or a video file.
#pragma once

#include <string>

namespace ctab {

enum class SourceKind { File, Url, Device, Folder };

struct SourceSpec {
  SourceKind kind = SourceKind::File;
  std::string location;  ///< the path, URL or device as given
  bool loop = false;     ///< a file starts again at its end
  int width = 0, height = 0;  ///< a camera's requested size (0: what it offers first)
  double fps = 0;             ///< a camera's requested rate (0: its default)
};

/// @brief "scheme://..." is a URL, /dev/video* a camera, an existing folder a watched
/// folder, anything else a video file.
SourceSpec classifySource(const std::string& text);

/// @brief "video file", "stream", "camera", "watched folder".
const char* sourceKindName(SourceKind kind);

/// @brief Whether frames of this codec (a four-character code as OpenCV reports it:
/// "MJPG", "h264", "FFV1", "YUYV"...) have lost colour to compression. Unknown codes
/// count as lossy: a warning too many is cheaper than a table tuned on artefacts.
bool isLossyCodec(const std::string& fourcc);

/// @brief The codec as users know it, from its four-character code: "MJPEG" for MJPG,
/// mjpe, AVRN and the like, "H.264", "H.265", "MPEG-4", "VP8", "VP9"; other codes as
/// written, upper-cased; "raw" for none.
std::string codecName(const std::string& fourcc);

}  // namespace ctab
