#include "tools/slice_brush_tool.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "ctab/brush_sampling.h"

#include "document/editor_document.h"
#include "tools/brush_state.h"
#include "tools/image_brush_tool.h"

namespace studio {

QPoint sliceCellAt(QPointF pos) {
  return QPoint(std::clamp(static_cast<int>(std::floor(pos.x())), 0, ctab::kTableSide - 1),
                std::clamp(static_cast<int>(std::floor(pos.y())), 0, ctab::kTableSide - 1));
}

SliceBrushTool::SliceBrushTool(EditorDocument* document, BrushState* brush, QObject* parent)
    : QObject(parent), document_(document), brush_(brush) {}

void SliceBrushTool::press(const CanvasEvent& e) {
  const QPoint cell = sliceCellAt(e.pos);
  if (e.modifiers & Qt::AltModifier) {
    emit picked(document_->table().cell(ctab::CellCoord{level_, cell.x(), cell.y()}));
    return;
  }
  stroke_ = nextStrokeNumber();
  strokeCells_ = 0;
  anchor_ = last_ = cell;
  if (e.modifiers & Qt::ShiftModifier) {
    rectangle_ = true;  // painted on release, as the frame's rectangle is
    return;
  }
  painting_ = true;
  dab(cell, cell);
}

void SliceBrushTool::move(const CanvasEvent& e) {
  if (rectangle_)
    last_ = sliceCellAt(e.pos);
  else if (painting_)
    dab(last_, sliceCellAt(e.pos));
}

void SliceBrushTool::release(const CanvasEvent& e) {
  if (rectangle_) {
    last_ = sliceCellAt(e.pos);
    strokeCells_ += document_->paintCells(
        stroke_, ctab::sliceCellsInRect(level_, anchor_.x(), anchor_.y(), last_.x(), last_.y()),
        brush_->mode(), brush_->classes());
  } else if (painting_) {
    dab(last_, sliceCellAt(e.pos));
  }
  // A stroke that changed nothing says why, as the frame's brush does.
  if ((painting_ || rectangle_) && strokeCells_ == 0)
    emit changedNothing(brush_->noChangeMessage(document_->classes()));
  painting_ = rectangle_ = false;
}

void SliceBrushTool::paintFeedback(QPainter& painter, const QTransform& cellToView) const {
  if (!rectangle_) return;
  const QRectF cells(
      QPointF(std::min(anchor_.x(), last_.x()), std::min(anchor_.y(), last_.y())),
      QPointF(std::max(anchor_.x(), last_.x()) + 1, std::max(anchor_.y(), last_.y()) + 1));
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(Qt::black, 3));
  painter.drawRect(cellToView.mapRect(cells));
  painter.setPen(QPen(Qt::white, 1, Qt::DashLine));
  painter.drawRect(cellToView.mapRect(cells));
}

void SliceBrushTool::dab(QPoint from, QPoint to) {
  strokeCells_ += document_->paintCells(
      stroke_,
      ctab::sliceCellsAlong(level_, from.x(), from.y(), to.x(), to.y(), brush_->colourRadius()),
      brush_->mode(), brush_->classes());
  last_ = to;
}

}  // namespace studio
