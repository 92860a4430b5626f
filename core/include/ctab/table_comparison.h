// Two tables compared cell by cell, per class, as `ctab diff` reports it and the
// editor shows it: which cells differ, and per class how many cells gain or lose it.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab {

struct TableComparison {
  ChangeList changes;  ///< from a to b
  std::array<std::uint32_t, kMaxClasses> gained{}, lost{};
};

TableComparison compareTables(const ColorTable& a, const ColorTable& b);

/// @brief `ctab diff`'s text: "N of 262144 cells differ", then a line per class
/// that gains or loses cells ("  orange       +12 -3 cells").
std::string describeComparison(const TableComparison& comparison, const ClassSet& names);

/// @brief 1 where the two tables classify a pixel of the frame differently, else 0.
ClassImage differingPixels(const ImageView& frame, const ColorTable& a, const ColorTable& b);

}  // namespace ctab
