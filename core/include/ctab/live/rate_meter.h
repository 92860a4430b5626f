// Frames per second over the last second, as SSL-Vision's "Capture: X fps | Display:
// Y fps" shows them. Times are given, so that a test can drive it with a clock of its
// own; thread-safe, as the capture thread ticks while the editor reads.
#pragma once

#include <chrono>
#include <deque>
#include <mutex>

namespace ctab {

class RateMeter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RateMeter(Clock::duration window = std::chrono::seconds(1)) : window_(window) {}

  void tick(Clock::time_point at = Clock::now());
  /// @brief Events per second in the window that ends at `now`; 0 before two events.
  double rate(Clock::time_point now = Clock::now()) const;
  void reset();

 private:
  void forget(Clock::time_point now) const;
  Clock::duration window_;
  mutable std::mutex mutex_;
  mutable std::deque<Clock::time_point> ticks_;
};

}  // namespace ctab
