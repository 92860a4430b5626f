// How many pixels of an image fall into each table cell: the marks the editor's
// colour-space view plots over the slice.
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab {

/// @brief kTableCells counts, indexed like the table (cellIndex).
std::vector<std::uint32_t> cellHistogram(const ImageView& image);

}  // namespace ctab
