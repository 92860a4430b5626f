#include "ctab/brush_sampling.h"

#include <algorithm>
#include <cmath>

namespace ctab {
namespace {

// One colour per cell: sort by cell, keep the first of each.
std::vector<Ycbcr> uniqueByCell(std::vector<std::pair<std::uint32_t, Ycbcr>>& found) {
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Ycbcr> out;
  for (std::size_t i = 0; i < found.size(); ++i)
    if (i == 0 || found[i].first != found[i - 1].first) out.push_back(found[i].second);
  return out;
}

void addPixel(const ImageView& image, int x, int y,
              std::vector<std::pair<std::uint32_t, Ycbcr>>& found) {
  std::uint8_t p[3];
  pixelAt(image, x, y, p);
  found.push_back({cellIndex(p[0], p[1], p[2]), Ycbcr{p[0], p[1], p[2]}});
}

double distanceToSegment(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

}  // namespace

std::vector<Ycbcr> coloursAlongStroke(const ImageView& image, double x0, double y0, double x1,
                                      double y1, double radius) {
  std::vector<std::pair<std::uint32_t, Ycbcr>> found;
  radius = std::max(0.0, radius);
  if (radius < 0.5) {  // a one-pixel brush: the pixels under the path, end points included
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))));
    for (int s = 0; s <= steps; ++s) {
      const double t = steps ? static_cast<double>(s) / steps : 0.0;
      const int x = static_cast<int>(std::floor(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::floor(y0 + t * (y1 - y0)));
      if (x >= 0 && y >= 0 && x < image.width && y < image.height) addPixel(image, x, y, found);
    }
    return uniqueByCell(found);
  }
  const int left = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - radius)));
  const int right = std::min(image.width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + radius)));
  const int top = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - radius)));
  const int bottom =
      std::min(image.height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + radius)));
  for (int y = top; y <= bottom; ++y)
    for (int x = left; x <= right; ++x)
      if (distanceToSegment(x + 0.5, y + 0.5, x0, y0, x1, y1) <= radius)
        addPixel(image, x, y, found);
  return uniqueByCell(found);
}

std::vector<Ycbcr> coloursInRect(const ImageView& image, int x0, int y0, int x1, int y1) {
  std::vector<std::pair<std::uint32_t, Ycbcr>> found;
  const int left = std::max(0, std::min(x0, x1)), right = std::min(image.width - 1, std::max(x0, x1));
  const int top = std::max(0, std::min(y0, y1)), bottom = std::min(image.height - 1, std::max(y0, y1));
  for (int y = top; y <= bottom; ++y)
    for (int x = left; x <= right; ++x)
      addPixel(image, x, y, found);
  return uniqueByCell(found);
}

std::vector<std::uint32_t> sliceCells(int yLevel, int cb, int cr, int radius) {
  return sliceCellsAlong(yLevel, cb, cr, cb, cr, radius);
}

std::vector<std::uint32_t> sliceCellsAlong(int yLevel, int cb0, int cr0, int cb1, int cr1,
                                           int radius) {
  std::vector<std::uint32_t> cells;
  if (yLevel < 0 || yLevel >= kTableSide) return cells;
  radius = std::clamp(radius, 0, kTableSide);
  const int steps = std::max(std::abs(cb1 - cb0), std::abs(cr1 - cr0));
  for (int s = 0; s <= steps; ++s) {
    const int cb = steps ? cb0 + static_cast<int>(std::lround(double(cb1 - cb0) * s / steps)) : cb0;
    const int cr = steps ? cr0 + static_cast<int>(std::lround(double(cr1 - cr0) * s / steps)) : cr0;
    for (int b = std::max(0, cb - radius); b <= std::min(kTableSide - 1, cb + radius); ++b)
      for (int r = std::max(0, cr - radius); r <= std::min(kTableSide - 1, cr + radius); ++r)
        cells.push_back(cellIndex(CellCoord{yLevel, b, r}));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

}  // namespace ctab
