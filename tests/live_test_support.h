// Live sources the tests make for themselves: short videos written with OpenCV's
// VideoWriter from the sample images, and a reader that produces frames on demand.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "ctab/live/video_reader.h"

namespace ctab::test {

/// The sample images, in order, repeated to `frames`.
inline std::vector<cv::Mat> sampleFrames(int frames) {
  std::vector<cv::Mat> images;
  for (int i = 0; i < frames; ++i) {
    const std::string path = std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_00" +
                             std::to_string(1 + i % 5) + ".png";
    images.push_back(cv::imread(path, cv::IMREAD_COLOR));
  }
  return images;
}

/// A video of the sample images; MJPEG by default (lossy, as a robot's stream is).
inline bool writeSampleVideo(const std::string& path, int frames, double fps,
                             int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G')) {
  const std::vector<cv::Mat> images = sampleFrames(frames);
  cv::VideoWriter writer(path, cv::CAP_FFMPEG, fourcc, fps, images.front().size());
  if (!writer.isOpened()) return false;
  for (const cv::Mat& image : images) writer.write(image);
  writer.release();
  return true;
}

/// Frames on demand: each read waits until the test allows one more (or, unlimited,
/// returns at once), and paints the frame's number into its first pixels' red.
class GatedReader : public FrameReader {
 public:
  GatedReader(int width, int height, bool unlimited) : unlimited_(unlimited) {
    info_.spec.kind = SourceKind::Url;
    info_.spec.location = "test://gated";
    info_.description = "test source";
    info_.width = width;
    info_.height = height;
  }
  ReadResult read(CapturedFrame& out) override {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return unlimited_ || allowed_ > 0 || ended_; });
      if (ended_) return {ReadOutcome::Failed, "test://gated: the test ended it"};
      if (!unlimited_) --allowed_;
    }
    std::vector<std::uint8_t> rgb(std::size_t(info_.width) * info_.height * 3, 90);
    rgb[0] = std::uint8_t(made_ & 255);
    rgb[1] = std::uint8_t((made_ >> 8) & 255);
    ++made_;
    captureFromPixels(rgb.data(), info_.width, info_.height, info_.width * 3, 3,
                      ChannelOrder::Rgb, out);
    return {};
  }
  const SourceInfo& info() const override { return info_; }
  void allow(int frames) {
    std::lock_guard<std::mutex> lock(mutex_);
    allowed_ += frames;
    wake_.notify_all();
  }
  void end() {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    wake_.notify_all();
  }
  /// The number painted into a frame.
  static int numberOf(const CapturedFrame& f) {
    const auto rgb = f.rgbAt(0, 0);
    return rgb[0] | (rgb[1] << 8);
  }

 private:
  SourceInfo info_;
  bool unlimited_;
  std::mutex mutex_;
  std::condition_variable wake_;
  int allowed_ = 0;
  bool ended_ = false;
  int made_ = 0;
};

}  // namespace ctab::test
