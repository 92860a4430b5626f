#include "ctab/live/rate_meter.h"

namespace ctab {

void RateMeter::tick(Clock::time_point at) {
  std::lock_guard<std::mutex> lock(mutex_);
  ticks_.push_back(at);
  forget(at);
}

void RateMeter::forget(Clock::time_point now) const {
  while (!ticks_.empty() && now - ticks_.front() > window_) ticks_.pop_front();
}

double RateMeter::rate(Clock::time_point now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  forget(now);
  if (ticks_.size() < 2) return 0;
  // Intervals between the ticks in the window: exact for a steady source, and a
  // source that stopped falls to 0 once its last tick leaves the window.
  const double span = std::chrono::duration<double>(ticks_.back() - ticks_.front()).count();
  return span > 0 ? static_cast<double>(ticks_.size() - 1) / span : 0;
}

void RateMeter::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  ticks_.clear();
}

}  // namespace ctab
