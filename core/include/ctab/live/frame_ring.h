// The recorder's history: the last N frames of a live source, to step through while
// the view is frozen. Thread-safe: the capture thread pushes, the editor reads.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <vector>

#include "ctab/live/captured_frame.h"

namespace ctab {

class FrameRing {
 public:
  explicit FrameRing(std::size_t capacity = 250) : capacity_(capacity) {}

  /// @brief Adds the newest frame, dropping the oldest beyond the capacity.
  void push(FramePtr frame);
  /// @brief Oldest first.
  std::vector<FramePtr> snapshot() const;
  /// @brief 0 keeps none.
  void setCapacity(std::size_t frames);
  std::size_t capacity() const;
  std::size_t size() const;
  /// @brief The memory its frames hold.
  std::size_t bytes() const;
  void clear();

 private:
  void trim();
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::deque<FramePtr> frames_;
  std::size_t bytes_ = 0;
};

}  // namespace ctab
