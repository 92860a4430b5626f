// A slow, obviously-correct segmentation at the pixel level, straight from
// shared/spec/segmentation.md: flood fills and explicit neighbour counting, no runs.
#pragma once

#include "ctab/segmentation.h"

namespace ctab::test {

struct ReferenceSegmentation {
  ClassImage raw;
  ClassImage resolved;
  std::vector<Blob> blobs;
};

ReferenceSegmentation referenceSegment(const ImageView& image, const ColorTable& table,
                                       const SegmenterOptions& options);

}  // namespace ctab::test
