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

void ComparisonPreview::compareWith(const ctab::TableDocument& other, const QString& name,
                                    int otherTableId) {
  other_ = other;
  name_ = name;
  otherTableId_ = otherTableId;
  recomputeCells();
  recomputePixels();
}

void ComparisonPreview::forgetAll() {
  parked_.clear();
  clear();
}

void ComparisonPreview::tableShown(int fromId, int toId) {
  if (fromId == toId) return;
  parked_.erase(fromId);
  if (other_) parked_[fromId] = Target{*other_, name_, otherTableId_};
  auto parked = parked_.find(toId);
  if (parked == parked_.end()) {
    clear();
    return;
  }
  Target target = std::move(parked->second);
  parked_.erase(parked);
  if (target.otherTableId >= 0) {  // the other table's cells as they are now
    int index = -1;
    for (int i = 0; i < document_->tableCount(); ++i)
      if (document_->tableId(i) == target.otherTableId) index = i;
    if (index < 0) {  // it was removed
      clear();
      return;
    }
    target.other = document_->tableContent(index);
  }
  compareWith(target.other, target.name, target.otherTableId);
}

QString ComparisonPreview::legend() const {
  const QString self = document_->tableName(document_->currentTable());
  const QString mine = self.isEmpty() ? tr("this table") : tr("table %1").arg(self);
  return tr("+N: cells of the class in %1 that %2 lacks; \u2212N: cells of it in %2 that %1 "
            "lacks.")
      .arg(name_, mine);
}

void ComparisonPreview::clear() {
  other_.reset();
  otherTableId_ = -1;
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
