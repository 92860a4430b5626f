// Two tables compared cell by cell, per class, as `ctab diff` reports it and the
// editor shows it: which cells differ, and per class how many cells gain or lose it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"
#include "ctab/table_document.h"

namespace ctab {

struct TableComparison {
  ChangeList changes;  ///< from a to b
  std::array<std::uint32_t, kMaxClasses> gained{}, lost{};
};

TableComparison compareTables(const ColorTable& a, const ColorTable& b);

/// @brief `ctab diff`'s text: "N of 262144 cells differ", then a line per class
/// that gains or loses cells ("  orange       +12 -3 cells").
std::string describeComparison(const TableComparison& comparison, const ClassSet& names);

/// Two tables compared by class name, as Copy Classes matches classes: a class is the
/// same class in both whatever its bit, and a cell differs when the names of its
/// classes do. What `ctab diff` reports between tables of different class sets (the
/// bits of B-Human's white and green are the defaults' red and blue).
struct NamedComparison {
  struct Class {
    std::string name;
    bool inA = false, inB = false;
    std::uint32_t gained = 0, lost = 0;  ///< cells from a to b
  };
  std::uint32_t changedCells = 0;
  std::vector<Class> classes;  ///< a's in its order, then those only b has, in b's

  /// @brief Whether both tables have the same classes, in whatever order.
  bool sameNames() const;
};

NamedComparison compareTablesByName(const TableDocument& a, const TableDocument& b);

/// @brief "N of 262144 cells differ (classes compared by name)", the classes only one
/// table has, then a line per class that gains or loses cells.
std::string describeNamedComparison(const NamedComparison& comparison);

/// @brief 1 where the two tables classify a pixel of the frame differently, else 0.
ClassImage differingPixels(const ImageView& frame, const ColorTable& a, const ColorTable& b);

}  // namespace ctab
