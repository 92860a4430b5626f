// Pass 6: each united label's statistics merged into its root's, and the blobs
// written from the roots'. A file pair of its own because the x86 build
// (blob_records_x86.cpp) needs AVX2 and the portable one the baseline target.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "ctab/segmentation.h"

#include "segmenter_internal.h"

namespace ctab::detail {

/// Adds a non-root label's statistics to its root's.
inline void addToRoot(LabelStats* stats, std::uint32_t* parent, std::uint32_t label) {
  LabelStats& r = stats[findRoot(parent, label)];
  const LabelStats& s = stats[label];
  r.area += s.area;
  r.runs += s.runs;
  r.negX0 = std::max(r.negX0, s.negX0);
  r.x1 = std::max(r.x1, s.x1);
  r.y0 = std::min(r.y0, s.y0);
  r.y1 = std::max(r.y1, s.y1);
  r.twiceSumX += s.twiceSumX;
  r.sumY += s.sumY;
}

/// Adds each non-root label's statistics to its root's (labels that never met are
/// their own roots: most of them).
void mergeIntoRoots(LabelStats* stats, std::uint32_t* parent, std::uint32_t labels);
/// Writes one blob per root label (parent[l] == l) of at least minArea pixels, in label
/// order, to out (room for `labels` blobs); returns how many.
std::size_t writeBlobs(const LabelStats* stats, const std::uint32_t* parent, std::uint32_t labels,
                       std::uint32_t minArea, Blob* out);

#if defined(__x86_64__)
/// The same with AVX2: the roots are skipped eight at a time; one permute places a
/// blob's integer fields, one division its centroid (the same, correctly rounded,
/// quotients).
void mergeIntoRootsAvx2(LabelStats* stats, std::uint32_t* parent, std::uint32_t labels);
std::size_t writeBlobsAvx2(const LabelStats* stats, const std::uint32_t* parent,
                           std::uint32_t labels, std::uint32_t minArea, Blob* out);
#endif

}  // namespace ctab::detail
