#include "ctab/pixel_classifier.h"

#include <algorithm>

#include "row_kernels.h"

namespace ctab {

PixelClassifier::PixelClassifier(KernelChoice kernels) : kernels_(&detail::kernelsFor(kernels)) {}

// Equal revisions mean equal cells (ColorTable's revisions are unique), so what is
// derived from a table survives frames and is redone after each edit.
void PixelClassifier::refresh(const ColorTable& table) {
  if (valid_ && revision_ == table.revision()) return;
  // Incremental: after a stroke only the lines it touched are laid out again (the
  // whole table took 0.3-0.7 ms, which the editor paid after every stroke).
  if (kernels_->pextOrderTable) detail::updateReorderedForPext(table, laidOut_, reordered_);
  const ClassBits* cells = table.data();
  ambiguous_ = std::any_of(cells, cells + kTableCells, [](ClassBits v) { return isAmbiguous(v); });
  revision_ = table.revision();
  valid_ = true;
}

const ClassBits* PixelClassifier::prepare(const ColorTable& table) {
  refresh(table);
  return kernels_->pextOrderTable ? reordered_.data() : table.data();
}

bool PixelClassifier::hasAmbiguousCells(const ColorTable& table) {
  refresh(table);
  return ambiguous_;
}

void PixelClassifier::classify(const ImageView& image, const ColorTable& table, ClassImage& out) {
  const ClassBits* lut = prepare(table);
  const auto classify = kernels_->classifyFor(image.format);
  out.width = image.width;
  out.height = image.height;
  out.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    classify(image.row(y), lut, &out.pixels[static_cast<std::size_t>(y) * image.width],
             image.width);
}

const char* kernelName(KernelChoice kernels) {
  return detail::kernelsFor(kernels).name;
}

}  // namespace ctab
