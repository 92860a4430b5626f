// The editor's "what happened at this pixel?" query, on the state the segmenter keeps
// from its last frame: no pass runs again, so it costs two binary searches.
#include <algorithm>

#include "ctab/segmentation.h"

namespace ctab {
namespace {

// The run of row y that covers column x, or nullptr (class none there).
const Run* runAt(const RunList& list, int x, int y, std::size_t* index = nullptr) {
  const auto first = list.runs.begin() + static_cast<std::ptrdiff_t>(list.rowBegin(y));
  const auto last = list.runs.begin() + static_cast<std::ptrdiff_t>(list.rowEnd(y));
  const auto it = std::upper_bound(first, last, x, [](int px, const Run& r) { return px < r.x1; });
  if (it == last || it->x0 > x) return nullptr;
  if (index) *index = static_cast<std::size_t>(it - list.runs.begin());
  return &*it;
}

}  // namespace

PixelExplanation Segmenter::explain(const Segmentation& seg, int x, int y) const {
  PixelExplanation e;
  if (x < 0 || y < 0 || x >= seg.width || y >= seg.height ||
      seg.rawRuns.rowStart.size() != static_cast<std::size_t>(seg.height) + 1)
    return e;
  std::size_t rawIndex = 0;
  const Run* raw = runAt(seg.rawRuns, x, y, &rawIndex);
  e.raw = raw ? raw->cls : ClassBits{0};
  if (const Run* resolved = runAt(seg.runs, x, y)) e.resolved = resolved->cls;
  e.threshold = options_.threshold;
  if (!raw || !isAmbiguous(raw->cls) || options_.mode != SegmentationMode::Ambiguous ||
      regionCount_ == 0)
    return e;
  // The row's ambiguous runs are listed in ascending raw-run order; after totalVotes()
  // every label points at its region's root, which holds the region's votes.
  const auto first = ambiguousRuns_.begin() + ambiguousRowStart_[static_cast<std::size_t>(y)];
  const auto last = ambiguousRuns_.begin() + ambiguousRowStart_[static_cast<std::size_t>(y) + 1];
  const auto it = std::lower_bound(first, last, static_cast<std::uint32_t>(rawIndex));
  if (it == last || *it != rawIndex) return e;
  const auto k = static_cast<std::uint32_t>(it - ambiguousRuns_.begin());
  const std::uint32_t region = regionParent_[ambiguousLabel_[k]];
  e.votedRegion = true;
  std::copy_n(&votes_[static_cast<std::size_t>(region) * kMaxClasses], kMaxClasses,
              e.votes.begin());
  const std::uint32_t m = ambiguousRowStart_[static_cast<std::size_t>(seg.height)];
  for (std::uint32_t j = 0; j < m; ++j)
    e.regionRuns += regionParent_[ambiguousLabel_[j]] == region;
  return e;
}

}  // namespace ctab
