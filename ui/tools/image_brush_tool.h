// Painting on a camera frame: a drag paints the colours the brush's dabs take into the
// table (one stroke, one undo), Shift+drag the colours of a rectangle, Alt+click picks
// the class set under the cursor (the eyedropper). Over the frame, before and during
// a press, the pixels the dab takes are outlined; their colours (the stroke's, while
// painting) are offered to the slice, which draws the colour radius around them.
#pragma once

#include <QObject>
#include <QPointF>
#include <optional>
#include <vector>

#include "ctab/brush_sampling.h"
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
  void hover(const CanvasEvent& e) override;
  void leave() override;
  void paintFeedback(QPainter& painter, const QTransform& imageToView) const override;

  /// The pixels the dab under the cursor takes (empty when the cursor is away).
  const ctab::PixelMask& selection() const { return selection_; }
  /// The colours the brush reaches from: the hovered dab's, or while painting every
  /// colour the stroke has taken so far.
  const std::vector<ctab::Ycbcr>& reach() const { return reach_; }

 signals:
  /// The eyedropper took the colour of a pixel.
  void picked(ctab::Ycbcr colour, ctab::ClassBits classes);
  void feedbackChanged();
  /// A gesture ended having changed no cell: what the cells already hold, to say.
  void changedNothing(const QString& why);
  void reachChanged();

 private:
  enum class Gesture { None, Stroke, Rectangle };
  void dab(QPointF from, QPointF to);
  void sayIfNothingChanged();
  /// The dab at the last hovered position again (the frame or the brush changed).
  void refreshHover();
  void setReach(std::vector<ctab::Ycbcr> colours);

  EditorDocument* document_;
  FrameLibrary* frames_;
  BrushState* brush_;
  Gesture gesture_ = Gesture::None;
  QPointF last_, anchor_;
  std::optional<QPointF> hovered_;
  ctab::PixelMask selection_;
  std::vector<ctab::Ycbcr> reach_;
  int stroke_ = 0;
  int strokeCells_ = 0, strokeColours_ = 0;  // what the gesture under way changed and took
};

/// A source of stroke numbers shared by all tools, so no two strokes merge.
int nextStrokeNumber();

}  // namespace studio
