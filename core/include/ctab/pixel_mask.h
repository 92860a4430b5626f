// A set of image pixels inside a bounding box: what a brush dab selects, which pixels
// a compared table would change. The editor outlines such sets without hiding what is
// under them; maskOutline gives the edges to draw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ctab/image.h"

namespace ctab {

class PixelMask {
 public:
  PixelMask() = default;
  /// An empty set within the box [left, left + width) x [top, top + height).
  PixelMask(int left, int top, int width, int height);

  int left() const { return left_; }
  int top() const { return top_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return count_ == 0; }
  std::size_t count() const { return count_; }

  /// Whether pixel (x, y) is in the set; false outside the box.
  bool contains(int x, int y) const {
    return x >= left_ && y >= top_ && x < left_ + width_ && y < top_ + height_ &&
           bits_[index(x, y)] != 0;
  }
  /// Adds pixel (x, y), which must lie inside the box.
  void insert(int x, int y) {
    std::uint8_t& b = bits_[index(x, y)];
    count_ += b == 0;
    b = 1;
  }
  /// Adds every pixel of `other`; the box grows to hold both.
  void unite(const PixelMask& other);

  bool operator==(const PixelMask& other) const;
  bool operator!=(const PixelMask& other) const { return !(*this == other); }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - top_) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x - left_);
  }
  int left_ = 0, top_ = 0, width_ = 0, height_ = 0;
  std::size_t count_ = 0;
  std::vector<std::uint8_t> bits_;
};

/// @brief The non-zero pixels of a label image (e.g. ctab::differingPixels).
PixelMask nonZeroPixels(const ClassImage& image);

/// @brief An axis-aligned piece of a mask's boundary, in pixel-corner coordinates
/// (pixel (x, y) spans [x, x + 1) x [y, y + 1)): (x0, y0) to (x1, y1), x0 == x1 or
/// y0 == y1.
struct MaskEdge {
  int x0, y0, x1, y1;
  bool operator==(const MaskEdge& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
};

/// @brief The boundary between the mask's pixels and the others: every pixel side with
/// a set pixel on one side only, consecutive sides on one line joined into one edge.
/// Horizontal edges first (top to bottom, left to right), then vertical ones (left to
/// right, top to bottom).
std::vector<MaskEdge> maskOutline(const PixelMask& mask);

}  // namespace ctab
