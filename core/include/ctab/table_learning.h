// Tables learned from labelled images, after Palma-Amestoy et al.: per table cell, how
// often each label was seen; a colour seen mostly with one label gets that class, one
// seen with several labels in significant shares the ambiguous set of them, a rare
// colour stays none.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab {

struct LearnOptions {
  /// Cells seen fewer times stay none.
  int minCount = 3;
  /// A label with at least this share of a cell's pixels takes the cell alone.
  double dominantShare = 0.75;
  /// Labels with at least this share join the cell's ambiguous set.
  double significantShare = 0.2;
  /// Unseen cells take the most common class among their 26 neighbours, this many
  /// times over, so that colours between the training pixels are not left out.
  int fill = 1;
};

Status validate(const LearnOptions& options);

/// @brief Label counts per table cell, summed over training images.
class ColourStatistics {
 public:
  ColourStatistics();

  /// @brief Adds an image and its truth (class bitsets; none = unlabelled, counted as
  /// such; ambiguous truth pixels are skipped). Sizes must match.
  Status add(const ImageView& image, const ClassImage& truth);

  /// @brief The table the counts imply.
  ColorTable learn(const LearnOptions& options) const;

  std::uint64_t pixels() const { return pixels_; }

 private:
  static constexpr int kLabels = kMaxClasses + 1;  // the classes, then none
  std::vector<std::array<std::uint32_t, kLabels>> counts_;
  std::uint64_t pixels_ = 0;
};

}  // namespace ctab
