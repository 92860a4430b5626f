#include "ctab/live/video_reader.h"

#include "ctab/image_io.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "ctab/live/network_probe.h"

namespace ctab {
namespace {

// FFmpeg and OpenCV log to stderr on their own ("Stream ends prematurely..."); the
// user reads our one line instead. A user's own setting wins.
void silenceVideoLogs() {
  static const bool done = [] {
    ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);  // AV_LOG_QUIET
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)done;
}

std::string fourccText(double value) {
  const auto code = static_cast<std::uint32_t>(static_cast<std::int64_t>(value));
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    if (c) text += c;
  }
  return text;
}

// The cameras there are, for an error that names a missing one.
std::string connectedCameras() {
  std::string list;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, 5, "video") == 0) list += (list.empty() ? "" : ", ") + entry.path().string();
  }
  return list.empty() ? "no camera is connected" : "cameras here: " + list;
}

class OpenCvReader : public FrameReader {
 public:
  OpenCvReader(SourceInfo info, cv::VideoCapture capture, cv::Mat first)
      : info_(std::move(info)), capture_(std::move(capture)), pending_(std::move(first)) {}

  ReadResult read(CapturedFrame& out) override {
    // The decoder writes into the last frame's memory (a fresh 3.7 MB at 1280x960 would
    // page-fault in again each frame).
    cv::Mat& frame = decoded_;
    if (!pending_.empty()) {
      frame = std::move(pending_);
      pending_ = cv::Mat();
    } else {
      bool ok = false;
      const auto asked = std::chrono::steady_clock::now();
      try {
        ok = capture_.read(frame);
      } catch (const cv::Exception&) {
        ok = false;
      }
      if (!ok || frame.empty()) return stopped(std::chrono::steady_clock::now() - asked);
    }
    // Every consumer (the segmenter's buffers, the recorder, the editor's views) was
    // sized by the first frame: a source whose size changes is a different source.
    if (frame.cols != info_.width || frame.rows != info_.height)
      return {ReadOutcome::Failed, info_.spec.location + ": the frame size changed from " +
                                       std::to_string(info_.width) + "x" +
                                       std::to_string(info_.height) + " to " +
                                       std::to_string(frame.cols) + "x" +
                                       std::to_string(frame.rows) + " after " +
                                       std::to_string(frames_) + " frames"};
    ++frames_;
    if (frame.channels() == 1) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
    if (frame.depth() != CV_8U || (frame.channels() != 3 && frame.channels() != 4))
      return {ReadOutcome::Failed, info_.spec.location + ": frames of an unsupported pixel type"};
    captureFromPixels(frame.data, frame.cols, frame.rows, static_cast<int>(frame.step),
                      frame.channels(), ChannelOrder::Bgr, out);
    if (info_.paced) out.sourceMs = capture_.get(cv::CAP_PROP_POS_MSEC);
    return {};
  }

  const SourceInfo& info() const override { return info_; }

  bool rewind() override {
    if (!info_.seekable) return false;
    return capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
  }

 private:
  // Why the read ended: a failed read that took the whole read time-out waited for a
  // frame that never came (a stalled server); a quick one met a closed stream.
  ReadResult stopped(std::chrono::steady_clock::duration waited) const {
    const std::string& where = info_.spec.location;
    const bool stalled = waited >= std::chrono::milliseconds(kStreamReadTimeoutMs * 9 / 10);
    switch (info_.spec.kind) {
      case SourceKind::File:
        return {ReadOutcome::End, where + ": ended after " + std::to_string(frames_) + " frames"};
      case SourceKind::Device:
        if (::access(where.c_str(), F_OK) != 0)
          return {ReadOutcome::Failed, where + ": the camera was unplugged"};
        return {ReadOutcome::Failed, where + ": the camera stopped sending frames"};
      default:
        if (stalled)
          return {ReadOutcome::Failed, where + ": no frame for " +
                                           std::to_string(kStreamReadTimeoutMs / 1000) +
                                           " s after " + std::to_string(frames_) +
                                           " frames (the server stopped sending)"};
        return {ReadOutcome::Failed,
                where + ": the server closed the stream after " + std::to_string(frames_) + " frames"};
    }
  }

  SourceInfo info_;
  cv::VideoCapture capture_;
  cv::Mat pending_;
  cv::Mat decoded_;
  std::uint64_t frames_ = 0;
};

