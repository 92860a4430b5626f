// The buffers of a live source's frames, used again: a 1280x960 frame holds 8.6 MB,
// and memory handed back to the system after each dropped frame page-faults in again
// for the next one (4.8 ms a frame, measured: docs/PERFORMANCE.md). Thread-safe: the
// capture thread takes frames, whichever thread lets a frame go last gives it back.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "ctab/live/captured_frame.h"

namespace ctab {

class FramePool : public std::enable_shared_from_this<FramePool> {
 public:
  /// @brief A pool that keeps at most `spare` unused frames.
  static std::shared_ptr<FramePool> create(std::size_t spare = 3);

  /// @brief A frame to fill: a given-back one (its contents stale) or a new one.
  std::unique_ptr<CapturedFrame> take();
  /// @brief Shares a filled frame; when its last holder lets go, its buffers come
  /// back here (or are freed once the pool is gone or full).
  FramePtr share(std::unique_ptr<CapturedFrame> frame);

  std::size_t spare() const;
  /// @brief How many take() calls were given a used frame.
  std::size_t reused() const;

 private:
  explicit FramePool(std::size_t spare) : keep_(spare) {}
  void giveBack(CapturedFrame* frame);

  mutable std::mutex mutex_;
  std::size_t keep_;
  std::vector<std::unique_ptr<CapturedFrame>> free_;
  std::size_t reused_ = 0;
};

}  // namespace ctab
