#include "views/slice_overview.h"

#include <algorithm>

#include <QMouseEvent>
#include <QPainter>

#include "ctab/color_table.h"

#include "document/editor_document.h"
#include "render/class_overlay.h"

namespace studio {
namespace {
constexpr int kSide = ctab::kTableSide;
constexpr int kColumns = 8;
}  // namespace

SliceOverview::SliceOverview(EditorDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), tiles_(kSide) {
  setObjectName("sliceOverview");
  setToolTip(tr("Every Y level of the table; click one to open it in the colour space"));
  auto invalidate = [this] {
    stale_ = true;
    update();
  };
  connect(document_, &EditorDocument::tableChanged, this, invalidate);
  connect(document_, &EditorDocument::classesChanged, this, invalidate);
}

void SliceOverview::setCurrentLevel(int level) {
  current_ = std::clamp(level, 0, kSide - 1);
  update();
}

const QImage& SliceOverview::tile(int level) const {
  if (stale_) rebuild();
  return tiles_[static_cast<std::size_t>(level)];
}

void SliceOverview::rebuild() const {
  // The same class pictures as the slice view's, one per level.
  const ctab::ColorTable& table = document_->table();
  ctab::ClassImage slice(kSide, kSide);
  for (int level = 0; level < kSide; ++level) {
    for (int cr = 0; cr < kSide; ++cr)
      for (int cb = 0; cb < kSide; ++cb)
        slice.at(cb, kSide - 1 - cr) = table.cell(ctab::CellCoord{level, cb, cr});
    tiles_[static_cast<std::size_t>(level)] = classOverlay(slice, document_->classes(), 1);
  }
  stale_ = false;
}

QRect SliceOverview::tileRect(int level) const {
  const int side = std::max(8, std::min(width(), height()) / kColumns);
  return QRect((level % kColumns) * side, (level / kColumns) * side, side - 2, side - 2);
}

void SliceOverview::paintEvent(QPaintEvent*) {
  if (stale_) rebuild();
  QPainter painter(this);
  painter.fillRect(rect(), QColor(45, 45, 45));
  for (int level = 0; level < kSide; ++level) {
    const QRect r = tileRect(level);
    painter.fillRect(r, QColor(20, 20, 20));
    painter.drawImage(r, tiles_[static_cast<std::size_t>(level)]);
    if (level == current_) {
      painter.setPen(QPen(Qt::white, 2));
      painter.drawRect(r.adjusted(-1, -1, 0, 0));
    }
    // The level's number in a corner, small, on a dark patch so it hides little.
    if (r.width() >= 24) {
      QFont font = painter.font();
      font.setPixelSize(std::max(8, r.width() / 4));
      painter.setFont(font);
      const QString text = QString::number(level);
      const QRect label = painter.fontMetrics().boundingRect(text).adjusted(-1, 0, 1, 0);
      const QRect at(r.right() - label.width(), r.bottom() - label.height() + 1, label.width(),
                     label.height());
      painter.fillRect(at, QColor(0, 0, 0, 170));
      painter.setPen(QColor(200, 200, 200));
      painter.drawText(at, Qt::AlignCenter, text);
    }
  }
}

void SliceOverview::mousePressEvent(QMouseEvent* event) {
  for (int level = 0; level < kSide; ++level)
    if (tileRect(level).adjusted(0, 0, 2, 2).contains(event->pos())) {
      setCurrentLevel(level);
      emit levelChosen(level);
      return;
    }
}

}  // namespace studio
