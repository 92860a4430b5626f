// What share of a frame the table classifies, leaves ambiguous, or resolves: the
// figures the editor's statistics panel shows for the current image.
#pragma once

#include <cstdint>

#include "ctab/segmentation.h"

namespace ctab {

struct SegmentationSummary {
  std::uint64_t pixels = 0;
  std::uint64_t none = 0;       ///< raw class none
  std::uint64_t ambiguous = 0;  ///< raw class ambiguous (two or more members)
  std::uint64_t resolved = 0;   ///< of those, the pixels that resolution gave a class
  std::uint64_t blobs = 0;
};

/// @brief Counts over one segmentation result (from its runs, not its pixels).
SegmentationSummary summarize(const Segmentation& seg);

}  // namespace ctab
