// The colour table: 64x64x64 cells, indexed by the six highest bits of Y, Cb and Cr,
// each holding the class set of the colours in it. A plain copyable value; every edit
// returns exactly the cells it changed, so undo and redo store only those.
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/class_set.h"

namespace ctab {

constexpr int kTableBitsPerChannel = 6;
constexpr int kTableSide = 1 << kTableBitsPerChannel;              // 64 cells per channel
constexpr int kTableCells = kTableSide * kTableSide * kTableSide;  // 262,144

struct Ycbcr {
  std::uint8_t y = 0, cb = 0, cr = 0;
};

/// @brief The cell of a colour: [Y >> 2][Cb >> 2][Cr >> 2], Y slowest, Cr fastest.
constexpr std::uint32_t cellIndex(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
  return (static_cast<std::uint32_t>(y >> 2) << 12) | (static_cast<std::uint32_t>(cb >> 2) << 6) |
         static_cast<std::uint32_t>(cr >> 2);
}

/// @brief A cell's coordinates, each 0..63.
struct CellCoord {
  int y = 0, cb = 0, cr = 0;
};
constexpr std::uint32_t cellIndex(CellCoord c) {
  return static_cast<std::uint32_t>((c.y << 12) | (c.cb << 6) | c.cr);
}
constexpr CellCoord cellCoord(std::uint32_t index) {
  return {static_cast<int>(index >> 12), static_cast<int>((index >> 6) & 63),
          static_cast<int>(index & 63)};
}

/// @brief One edited cell: its value before and after the edit.
struct CellChange {
  std::uint32_t index = 0;
  ClassBits before = 0;
  ClassBits after = 0;
  bool operator==(const CellChange& o) const {
    return index == o.index && before == o.before && after == o.after;
  }
};

/// @brief The cells an edit changed, in ascending index order, each once.
using ChangeList = std::vector<CellChange>;

/// @brief What a paint stroke does to each cell it covers.
enum class PaintOp {
  Add,           ///< cell |= classes (painting red onto orange gives red|orange)
  Remove,        ///< cell &= ~classes
  SetExclusive,  ///< cell = classes
  Clear,         ///< cell = none (the eraser; classes are ignored)
};

class ColorTable {
 public:
  /// @brief A table whose every cell is none.
  ColorTable();

  /// @brief A table of the given cells (file readers fill all at once).
  /// @throws std::invalid_argument unless there are exactly kTableCells of them.
  explicit ColorTable(std::vector<ClassBits> cells);

  /// @brief The class set of a colour: the hot lookup of segmentation.
  ClassBits classify(std::uint8_t y, std::uint8_t cb, std::uint8_t cr) const {
    return cells_[cellIndex(y, cb, cr)];
  }
  ClassBits cell(std::uint32_t index) const { return cells_[index]; }
  ClassBits cell(CellCoord c) const { return cells_[cellIndex(c)]; }

  /// @brief The 262,144 cells, for lookups that index themselves.
  const ClassBits* data() const { return cells_.data(); }

  /// @brief Sets one cell.
  ChangeList setCell(std::uint32_t index, ClassBits value);

  /// @brief Applies op to every cell within Chebyshev distance radius (in cells) of
  /// the colour's cell: a cube of side 2*radius+1, cut at the table's faces.
  ChangeList paint(Ycbcr colour, int radius, PaintOp op, ClassBits classes);

  /// @brief One brush stroke: op on the union of the cubes around all colours. Each
  /// covered cell is changed once, so undoing the stroke restores it exactly.
  ChangeList paint(const std::vector<Ycbcr>& colours, int radius, PaintOp op, ClassBits classes);

  /// @brief Applies op to exactly the given cells (any order, repeats allowed): the
  /// brush of the colour-space slice.
  ChangeList paintCells(const std::vector<std::uint32_t>& cells, PaintOp op, ClassBits classes);

  /// @brief Removes classes from every cell of the table.
  ChangeList clearEverywhere(ClassBits classes);

  /// @brief Adds the class to every cell that has a cell of the class among its 26
  /// neighbours (morphological dilation by one cell, the cube metric of paint()).
  ChangeList grow(int classIndex);

  /// @brief Removes the class from every cell of it that has a neighbour (of its 26)
  /// without it. The table's faces do not erode: colours at the gamut's edge stay.
  ChangeList shrink(int classIndex);

  /// @brief Writes the after values of changes (redo), or the before values (undo).
  void apply(const ChangeList& changes);
  void revert(const ChangeList& changes);

  /// @brief Changes with every change of content, so a view can tell when to
  /// recompute. Drawn from one counter for all tables: equal revisions mean equal
  /// cells (a copy keeps its original's revision until either changes).
  std::uint64_t revision() const { return revision_; }

  bool operator==(const ColorTable& o) const { return cells_ == o.cells_; }
  bool operator!=(const ColorTable& o) const { return !(*this == o); }

 private:
  std::vector<ClassBits> cells_;
  std::uint64_t revision_ = 0;
};

/// @brief Per-class cell counts of a table.
struct TableStats {
  std::uint32_t none = 0;                       ///< cells with no class
  std::uint32_t ambiguous = 0;                  ///< cells with two or more classes
  std::uint32_t exact[kMaxClasses] = {};        ///< cells whose set is exactly {class}
  std::uint32_t inAmbiguous[kMaxClasses] = {};  ///< ambiguous cells that contain the class
  /// (set, cells) for every ambiguous set present, most cells first.
  std::vector<std::pair<ClassBits, std::uint32_t>> ambiguousSets;
};

TableStats computeStats(const ColorTable& table);

/// @brief The cells where b differs from a (before = a's value, after = b's), so that
/// a.apply(diff(a, b)) == b.
ChangeList diff(const ColorTable& a, const ColorTable& b);

}  // namespace ctab
