#include "tools/calibrate_tool.h"

#include <QPainter>

#include "ctab/brush_sampling.h"

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "flows/calibration_flow.h"
#include "render/class_overlay.h"
#include "render/mask_outline.h"
#include "tools/brush_state.h"

namespace studio {

CalibrateTool::CalibrateTool(CalibrationFlow* flow, EditorDocument* document, FrameLibrary* frames,
                             BrushState* brush, QObject* parent)
    : QObject(parent), flow_(flow), document_(document), frames_(frames), brush_(brush) {
  connect(document_, &EditorDocument::clicksChanged, this, &CalibrateTool::feedbackChanged);
  connect(frames_, &FrameLibrary::currentChanged, this, &CalibrateTool::refreshHover);
  connect(brush_, &BrushState::changed, this, &CalibrateTool::refreshHover);
  connect(flow_, &CalibrationFlow::rebuilt, this, &CalibrateTool::refreshHover);
}

void CalibrateTool::press(const CanvasEvent& e) {
  pressedAt_ = e.pos;
  none_ = e.modifiers & Qt::ShiftModifier;
}

QString CalibrateTool::banner() const {
  return tr("Calibrating: click teaches %1 (%2 px) \u00b7 Shift+click: none \u00b7 "
            "right-click removes \u00b7 C or Esc leaves")
      .arg(flow_->taughtName(false))
      .arg(brush_->imageRadius());
}

void CalibrateTool::move(const CanvasEvent& e) {
  hovered_ = e.pos;
  refreshHover();
}

void CalibrateTool::release(const CanvasEvent& e) {
  if (!pressedAt_) return;
  // A click, or a short drag whose dabs are one click.
  flow_->addClick(*pressedAt_, e.pos, none_);
  pressedAt_.reset();
  hovered_ = e.pos;
  refreshHover();
}

void CalibrateTool::rightPress(const CanvasEvent& e) {
  // Within a few screen pixels of a marker, or within the dab's radius.
  const double reach = std::max(6.0 * e.unitsPerPixel, double(brush_->imageRadius()) + 0.5);
  flow_->removeClickNear(e.pos, reach);
}

void CalibrateTool::hover(const CanvasEvent& e) {
  hovered_ = e.pos;
  none_ = e.modifiers & Qt::ShiftModifier;  // what a Shift+click would do is shown too
  refreshHover();
}

void CalibrateTool::leave() {
  hovered_.reset();
  refreshHover();
}

void CalibrateTool::refreshHover() {
  const Frame* frame = frames_->current();
  selection_ = frame && hovered_ && !pressedAt_
                   ? ctab::selectDab(frame->view(), hovered_->x(), hovered_->y(), brush_->dabOptions())
                   : ctab::PixelMask();
  effect_ = flow_->effectOf(selection_, none_);
  const QColor colour = none_ ? QColor(160, 160, 160) : QColor(255, 60, 220);
  tint_ = effect_.pixels.empty() ? QImage() : maskTint(effect_.pixels, QColor(colour.red(), colour.green(), colour.blue(), 120));
  emit feedbackChanged();
}

void CalibrateTool::paintFeedback(QPainter& painter, const QTransform& imageToView) const {
  if (!tint_.isNull()) {
    painter.save();
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.setTransform(imageToView);
    painter.drawImage(QPointF(effect_.pixels.left(), effect_.pixels.top()), tint_);
    painter.restore();
  }
  drawMaskOutline(painter, selection_, imageToView, QColor(255, 255, 120));
  const Frame* frame = frames_->current();
  if (!frame) return;
  const std::string path = frame->path.toStdString();
  const std::vector<std::string> open = frames_->paths();
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const ctab::CalibrationClick& c : document_->clicks()) {
    if (!ctab::clickIsOn(c.frame, path, open)) continue;  // a moved frame by its name
    const QPointF at = imageToView.map(QPointF(c.x, c.y));
    const double r = std::max(5.0, (c.radius + 0.5) * imageToView.m11());
    const QColor colour = c.classBit < 0 ? QColor(150, 150, 150)
                                         : toQColor(document_->classes().at(c.classBit).color);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(0, 0, 0, 200), 4));
    painter.drawEllipse(at, r, r);
    painter.setPen(QPen(colour, 2));
    painter.drawEllipse(at, r, r);
    if (c.classBit < 0) {  // none: crossed out
      painter.drawLine(at + QPointF(-r, -r) * 0.7, at + QPointF(r, r) * 0.7);
      painter.drawLine(at + QPointF(-r, r) * 0.7, at + QPointF(r, -r) * 0.7);
    }
  }
  painter.restore();
}

}  // namespace studio
