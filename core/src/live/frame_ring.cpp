#include "ctab/live/frame_ring.h"

namespace ctab {

void FrameRing::push(FramePtr frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (capacity_ == 0) return;
  bytes_ += frame->bytes();
  frames_.push_back(std::move(frame));
  trim();
}

void FrameRing::trim() {
  while (frames_.size() > capacity_) {
    bytes_ -= frames_.front()->bytes();
    frames_.pop_front();
  }
}

std::vector<FramePtr> FrameRing::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {frames_.begin(), frames_.end()};
}

void FrameRing::setCapacity(std::size_t frames) {
  std::lock_guard<std::mutex> lock(mutex_);
  capacity_ = frames;
  trim();
}

std::size_t FrameRing::capacity() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return capacity_;
}

std::size_t FrameRing::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_.size();
}

std::size_t FrameRing::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

void FrameRing::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
  bytes_ = 0;
}

}  // namespace ctab
