#include "preview/stage_statistics.h"

#include <algorithm>

namespace studio {

void StageStatistics::add(const ctab::StageTimings& timings) {
  const auto stages = timings.values();
  for (int row = 0; row < kRows; ++row) {
    const double v = row < ctab::StageTimings::kStages ? stages[static_cast<std::size_t>(row)]
                                                       : timings.total();
    const auto i = static_cast<std::size_t>(row);
    last_[i] = v;
    min_[i] = frames_ ? std::min(min_[i], v) : v;
    max_[i] = frames_ ? std::max(max_[i], v) : v;
    sum_[i] += v;
  }
  ++frames_;
}

double StageStatistics::mean(int row) const {
  return frames_ ? sum_[static_cast<std::size_t>(row)] / static_cast<double>(frames_) : 0.0;
}

}  // namespace studio
