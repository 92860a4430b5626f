#include "preview/comparison_preview.h"

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "preview/segmentation_preview.h"

namespace studio {

ComparisonPreview::ComparisonPreview(EditorDocument* document, SegmentationPreview* preview,
                                     QObject* parent)
    : QObject(parent), document_(document), preview_(preview) {
  // Cells follow the table at once; pixels follow the preview, which re-segments
  // after every edit and frame change anyway.
  connect(document_, &EditorDocument::tableChanged, this, [this] {
    if (active()) recomputeCells();
  });
  connect(preview_, &SegmentationPreview::updated, this, [this] {
    if (active()) recomputePixels();
  });
}

void ComparisonPreview::compareWith(const ctab::TableDocument& other, const QString& name) {
  other_ = other;
  name_ = name;
  recomputeCells();
  recomputePixels();
}

void ComparisonPreview::clear() {
  other_.reset();
  comparison_ = {};
  cells_.clear();
  overlay_ = QImage();
  pixels_ = {};
  emit changed();
}

QString ComparisonPreview::summary() const {
  return QString::fromStdString(ctab::describeComparison(comparison_, document_->classes()));
}

void ComparisonPreview::recomputeCells() {
  comparison_ = ctab::compareTables(document_->table(), other_->table);
  cells_.assign(std::size_t(ctab::kTableCells), 0);
  for (const ctab::CellChange& c : comparison_.changes)
    cells_[c.index] = 1;
  emit changed();
}

void ComparisonPreview::recomputePixels() {
  overlay_ = QImage();
  pixels_ = {};
  if (const Frame* frame = preview_->frame()) {
    const ctab::ClassImage mask =
        ctab::differingPixels(frame->view(), document_->table(), other_->table);
    pixels_ = ctab::nonZeroPixels(mask);
    overlay_ = QImage(mask.width, mask.height, QImage::Format_ARGB32_Premultiplied);
    const QRgb tint = qPremultiply(qRgba(255, 0, 255, 80));
    for (int y = 0; y < mask.height; ++y) {
      auto* line = reinterpret_cast<QRgb*>(overlay_.scanLine(y));
      for (int x = 0; x < mask.width; ++x)
        line[x] = mask.at(x, y) ? tint : qRgba(0, 0, 0, 0);
    }
  }
  emit changed();
}

}  // namespace studio
