// The calibrate mode's tool on the frame: a click (or a short drag) adds a click of the
// brush's class where it is made (Shift: of none), a right-click removes the click
// nearest to it; the frame's clicks are drawn as markers in their class's colour, and
// the pixels a click would take are outlined under the cursor, as the brush's are.
// Before the click, the frame's pixels whose class it would change are tinted (the
// core's answer, from the kept distances), and a banner on the frame says what a click
// teaches now.
#pragma once

#include <optional>

#include <QImage>
#include <QObject>
#include <QPointF>

#include "ctab/class_set.h"
#include "ctab/click_samples.h"
#include "ctab/pixel_mask.h"

#include "tools/canvas_tool.h"

namespace studio {

class BrushState;
class CalibrationFlow;
class EditorDocument;
class FrameLibrary;

class CalibrateTool : public QObject, public CanvasTool {
  Q_OBJECT
 public:
  CalibrateTool(CalibrationFlow* flow, EditorDocument* document, FrameLibrary* frames,
                BrushState* brush, QObject* parent = nullptr);

  void press(const CanvasEvent& e) override;
  void move(const CanvasEvent& e) override;
  void release(const CanvasEvent& e) override;
  void rightPress(const CanvasEvent& e) override;
  void hover(const CanvasEvent& e) override;
  void leave() override;
  void paintFeedback(QPainter& painter, const QTransform& imageToView) const override;
  Qt::CursorShape cursorAt(const CanvasEvent&) const override { return Qt::PointingHandCursor; }
  QString banner() const override;
  /// The pixels the hovered click would change (for tests and the status line).
  const ctab::ClickEffect& hoverEffect() const { return effect_; }

 signals:
  void feedbackChanged();

 private:
  void refreshHover();

  CalibrationFlow* flow_;
  EditorDocument* document_;
  FrameLibrary* frames_;
  BrushState* brush_;
  std::optional<QPointF> pressedAt_, hovered_;
  bool none_ = false;
  ctab::PixelMask selection_;
  ctab::ClickEffect effect_;
  QImage tint_;  // effect_'s pixels, drawn over the frame
};

}  // namespace studio
