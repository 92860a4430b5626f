// Pass 6's last step: the blobs written from the root labels' statistics. Its own
// file pair because the x86 build of it (blob_records_x86.cpp) needs AVX2 and the
// portable one the baseline target.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ctab/segmentation.h"

namespace ctab::detail {

/// Writes one blob per root label (parent[l] == l) of at least minArea pixels, in label
/// order, to out (room for `labels` blobs); returns how many.
std::size_t writeBlobs(const LabelStats* stats, const std::uint32_t* parent, std::uint32_t labels,
                       std::uint32_t minArea, Blob* out);

#if defined(__x86_64__)
/// The same with AVX2: one permute places the integer fields, one division the
/// centroid (the same, correctly rounded, quotients).
std::size_t writeBlobsAvx2(const LabelStats* stats, const std::uint32_t* parent,
                           std::uint32_t labels, std::uint32_t minArea, Blob* out);
bool blobRecordsAvx2Supported();
#endif

}  // namespace ctab::detail
