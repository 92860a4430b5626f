#include "ctab/live/frame_recorder.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "ctab/image_io.h"

namespace ctab {

Status writeCapturedFrame(const std::string& path, const CapturedFrame& frame) {
  // zlib level 1: a 640x480 frame in a few milliseconds, so a recorder keeps up.
  return writePackedPng(path, frame.bgrx.data(), frame.width, frame.height, 4, ChannelOrder::Bgr, 1);
}

std::string numberedFramePath(const std::string& folder, const std::string& stem,
                              std::size_t number) {
  char tail[32];
  std::snprintf(tail, sizeof tail, "_%06zu.png", number);
  return (std::filesystem::path(folder) / (stem + tail)).string();
}

std::size_t nextFrameNumber(const std::string& folder, const std::string& stem) {
  // A second recording with the same stem goes on after the first, never over it.
  std::size_t next = 1;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    std::size_t number = 0;
    char tail[8] = {};
    if (name.compare(0, stem.size() + 1, stem + "_") == 0 &&
        std::sscanf(name.c_str() + stem.size() + 1, "%zu.%4s", &number, tail) == 2 &&
        std::string(tail) == "png")
      next = std::max(next, number + 1);
  }
  return next;
}

FrameRecorder::FrameRecorder(std::string folder, std::string stem, std::size_t budgetBytes)
    : folder_(std::move(folder)), stem_(std::move(stem)), budget_(budgetBytes) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  next_ = nextFrameNumber(folder_, stem_);
  thread_ = std::thread([this] { run(); });
}

FrameRecorder::~FrameRecorder() {
  finish();
}

void FrameRecorder::add(FramePtr frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finishing_) return;
  if (queuedBytes_ + frame->bytes() > budget_ && !queue_.empty()) {
    ++report_.dropped;
    return;
  }
  queuedBytes_ += frame->bytes();
  queue_.push_back(std::move(frame));
  wake_.notify_one();
}

void FrameRecorder::run() {
  for (;;) {
    FramePtr frame;
    std::string path;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return finishing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // finishing, and all written
      frame = std::move(queue_.front());
      queue_.pop_front();
      queuedBytes_ -= frame->bytes();
      path = numberedFramePath(folder_, stem_, next_++);
    }
    const Status written = writeCapturedFrame(path, *frame);
    std::lock_guard<std::mutex> lock(mutex_);
    if (written)
      ++report_.written;
    else if (report_.firstError.empty())
      report_.firstError = written.error().message;
  }
}

FrameRecorder::Report FrameRecorder::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    finishing_ = true;
    wake_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  return progress();
}

FrameRecorder::Report FrameRecorder::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return report_;
}

}  // namespace ctab
