// Painting on a camera frame: a drag paints the colours under a round brush into the
// table (one stroke, one undo), Shift+drag the colours of a rectangle, Alt+click
// picks the class set under the cursor (the eyedropper).
#pragma once

#include <QObject>
#include <QPointF>
#include <optional>

#include "ctab/color_table.h"
#include "tools/canvas_tool.h"

namespace studio {

class BrushState;
class EditorDocument;
class FrameLibrary;

class ImageBrushTool : public QObject, public CanvasTool {
  Q_OBJECT
 public:
  ImageBrushTool(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                 QObject* parent = nullptr);

  void press(const CanvasEvent& e) override;
  void move(const CanvasEvent& e) override;
  void release(const CanvasEvent& e) override;
  void paintFeedback(QPainter& painter, const QTransform& imageToView) const override;

 signals:
  /// The eyedropper took the colour of a pixel.
  void picked(ctab::Ycbcr colour, ctab::ClassBits classes);
  void feedbackChanged();

 private:
  enum class Gesture { None, Stroke, Rectangle };
  void dab(QPointF from, QPointF to);

  EditorDocument* document_;
  FrameLibrary* frames_;
  BrushState* brush_;
  Gesture gesture_ = Gesture::None;
  QPointF last_, anchor_;
  int stroke_ = 0;
};

/// A source of stroke numbers shared by all tools, so no two strokes merge.
int nextStrokeNumber();

}  // namespace studio