Status checkFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return fileError(path, "no such file");
  if (std::filesystem::is_directory(path, ec))
    return fileError(path, "is a folder, not a video (open it as a watched folder)");
  if (::access(path.c_str(), R_OK) != 0) return fileError(path, "cannot be read: permission denied");
  if (std::filesystem::file_size(path, ec) == 0) return fileError(path, "file is empty");
  return {};
}

Status checkDevice(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return fileError(path, "no such camera (" + connectedCameras() + ")");
  if (!S_ISCHR(st.st_mode)) return fileError(path, "is not a camera device");
  if (::access(path.c_str(), R_OK | W_OK) != 0)
    return fileError(path, "permission denied (add yourself to the 'video' group)");
  return {};
}

}  // namespace

Result<std::unique_ptr<FrameReader>> openVideoSource(const SourceSpec& spec) {
  silenceVideoLogs();
  const std::string& where = spec.location;
  SourceInfo info;
  info.spec = spec;
  info.description = std::string(sourceKindName(spec.kind)) + " " + where;
  cv::VideoCapture capture;
  try {
    switch (spec.kind) {
      case SourceKind::Folder:
        return fileError(where, "is a folder: it is watched for frames, not played");
      case SourceKind::File:
        if (Status s = checkFile(where); !s) return s.error();
        capture.open(where, cv::CAP_FFMPEG);
        if (!capture.isOpened())
          return fileError(where, "not a video that OpenCV's FFmpeg back-end can read");
        info.paced = info.seekable = true;
        break;
      case SourceKind::Url:
        if (Status s = probeStreamHost(where, kStreamReadTimeoutMs); !s) return s.error();
        {
          const auto asked = std::chrono::steady_clock::now();
          capture.open(where, cv::CAP_FFMPEG,
                       {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, kStreamOpenTimeoutMs,
                        cv::CAP_PROP_READ_TIMEOUT_MSEC, kStreamReadTimeoutMs});
          // A server that takes the connection and then sends nothing makes FFmpeg wait
          // its whole time-out; one that sends what is not video fails at once.
          const bool waited = std::chrono::steady_clock::now() - asked >=
                              std::chrono::milliseconds(kStreamOpenTimeoutMs * 9 / 10);
          if (!capture.isOpened())
            return fileError(where, waited ? "connected, but no frame came in " +
                                                 std::to_string(kStreamOpenTimeoutMs / 1000) +
                                                 " s (the server sends nothing)"
                                           : "the server answered but sent no video that FFmpeg "
                                             "can read");
        }
        break;
      case SourceKind::Device:
        if (Status s = checkDevice(where); !s) return s.error();
        capture.open(where, cv::CAP_V4L2);
        if (!capture.isOpened())
          return fileError(where, "cannot capture from it (another program uses it, or it is "
                                  "not a capture device)");
        if (spec.width > 0 && spec.height > 0) {
          capture.set(cv::CAP_PROP_FRAME_WIDTH, spec.width);
          capture.set(cv::CAP_PROP_FRAME_HEIGHT, spec.height);
        }
        if (spec.fps > 0) capture.set(cv::CAP_PROP_FPS, spec.fps);
        break;
    }
  } catch (const cv::Exception& e) {
    return fileError(where, "cannot be opened: " + e.msg);
  }
  cv::Mat first;
  bool read = false;
  try {
    read = capture.read(first);
  } catch (const cv::Exception&) {
    read = false;
  }
  if (!read || first.empty())
    return fileError(where, spec.kind == SourceKind::File ? "holds no frame that can be decoded"
                            : spec.kind == SourceKind::Url
                                ? "opened, but no frame came in " +
                                      std::to_string(kStreamReadTimeoutMs / 1000) + " s"
                                : "opened, but sent no frame");
  if (const std::string problem = imageSizeProblem(first.cols, first.rows); !problem.empty())
    return fileError(where, "frame " + problem);
  info.width = first.cols;
  info.height = first.rows;
  info.fps = capture.get(cv::CAP_PROP_FPS);
  if (!(info.fps > 0 && info.fps < 1000)) info.fps = 0;
  info.codec = fourccText(capture.get(cv::CAP_PROP_FOURCC));
  info.lossy = isLossyCodec(info.codec);
  return std::unique_ptr<FrameReader>(
      std::make_unique<OpenCvReader>(std::move(info), std::move(capture), std::move(first)));
}

}  // namespace ctab
