#include "ctab/pixel_mask.h"

#include <algorithm>

namespace ctab {

PixelMask::PixelMask(int left, int top, int width, int height)
    : left_(left),
      top_(top),
      width_(std::max(0, width)),
      height_(std::max(0, height)),
      bits_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0) {}

void PixelMask::unite(const PixelMask& other) {
  if (other.empty()) return;
  if (width_ == 0 || height_ == 0) {
    *this = other;
    return;
  }
  const int left = std::min(left_, other.left_), top = std::min(top_, other.top_);
  const int right = std::max(left_ + width_, other.left_ + other.width_);
  const int bottom = std::max(top_ + height_, other.top_ + other.height_);
  if (left != left_ || top != top_ || right != left_ + width_ || bottom != top_ + height_) {
    PixelMask grown(left, top, right - left, bottom - top);
    for (int y = top_; y < top_ + height_; ++y)
      for (int x = left_; x < left_ + width_; ++x)
        if (contains(x, y)) grown.insert(x, y);
    *this = std::move(grown);
  }
  for (int y = other.top_; y < other.top_ + other.height_; ++y)
    for (int x = other.left_; x < other.left_ + other.width_; ++x)
      if (other.contains(x, y)) insert(x, y);
}

bool PixelMask::operator==(const PixelMask& other) const {
  // Equal as sets of pixels, whatever their boxes.
  if (count_ != other.count_) return false;
  for (int y = top_; y < top_ + height_; ++y)
    for (int x = left_; x < left_ + width_; ++x)
      if (contains(x, y) && !other.contains(x, y)) return false;
  return true;
}

PixelMask nonZeroPixels(const ClassImage& image) {
  PixelMask mask(0, 0, image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y)) mask.insert(x, y);
  return mask;
}

std::vector<MaskEdge> maskOutline(const PixelMask& mask) {
  std::vector<MaskEdge> edges;
  if (mask.empty()) return edges;
  const int left = mask.left(), top = mask.top();
  const int right = left + mask.width(), bottom = top + mask.height();
  // Horizontal lines y = top .. bottom: a side where the pixels above and below differ.
  for (int y = top; y <= bottom; ++y) {
    bool open = false;
    int start = 0;
    for (int x = left; x <= right; ++x) {
      const bool boundary = x < right && mask.contains(x, y - 1) != mask.contains(x, y);
      if (boundary && !open) start = x, open = true;
      if (!boundary && open) {
        edges.push_back({start, y, x, y});
        open = false;
      }
    }
  }
  for (int x = left; x <= right; ++x) {
    bool open = false;
    int start = 0;
    for (int y = top; y <= bottom; ++y) {
      const bool boundary = y < bottom && mask.contains(x - 1, y) != mask.contains(x, y);
      if (boundary && !open) start = y, open = true;
      if (!boundary && open) {
        edges.push_back({x, start, x, y});
        open = false;
      }
    }
  }
  return edges;
}

}  // namespace ctab
