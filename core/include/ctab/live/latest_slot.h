// The hand-over between a capture thread and its consumer: one slot, the newest value
// wins. A value put while the last one still waits replaces it, so however slow the
// consumer, at most one value waits and the one it takes is the newest (a queue would
// grow, and show ever older frames).
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace ctab {

template <class T>
class LatestSlot {
 public:
  /// @brief Puts a value; true when the slot was empty (the consumer needs waking),
  /// false when it replaced one that waited.
  bool put(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool wasEmpty = !value_.has_value();
    if (!wasEmpty) ++replaced_;
    value_ = std::move(value);
    return wasEmpty;
  }
  /// @brief The waiting value, if any; the slot is empty afterwards.
  std::optional<T> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<T> out = std::move(value_);
    value_.reset();
    return out;
  }
  /// @brief How many values were replaced before anyone took them (dropped frames).
  std::uint64_t replaced() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return replaced_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<T> value_;
  std::uint64_t replaced_ = 0;
};

}  // namespace ctab
