#include "ctab/brush_sampling.h"

#include <algorithm>
#include <cmath>

namespace ctab {
namespace {

bool inside(const ImageView& image, int x, int y) {
  return x >= 0 && y >= 0 && x < image.width && y < image.height;
}

double distanceToSegment(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

// The pixels of the image within `margin` of the segment's bounding box, as an empty
// mask whose box holds every pixel a stroke along it can take.
PixelMask strokeBox(const ImageView& image, double x0, double y0, double x1, double y1,
                    double margin) {
  const int left = std::max(0, static_cast<int>(std::floor(std::min(x0, x1) - margin)));
  const int top = std::max(0, static_cast<int>(std::floor(std::min(y0, y1) - margin)));
  const int right =
      std::min(image.width - 1, static_cast<int>(std::ceil(std::max(x0, x1) + margin)));
  const int bottom =
      std::min(image.height - 1, static_cast<int>(std::ceil(std::max(y0, y1) + margin)));
  if (right < left || bottom < top) return PixelMask();
  return PixelMask(left, top, right - left + 1, bottom - top + 1);
}

// One Connected dab, added to `out` (whose box holds the dab's disc within the image).
// The disc's pixels that are similar to the seed are marked first, then filled from
// the seed with an explicit stack: a dab is at most (2r + 1)^2 pixels.
void addConnectedDab(const ImageView& image, double x, double y, const DabOptions& options,
                     PixelMask& out) {
  const int sx = static_cast<int>(std::floor(x)), sy = static_cast<int>(std::floor(y));
  if (!inside(image, sx, sy)) return;
  const double r = std::max(0.0, options.radius);
  const int left = std::max(0, std::min(sx, static_cast<int>(std::floor(x - r))));
  const int top = std::max(0, std::min(sy, static_cast<int>(std::floor(y - r))));
  const int right = std::min(image.width - 1, std::max(sx, static_cast<int>(std::ceil(x + r))));
  const int bottom =
      std::min(image.height - 1, std::max(sy, static_cast<int>(std::ceil(y + r))));
  const int w = right - left + 1, h = bottom - top + 1;
  std::uint8_t seed[3];
  pixelAt(image, sx, sy, seed);
  const int tol = std::max(0, options.tolerance);
  // allowed: 1 = in the disc and similar, 2 = taken.
  std::vector<std::uint8_t> allowed(static_cast<std::size_t>(w) * h, 0);
  const double r2 = r * r;
  for (int py = top; py <= bottom; ++py) {
    const double dy = py + 0.5 - y;
    for (int px = left; px <= right; ++px) {
      const double dx = px + 0.5 - x;
      if (dx * dx + dy * dy > r2 && !(px == sx && py == sy)) continue;
      std::uint8_t p[3];
      pixelAt(image, px, py, p);
      bool similar = true;
      for (int c = 0; c < 3; ++c)
        similar = similar && std::abs((p[c] >> 2) - (seed[c] >> 2)) <= tol;
      if (similar) allowed[static_cast<std::size_t>(py - top) * w + (px - left)] = 1;
    }
  }
  std::vector<std::pair<int, int>> stack{{sx, sy}};
  allowed[static_cast<std::size_t>(sy - top) * w + (sx - left)] = 2;
  while (!stack.empty()) {
    const auto [px, py] = stack.back();
    stack.pop_back();
    out.insert(px, py);
    const int next[4][2] = {{px - 1, py}, {px + 1, py}, {px, py - 1}, {px, py + 1}};
    for (const auto& n : next) {
      if (n[0] < left || n[0] > right || n[1] < top || n[1] > bottom) continue;
      std::uint8_t& a = allowed[static_cast<std::size_t>(n[1] - top) * w + (n[0] - left)];
      if (a != 1) continue;
      a = 2;
      stack.push_back({n[0], n[1]});
    }
  }
}

PixelMask discStroke(const ImageView& image, double x0, double y0, double x1, double y1,
                     double radius) {
  radius = std::max(0.0, radius);
  PixelMask mask = strokeBox(image, x0, y0, x1, y1, std::max(radius, 1.0));
  if (radius < 0.5) {  // a one-pixel brush: the pixels under the path, end points included
    const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))));
    for (int s = 0; s <= steps; ++s) {
      const double t = steps ? static_cast<double>(s) / steps : 0.0;
      const int x = static_cast<int>(std::floor(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::floor(y0 + t * (y1 - y0)));
      if (inside(image, x, y)) mask.insert(x, y);
    }
    return mask;
  }
  for (int y = mask.top(); y < mask.top() + mask.height(); ++y)
    for (int x = mask.left(); x < mask.left() + mask.width(); ++x)
      if (distanceToSegment(x + 0.5, y + 0.5, x0, y0, x1, y1) <= radius) mask.insert(x, y);
  return mask;
}

}  // namespace

