// Frames from a video file, a network stream or a camera, through OpenCV's VideoCapture
// (its FFmpeg back-end for files and URLs, V4L2 for /dev/videoN). Each frame comes as
// the decoder gives it, converted once to YCbCr for the segmenter; a source that cannot
// be opened says which and why in one line.
#pragma once

#include <memory>
#include <string>

#include "ctab/live/captured_frame.h"
#include "ctab/live/source_spec.h"
#include "ctab/result.h"

namespace ctab {

/// What a source is, once open.
struct SourceInfo {
  SourceSpec spec;
  std::string description;  ///< "video file run.avi", "stream http://...", "camera /dev/video0"
  int width = 0, height = 0;
  double fps = 0;           ///< 0 when the source does not say
  std::string codec;        ///< its four-character code, e.g. "MJPG"
  bool lossy = false;       ///< see isLossyCodec
  bool paced = false;       ///< a file: played at its own rate by the reader's user
  bool seekable = false;    ///< a file: can start again (looping)
};

enum class ReadOutcome { Frame, End, Failed };

struct ReadResult {
  ReadOutcome outcome = ReadOutcome::Frame;
  std::string why;  ///< for End and Failed: one line naming the source
};

/// A source of frames, read one at a time by one thread. Tests make their own.
class FrameReader {
 public:
  virtual ~FrameReader() = default;
  /// @brief The next frame into `out` (its sequence and times are the reader's user's).
  virtual ReadResult read(CapturedFrame& out) = 0;
  virtual const SourceInfo& info() const = 0;
  /// @brief Back to the first frame; false when the source cannot.
  virtual bool rewind() { return false; }
};

/// @brief Opens a file, URL or device (not a folder: that is FolderWatch's). Reads the
/// first frame to prove the source gives frames; it is the first that read() returns.
Result<std::unique_ptr<FrameReader>> openVideoSource(const SourceSpec& spec);

/// @brief The network timeouts openVideoSource uses: a stream that does not answer,
/// or stops sending, for this long is reported as gone.
constexpr int kStreamOpenTimeoutMs = 5000;
constexpr int kStreamReadTimeoutMs = 3000;

}  // namespace ctab
