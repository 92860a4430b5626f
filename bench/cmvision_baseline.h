// A baseline in CMVision's design (Bruce, Balch and Veloso, 2000), written here for
// comparison: classify into a class image, run-length encode every row (background
// runs included), union-find of overlapping equal runs, then region statistics.
#pragma once

#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab::bench {

struct CmvRegion {
  ClassBits cls;
  int area, x0, y0, x1, y1;
  double cx, cy;
};

class CmvisionBaseline {
 public:
  void process(const ImageView& image, const ColorTable& table);
  const std::vector<CmvRegion>& regions() const { return regions_; }

 private:
  struct CmvRun {
    std::int16_t x, width, y;
    ClassBits cls;
    int parent;
  };
  ClassImage classes_;
  std::vector<CmvRun> runs_;
  std::vector<int> rowStart_;
  std::vector<CmvRegion> regions_;
  std::vector<int> regionOf_;
};

}  // namespace ctab::bench
