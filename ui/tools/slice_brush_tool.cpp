#include "tools/slice_brush_tool.h"

#include <algorithm>
#include <cmath>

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
  painting_ = true;
  dab(cell, cell);
}

void SliceBrushTool::move(const CanvasEvent& e) {
  if (painting_) dab(last_, sliceCellAt(e.pos));
}

void SliceBrushTool::release(const CanvasEvent& e) {
  if (painting_) dab(last_, sliceCellAt(e.pos));
  painting_ = false;
}

void SliceBrushTool::dab(QPoint from, QPoint to) {
  document_->paintCells(stroke_,
                        ctab::sliceCellsAlong(level_, from.x(), from.y(), to.x(), to.y(),
                                              brush_->colourRadius()),
                        brush_->mode(), brush_->classes());
  last_ = to;
}

}  // namespace studio
