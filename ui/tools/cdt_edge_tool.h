// In CDT mode, the slice's rectangle outlines can be grabbed by their edges: a drag
// moves one side of one class's rectangle at the shown level, as one undo step.
// Everywhere else (and outside CDT mode) the slice brush paints as usual. Positions
// are cell coordinates (Cb, Cr), as the slice canvas gives them.
#pragma once

#include <optional>

#include <QObject>

#include "ctab/color_detection_table.h"

#include "tools/canvas_tool.h"

namespace studio {

class BrushState;
class EditorDocument;

class CdtEdgeTool : public QObject, public CanvasTool {
  Q_OBJECT
 public:
  /// @param painter the tool for presses that grab no edge
  CdtEdgeTool(EditorDocument* document, BrushState* brush, CanvasTool* painter,
              QObject* parent = nullptr);

  /// The table's Y level (0..63) the slice shows; its CDT level is half of it.
  void setLevel(int yLevel) { level_ = yLevel; }

  struct Grab {
    int classIndex;
    ctab::CdtEdge edge;
  };
  /// The edge within a few screen pixels of a position: the brush's classes first,
  /// then the others, lowest bit first.
  std::optional<Grab> edgeAt(const CanvasEvent& e) const;

  void press(const CanvasEvent& e) override;
  void move(const CanvasEvent& e) override;
  void release(const CanvasEvent& e) override;
  void paintFeedback(QPainter& painter, const QTransform& toView) const override {
    painter_->paintFeedback(painter, toView);  // the brush's rectangle, when it has one
  }
  Qt::CursorShape cursorAt(const CanvasEvent& e) const override;

 private:
  void drag(const CanvasEvent& e);
  EditorDocument* document_;
  BrushState* brush_;
  CanvasTool* painter_;
  int level_ = 32;
  std::optional<Grab> grab_;
  bool delegated_ = false;
  int stroke_ = 0;
};

}  // namespace studio
