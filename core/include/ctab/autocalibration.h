// A first table from a few clicks (issue 22): colours with a class, the pixels under a
// click or a short stroke, become a table by nearest sample in colour space.
//  - every cell within distance D of a sample gets the class of its nearest sample;
//  - where the nearest samples of two or more classes are equally near within a
//    margin M, the cell gets all of them, an ambiguous set the image's regions decide;
//  - cells farther than D from every sample stay empty (a reject distance, so that
//    colours nobody clicked are not given a class, as SSL-Vision's old neural
//    calibration and rUNSWift's argmax give them);
//  - distance in cell units, with a weight W on Y: lighting moves Y far more than
//    chroma.
// One distance transform per class over the 64^3 grid (Felzenszwalb & Huttenlocher's
// lower envelope of parabolas, axis by axis) follows every click live.
#pragma once

#include "ctab/lighting.h"

#include <memory>
#include <string>
#include <vector>

#include "ctab/class_set.h"
#include "ctab/color_table.h"
#include "ctab/result.h"

namespace ctab {

/// @brief A colour of a frame taught as one class (a bit of the table's class set), or
/// as none (kNoClass): a colour that should stay unclassified, which claims the cells
/// nearest to it as a class does and leaves them empty.
constexpr int kNoClass = -1;
struct ColourSample {
  Ycbcr colour;
  int classBit = 0;
};

/// @brief Each sample under every step of a range of light (issue 31: a table for a
/// range), its colour relit as a pixel is (lighting.h, no gradient); the class stays.
/// The original light's step gives the samples themselves.
std::vector<ColourSample> samplesUnderLighting(const std::vector<ColourSample>& samples,
                                               const std::vector<Lighting>& steps);

/// @brief D, M and W. The defaults are what the strokes-to-calibrate simulation chose
/// over a sweep (D 4-16, M 0-2, W 0.1-1) on the sample frames, rendered test frames and
/// harder ones: the fewest strokes to the goal summed over the three sets (8 + 8 + 11);
/// docs/QUALITY.md gives the sweep. A small W: Y matters a quarter of chroma.
struct AutocalOptions {
  double distance = 10;   ///< D: the reject distance, in cells
  double margin = 0.5;    ///< M: classes this much farther than the nearest join its set
  double yWeight = 0.25;  ///< W: a cell of Y counts as W cells of Cb or Cr
};

/// @brief D > 0, M >= 0, W > 0, each at most 64.
Status validate(const AutocalOptions& options);

/// @brief The weighted distance, in cells, between two cells (W on Y).
double cellDistance(CellCoord a, CellCoord b, double yWeight);

/// @brief The table the samples make. Samples of bits beyond kMaxClasses are ignored.
/// None samples take part as a class of their own whose cells stay empty; a class tied
/// with none within the margin keeps the cell.
ColorTable autocalibrate(const std::vector<ColourSample>& samples, const AutocalOptions& options);

/// @brief The table the samples make, with each class's distances kept, so that what a
/// further click would change is answered without building the table again (the
/// editor's preview under the cursor, before the click). `table()` is exactly
/// `autocalibrate(samples, options)`.
class Autocalibration {
 public:
  Autocalibration();
  Autocalibration(const std::vector<ColourSample>& samples, const AutocalOptions& options);
  ~Autocalibration();
  Autocalibration(Autocalibration&&) noexcept;
  Autocalibration& operator=(Autocalibration&&) noexcept;

  const ColorTable& table() const { return table_; }
  /// @brief The cells whose classes would change were `extra` added to the samples, in
  /// ascending order: `before` from table(), `after` exactly as
  /// `autocalibrate(samples + extra, options)` has it. Only the cells within reach of
  /// the extra samples are looked at (a few ten thousand for a click).
  ChangeList changesWith(const std::vector<ColourSample>& extra) const;

 private:
  struct Fields;
  std::unique_ptr<Fields> fields_;
  ColorTable table_;
};

/// @brief How well a class was taught (as Pixy's teaching gives a number): the share of
/// its samples whose cells end holding that class alone, 0-100; and when it is low,
/// the class it collides with most (in the sets its samples' cells got), else -1.
struct TeachQuality {
  int classBit = 0;
  int samples = 0;
  int quality = 0;
  int collidesWith = -1;
};

/// @brief One entry per class that has samples, lowest bit first.
std::vector<TeachQuality> teachQualities(const std::vector<ColourSample>& samples,
                                         const ColorTable& table);

/// @brief "orange 92, white 40 (collides with yellow)" for a report.
std::string describeTeachQualities(const std::vector<TeachQuality>& qualities,
                                   const ClassSet& classes);

}  // namespace ctab
