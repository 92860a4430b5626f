// The first pass of segmentation, and the classify-only baseline: the table's class
// of every pixel.
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"

namespace ctab {

namespace detail {
struct RowKernels;
}

/// @brief Which row kernels run: the best this CPU supports, or the portable C ones.
enum class KernelChoice { Best, Portable };

/// @brief Classifies pixels with a table. Fast kernels index a copy of the table
/// reordered to [Cr][Cb][Y], the order in which one PEXT gathers the six high bits of
/// a pixel's bytes; the copy is rebuilt only when the table's revision changes.
class PixelClassifier {
 public:
  explicit PixelClassifier(KernelChoice kernels = KernelChoice::Best);

  /// @brief The table as this classifier's row kernels index it; valid until the next
  /// call with another table revision.
  const ClassBits* prepare(const ColorTable& table);

  /// @brief Whether any cell of the table is ambiguous (cached with prepare()'s copy):
  /// without such cells no pixel can be, and the segmenter skips looking for them.
  bool hasAmbiguousCells(const ColorTable& table);

  /// @brief Writes every pixel's class. The view must be valid (see validate()).
  void classify(const ImageView& image, const ColorTable& table, ClassImage& out);

  const detail::RowKernels& kernels() const { return *kernels_; }

 private:
  const detail::RowKernels* kernels_;
  void refresh(const ColorTable& table);

  std::vector<ClassBits> reordered_;
  std::vector<ClassBits> laidOut_;  ///< the cells reordered_ was made from
  std::uint64_t revision_ = 0;
  bool valid_ = false;
  bool ambiguous_ = false;
};

/// @brief Names of the row kernels of a choice on this CPU, e.g. "AVX-512+BMI2".
const char* kernelName(KernelChoice kernels);

}  // namespace ctab
