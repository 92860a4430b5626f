#include "ctab/cell_histogram.h"

namespace ctab {

std::vector<std::uint32_t> cellHistogram(const ImageView& image) {
  std::vector<std::uint32_t> counts(kTableCells, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t p[3];
      pixelAt(image, x, y, p);
      ++counts[cellIndex(p[0], p[1], p[2])];
    }
  return counts;
}

}  // namespace ctab
