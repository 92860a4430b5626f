#include "ctab/segmentation_summary.h"

#include <algorithm>

namespace ctab {

SegmentationSummary summarize(const Segmentation& seg) {
  SegmentationSummary s;
  s.pixels = static_cast<std::uint64_t>(seg.width) * seg.height;
  s.blobs = seg.blobs.size();
  std::uint64_t classified = 0;
  for (const Run& r : seg.rawRuns.runs) {
    classified += static_cast<std::uint64_t>(r.length());
    if (isAmbiguous(r.cls)) s.ambiguous += static_cast<std::uint64_t>(r.length());
  }
  s.none = s.pixels - classified;
  // A resolved pixel is one that was ambiguous and now has exactly one class: walk
  // each row's ambiguous raw runs against the resolved runs of the same row.
  for (int y = 0; y < seg.height && s.ambiguous > 0; ++y) {
    std::size_t j = seg.runs.rowBegin(y);
    const std::size_t jEnd = seg.runs.rowEnd(y);
    for (std::size_t i = seg.rawRuns.rowBegin(y); i < seg.rawRuns.rowEnd(y); ++i) {
      const Run& a = seg.rawRuns.runs[i];
      if (!isAmbiguous(a.cls)) continue;
      while (j < jEnd && seg.runs.runs[j].x1 <= a.x0)
        ++j;
      for (std::size_t k = j; k < jEnd && seg.runs.runs[k].x0 < a.x1; ++k) {
        const Run& b = seg.runs.runs[k];
        if (isAmbiguous(b.cls)) continue;  // plain mode keeps ambiguous runs as they are
        s.resolved += static_cast<std::uint64_t>(std::min(a.x1, b.x1) - std::max(a.x0, b.x0));
      }
    }
  }
  return s;
}

}  // namespace ctab
