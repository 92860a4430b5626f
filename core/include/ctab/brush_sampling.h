// Which colours a brush stroke on an image covers, and which cells a brush in the
// colour-space slice covers: the editor's tools turn mouse positions into these and
// hand them to ColorTable::paint / paintCells.
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"
#include "ctab/pixel_mask.h"

namespace ctab {

/// @brief Which pixels of its disc a dab takes.
enum class DabShape {
  /// Those joined to the pixel under the cursor (4-neighbours) through pixels whose cell
  /// is within the tolerance of that pixel's cell: a dab at a ball's edge takes the
  /// ball, not the field beside it (as NaoTH's tool grows a region from the click).
  Connected,
  Disc,  ///< every pixel whose centre lies within the radius
};

/// @brief A dab: its radius in image pixels, and for Connected dabs the largest
/// difference in cells (in each of Y, Cb and Cr) from the colour under the cursor.
/// The default tolerance, 3, is the largest at which no dab of radius 3 on a ball,
/// goal or marker pixel of the sample frames takes a pixel of another object (4
/// takes some); it takes 19 of a dab's 29 pixels there on average (2: 16).
struct DabOptions {
  double radius = 3;
  int tolerance = 3;
  DabShape shape = DabShape::Connected;
};

/// @brief The pixels one dab at (x, y) takes (image coordinates, pixel centres at +0.5).
/// A Disc dab takes the pixels whose centres lie within the radius (a radius below 0.5:
/// the pixel under the point); a Connected dab those of them, plus the pixel under the
/// point, reachable from that pixel through similar pixels of the disc. Empty when the
/// point lies outside the image.
PixelMask selectDab(const ImageView& image, double x, double y, const DabOptions& options);

/// @brief The pixels a stroke from (x0, y0) to (x1, y1) takes. Disc: those whose centres
/// lie within the radius of the segment (a radius below 0.5: the pixels under it);
/// Connected: the union of one Connected dab per pixel step along the segment, each
/// seeded at the pixel under its own centre. Points may lie outside the image.
PixelMask selectStroke(const ImageView& image, double x0, double y0, double x1, double y1,
                       const DabOptions& options);

/// @brief The colours of a mask's pixels, one per distinct table cell, in ascending cell
/// order (the first pixel of each cell in row order gives its colour).
std::vector<Ycbcr> coloursOf(const ImageView& image, const PixelMask& mask);

/// @brief The colours of the pixels whose centres lie within `radius` pixels of the
/// segment from (x0, y0) to (x1, y1): coloursOf a Disc stroke.
std::vector<Ycbcr> coloursAlongStroke(const ImageView& image, double x0, double y0, double x1,
                                      double y1, double radius);

/// @brief The pixels of the inclusive rectangle between two pixel corners (either
/// order, clipped to the image).
PixelMask selectRect(const ImageView& image, int x0, int y0, int x1, int y1);

/// @brief The colours of the pixels of that rectangle, one per distinct cell.
std::vector<Ycbcr> coloursInRect(const ImageView& image, int x0, int y0, int x1, int y1);

/// @brief The cells of Y level `yLevel` that painting `colours` with colour radius
/// `radius` covers (each colour's cube of cells cut by the level), as a mask whose
/// x is Cb and y is Cr: what the slice shows of a brush's reach.
PixelMask sliceReach(const std::vector<Ycbcr>& colours, int radius, int yLevel);

/// @brief The cells of one Y level (0..63) within Chebyshev distance `radius` of the
/// cell (cb, cr) of that level, cut at the table's edges, ascending.
std::vector<std::uint32_t> sliceCells(int yLevel, int cb, int cr, int radius);

/// @brief The same along a drag from (cb0, cr0) to (cb1, cr1), one brush per cell
/// step, so that a fast drag leaves no gaps.
std::vector<std::uint32_t> sliceCellsAlong(int yLevel, int cb0, int cr0, int cb1, int cr1,
                                           int radius);

/// @brief The cells of one Y level in the inclusive rectangle between two cells
/// (either order, clipped to the table), ascending: the slice's Shift+drag.
std::vector<std::uint32_t> sliceCellsInRect(int yLevel, int cb0, int cr0, int cb1, int cr1);

}  // namespace ctab
