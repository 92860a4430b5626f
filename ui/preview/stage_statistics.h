// Per-stage times of the live segmentation since the editor started: last, min,
// max and mean, as the statistics panel shows them (the paper's Fig. 3 columns).
#pragma once

#include <array>
#include <cstdint>

#include "ctab/segmentation.h"

namespace studio {

class StageStatistics {
 public:
  static constexpr int kRows = ctab::StageTimings::kStages + 1;  ///< stages, then total
  void add(const ctab::StageTimings& timings);
  std::uint64_t frames() const { return frames_; }
  double last(int row) const { return last_[static_cast<std::size_t>(row)]; }
  double min(int row) const { return min_[static_cast<std::size_t>(row)]; }
  double max(int row) const { return max_[static_cast<std::size_t>(row)]; }
  double mean(int row) const;

 private:
  std::array<double, kRows> last_{}, min_{}, max_{}, sum_{};
  std::uint64_t frames_ = 0;
};

}  // namespace studio
