// The interface between a view and the tool acting in it (as Tiled's AbstractTool):
// the view turns mouse events into image coordinates and forwards them; the tool
// decides what they do, and may draw feedback (a rubber band) over the view.
#pragma once

#include <QPointF>
#include <QString>
#include <QTransform>
#include <Qt>

class QPainter;

namespace studio {

struct CanvasEvent {
  QPointF pos;  ///< image coordinates (pixel (x, y) spans [x, x+1) x [y, y+1))
  Qt::KeyboardModifiers modifiers;
  /// The size of one screen pixel in those coordinates (for grab tolerances).
  double unitsPerPixel = 1.0;
};

class CanvasTool {
 public:
  virtual ~CanvasTool() = default;
  virtual void press(const CanvasEvent& e) = 0;
  virtual void move(const CanvasEvent& e) = 0;
  virtual void release(const CanvasEvent& e) = 0;
  /// A right-button press (e.g. to remove a marker).
  virtual void rightPress(const CanvasEvent&) {}
  /// The cursor moved with no button down (e.g. to show what a press would take).
  virtual void hover(const CanvasEvent&) {}
  /// The cursor left the view.
  virtual void leave() {}
  /// Feedback drawn in view coordinates; imageToView maps image coordinates there.
  virtual void paintFeedback(QPainter& painter, const QTransform& imageToView) const = 0;
  /// The cursor over a position when no button is down (e.g. a resize arrow on an edge).
  virtual Qt::CursorShape cursorAt(const CanvasEvent&) const { return Qt::CrossCursor; }
  /// A line the view shows over the frame while this tool acts (e.g. "Calibrating:
  /// click teaches green"), so that a mode that changes what a click does is never
  /// only a button's state; empty for none.
  virtual QString banner() const { return {}; }
};

}  // namespace studio
