// Colour Detection Tables (BabyTigers-98): per class and per Y level (Y >> 3, 32
// levels), at most one rectangle in the (Cb, Cr) plane at full 8-bit resolution. A
// compact, hand-editable model of a colour class that the editor can rasterize into
// a ColorTable.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "ctab/class_set.h"
#include "ctab/color_table.h"

namespace ctab {

constexpr int kCdtLevels = 32;  ///< Y levels: level = Y >> 3

/// @brief An inclusive rectangle in the (Cb, Cr) plane, 8-bit coordinates.
struct CdtRect {
  std::uint8_t cbMin = 0, cbMax = 0, crMin = 0, crMax = 0;

  int width() const { return cbMax - cbMin + 1; }
  int height() const { return crMax - crMin + 1; }
  int area() const { return width() * height(); }
  bool contains(std::uint8_t cb, std::uint8_t cr) const {
    return cb >= cbMin && cb <= cbMax && cr >= crMin && cr <= crMax;
  }
  bool operator==(const CdtRect& o) const {
    return cbMin == o.cbMin && cbMax == o.cbMax && crMin == o.crMin && crMax == o.crMax;
  }
};

constexpr int cdtLevel(std::uint8_t y) {
  return y >> 3;
}

/// @brief The CDT level of a table cell's Y coordinate (0..63): two cells a level.
constexpr int cdtLevelOfCellY(int cellY) {
  return cellY / (kTableSide / kCdtLevels);
}

/// @brief The four sides of a rectangle, as the editor drags them.
enum class CdtEdge { CbMin, CbMax, CrMin, CrMax };

/// @brief The rectangle with one side moved to `value` (clamped to 0..255 and so
/// that the rectangle keeps at least one value in each direction).
CdtRect moveEdge(CdtRect rect, CdtEdge edge, int value);

class ColorDetectionTable {
 public:
  explicit ColorDetectionTable(ClassSet classes = ClassSet::defaults());

  /// @brief Grows the class's rectangles to the bounding box of each level's colours.
  static ColorDetectionTable fromColors(ClassSet classes, int classIndex,
                                        const std::vector<Ycbcr>& colours);

  /// @brief The bounding box, per class and level, of the table's cells (each cell
  /// counted with its whole colour range). Exact when every class's cells form one
  /// rectangle per level; otherwise the rectangles cover more.
  static ColorDetectionTable fromTable(const ColorTable& table, ClassSet classes);

  const ClassSet& classes() const { return classes_; }

  const std::optional<CdtRect>& rect(int classIndex, int level) const;
  void setRect(int classIndex, int level, std::optional<CdtRect> rect);

  /// @brief Grows the rectangle of the colour's level just enough to include it (a
  /// 1x1 rectangle when the level had none).
  void addColor(int classIndex, Ycbcr colour);

  /// @brief Shrinks the rectangle of the colour's level to exclude it, by the one of
  /// four cuts that keeps the most area. Candidates, in the order that breaks ties:
  /// cbMin = cb + 1, cbMax = cb - 1, crMin = cr + 1, crMax = cr - 1. When every cut
  /// keeps nothing the rectangle is removed. Returns false when the colour was not
  /// in the rectangle (nothing changes).
  bool deleteColor(int classIndex, Ycbcr colour);

  /// @brief Grows the rectangle of the cell's level just enough to meet the cell's
  /// colour range (4 x 4 Cb, Cr values), so that rasterize() gives the cell the
  /// class: adds the colour of the range nearest to the rectangle (the range's lowest
  /// when the level had none). What the editor's brush does at the table's resolution.
  void addCell(int classIndex, std::uint32_t cell);

  /// @brief Shrinks the rectangle of the cell's level until it no longer meets the
  /// cell's colour range, by deleteColor()'s rule with the range in place of one
  /// colour: of the four cuts (cbMin past the range, cbMax before it, then the same
  /// for Cr) the one that keeps the most area; none left removes the rectangle.
  /// Returns false when the rectangle did not meet the cell.
  bool deleteCell(int classIndex, std::uint32_t cell);

  /// @brief A table where a cell gets a class's bit when the cell's colour range
  /// meets that class's rectangle at the cell's level. Overlapping rectangles of two
  /// classes give ambiguous cells.
  ColorTable rasterize() const;

  bool operator==(const ColorDetectionTable& o) const {
    return classes_ == o.classes_ && rects_ == o.rects_;
  }

 private:
  bool deleteRange(int classIndex, int level, const CdtRect& range);
  ClassSet classes_;
  std::array<std::array<std::optional<CdtRect>, kCdtLevels>, kMaxClasses> rects_{};
};

}  // namespace ctab
