#include "ctab/live/frame_pool.h"

namespace ctab {

std::shared_ptr<FramePool> FramePool::create(std::size_t spare) {
  return std::shared_ptr<FramePool>(new FramePool(spare));
}

std::unique_ptr<CapturedFrame> FramePool::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.empty()) return std::make_unique<CapturedFrame>();
  std::unique_ptr<CapturedFrame> frame = std::move(free_.back());
  free_.pop_back();
  ++reused_;
  return frame;
}

FramePtr FramePool::share(std::unique_ptr<CapturedFrame> frame) {
  // The deleter holds the pool weakly: a frame may outlive its source (a canvas keeps
  // the last one shown), and then it is simply freed.
  std::weak_ptr<FramePool> pool = weak_from_this();
  return FramePtr(frame.release(), [pool](const CapturedFrame* done) {
    auto* frame = const_cast<CapturedFrame*>(done);  // made non-const by take()
    if (auto alive = pool.lock())
      alive->giveBack(frame);
    else
      delete frame;
  });
}

void FramePool::giveBack(CapturedFrame* frame) {
  std::unique_ptr<CapturedFrame> owned(frame);
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.size() < keep_) free_.push_back(std::move(owned));
}

std::size_t FramePool::spare() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return free_.size();
}

std::size_t FramePool::reused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reused_;
}

}  // namespace ctab
