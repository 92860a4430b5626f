#include "blob_records.h"

namespace ctab::detail {

void mergeIntoRoots(LabelStats* stats, std::uint32_t* parent, std::uint32_t labels) {
  for (std::uint32_t l = 0; l < labels; ++l)
    if (parent[l] != l) addToRoot(stats, parent, l);
}

std::size_t writeBlobs(const LabelStats* stats, const std::uint32_t* parent, std::uint32_t labels,
                       std::uint32_t minArea, Blob* out) {
  std::size_t kept = 0;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const LabelStats& s = stats[l];
    if (parent[l] != l || s.area < minArea) continue;
    Blob& b = out[kept++];
    b.cls = s.cls;
    b.area = s.area;
    b.x0 = -s.negX0;
    b.y0 = s.y0;
    b.x1 = s.x1;
    b.y1 = s.y1;
    b.cx = static_cast<double>(s.twiceSumX) / (2.0 * s.area);
    b.cy = static_cast<double>(s.sumY) / s.area;
    b.runs = s.runs;
  }
  return kept;
}

}  // namespace ctab::detail
