// Which colours a brush stroke on an image covers, and which cells a brush in the
// colour-space slice covers: the editor's tools turn mouse positions into these and
// hand them to ColorTable::paint / paintCells.
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab {

/// @brief The colours of the pixels whose centres lie within `radius` pixels of the
/// segment from (x0, y0) to (x1, y1) (image coordinates, pixel centres at +0.5), one
/// colour per distinct table cell, in ascending cell order. A radius of 0 takes the
/// pixel under each end point only; points may lie outside the image (clipped).
std::vector<Ycbcr> coloursAlongStroke(const ImageView& image, double x0, double y0, double x1,
                                      double y1, double radius);

/// @brief The colours of the pixels of the inclusive rectangle between two pixel
/// corners (either order, clipped to the image), one per distinct cell.
std::vector<Ycbcr> coloursInRect(const ImageView& image, int x0, int y0, int x1, int y1);

/// @brief The cells of one Y level (0..63) within Chebyshev distance `radius` of the
/// cell (cb, cr) of that level, cut at the table's edges, ascending.
std::vector<std::uint32_t> sliceCells(int yLevel, int cb, int cr, int radius);

/// @brief The same along a drag from (cb0, cr0) to (cb1, cr1), one brush per cell
/// step, so that a fast drag leaves no gaps.
std::vector<std::uint32_t> sliceCellsAlong(int yLevel, int cb0, int cr0, int cb1, int cr1,
                                           int radius);

}  // namespace ctab
