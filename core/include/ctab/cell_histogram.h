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

/// @brief The counts of one Y level's cells alone: 64 x 64, indexed (cb << 6) | cr.
/// What the colour-space view marks; a pass over the image into an array that stays in
/// the L1 cache, where the whole table's counts miss it (a live frame each 33 ms).
void levelHistogram(const ImageView& image, int level, std::vector<std::uint32_t>& counts);

}  // namespace ctab
