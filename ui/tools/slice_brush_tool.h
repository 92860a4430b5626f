// Painting in the colour-space slice: a drag paints the cells under a square brush of
// the colour radius at the shown Y level only (what the user sees is what changes);
// Shift+drag paints the cells of a rectangle, as on the frame; Alt+click picks the
// cell's class set. Positions are cell coordinates (Cb, Cr).
#pragma once

#include <QObject>

#include "ctab/class_set.h"

#include "tools/canvas_tool.h"

namespace studio {

class BrushState;
class EditorDocument;

class SliceBrushTool : public QObject, public CanvasTool {
  Q_OBJECT
 public:
  SliceBrushTool(EditorDocument* document, BrushState* brush, QObject* parent = nullptr);

  void setLevel(int yLevel) { level_ = yLevel; }
  int level() const { return level_; }

  void press(const CanvasEvent& e) override;
  void move(const CanvasEvent& e) override;
  void release(const CanvasEvent& e) override;
  /// The Shift+drag rectangle, in cell coordinates mapped by `cellToView`.
  void paintFeedback(QPainter& painter, const QTransform& cellToView) const override;

 signals:
  void picked(ctab::ClassBits classes);
  /// A stroke changed no cell; `why` says so (e.g. they already hold orange).
  void changedNothing(const QString& why);

 private:
  void dab(QPoint from, QPoint to);
  EditorDocument* document_;
  BrushState* brush_;
  int level_ = 32;
  int stroke_ = 0;
  int strokeCells_ = 0;  ///< cells this stroke has changed
  bool painting_ = false;
  bool rectangle_ = false;
  QPoint last_, anchor_;
};

/// The cell (Cb, Cr) of a slice position, clamped to the table.
QPoint sliceCellAt(QPointF pos);

}  // namespace studio