PixelMask selectDab(const ImageView& image, double x, double y, const DabOptions& options) {
  return selectStroke(image, x, y, x, y, options);
}

PixelMask selectStroke(const ImageView& image, double x0, double y0, double x1, double y1,
                       const DabOptions& options) {
  if (options.shape == DabShape::Disc) return discStroke(image, x0, y0, x1, y1, options.radius);
  PixelMask mask = strokeBox(image, x0, y0, x1, y1, std::max(options.radius, 0.0) + 1);
  // One dab per pixel step: consecutive dabs overlap, so a drag leaves no gaps.
  const int steps = static_cast<int>(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))));
  for (int s = 0; s <= steps; ++s) {
    const double t = steps ? static_cast<double>(s) / steps : 0.0;
    addConnectedDab(image, x0 + t * (x1 - x0), y0 + t * (y1 - y0), options, mask);
  }
  return mask;
}

std::vector<Ycbcr> coloursOf(const ImageView& image, const PixelMask& mask) {
  std::vector<std::pair<std::uint32_t, Ycbcr>> found;
  found.reserve(mask.count());
  for (int y = mask.top(); y < mask.top() + mask.height(); ++y)
    for (int x = mask.left(); x < mask.left() + mask.width(); ++x) {
      if (!mask.contains(x, y) || !inside(image, x, y)) continue;
      std::uint8_t p[3];
      pixelAt(image, x, y, p);
      found.push_back({cellIndex(p[0], p[1], p[2]), Ycbcr{p[0], p[1], p[2]}});
    }
  // One colour per cell: a stable sort by cell keeps each cell's first pixel.
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Ycbcr> out;
  for (std::size_t i = 0; i < found.size(); ++i)
    if (i == 0 || found[i].first != found[i - 1].first) out.push_back(found[i].second);
  return out;
}

std::vector<Ycbcr> coloursAlongStroke(const ImageView& image, double x0, double y0, double x1,
                                      double y1, double radius) {
  return coloursOf(image, discStroke(image, x0, y0, x1, y1, radius));
}

PixelMask selectRect(const ImageView& image, int x0, int y0, int x1, int y1) {
  const int left = std::max(0, std::min(x0, x1)), right = std::min(image.width - 1, std::max(x0, x1));
  const int top = std::max(0, std::min(y0, y1)), bottom = std::min(image.height - 1, std::max(y0, y1));
  if (right < left || bottom < top) return PixelMask();
  PixelMask mask(left, top, right - left + 1, bottom - top + 1);
  for (int y = top; y <= bottom; ++y)
    for (int x = left; x <= right; ++x)
      mask.insert(x, y);
  return mask;
}

std::vector<Ycbcr> coloursInRect(const ImageView& image, int x0, int y0, int x1, int y1) {
  return coloursOf(image, selectRect(image, x0, y0, x1, y1));
}

PixelMask sliceReach(const std::vector<Ycbcr>& colours, int radius, int yLevel) {
  PixelMask reach(0, 0, kTableSide, kTableSide);
  radius = std::clamp(radius, 0, kTableSide);
  for (const Ycbcr& colour : colours) {
    const CellCoord c = cellCoord(cellIndex(colour.y, colour.cb, colour.cr));
    if (std::abs(c.y - yLevel) > radius) continue;
    for (int cb = std::max(0, c.cb - radius); cb <= std::min(kTableSide - 1, c.cb + radius); ++cb)
      for (int cr = std::max(0, c.cr - radius); cr <= std::min(kTableSide - 1, c.cr + radius); ++cr)
        reach.insert(cb, cr);
  }
  return reach;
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

std::vector<std::uint32_t> sliceCellsInRect(int yLevel, int cb0, int cr0, int cb1, int cr1) {
  std::vector<std::uint32_t> cells;
  if (yLevel < 0 || yLevel >= kTableSide) return cells;
  const int cbLow = std::clamp(std::min(cb0, cb1), 0, kTableSide - 1);
  const int cbHigh = std::clamp(std::max(cb0, cb1), 0, kTableSide - 1);
  const int crLow = std::clamp(std::min(cr0, cr1), 0, kTableSide - 1);
  const int crHigh = std::clamp(std::max(cr0, cr1), 0, kTableSide - 1);
  for (int b = cbLow; b <= cbHigh; ++b)
    for (int r = crLow; r <= crHigh; ++r)
      cells.push_back(cellIndex(CellCoord{yLevel, b, r}));
  return cells;
}

}  // namespace ctab
