#include "tools/image_brush_tool.h"

#include <QPainter>
#include <cmath>

#include "ctab/brush_sampling.h"
#include "document/editor_document.h"
#include "document/frame_library.h"
#include "tools/brush_state.h"

namespace studio {

int nextStrokeNumber() {
  static int counter = 0;
  return ++counter;
}

ImageBrushTool::ImageBrushTool(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                               QObject* parent)
    : QObject(parent), document_(document), frames_(frames), brush_(brush) {}

void ImageBrushTool::press(const CanvasEvent& e) {
  const Frame* frame = frames_->current();
  if (!frame) return;
  if (e.modifiers & Qt::AltModifier) {
    const int x = static_cast<int>(std::floor(e.pos.x())), y = static_cast<int>(std::floor(e.pos.y()));
    if (x < 0 || y < 0 || x >= frame->view().width || y >= frame->view().height) return;
    std::uint8_t p[3];
    ctab::pixelAt(frame->view(), x, y, p);
    emit picked(ctab::Ycbcr{p[0], p[1], p[2]}, document_->table().classify(p[0], p[1], p[2]));
    return;
  }
  stroke_ = nextStrokeNumber();
  anchor_ = last_ = e.pos;
  if (e.modifiers & Qt::ShiftModifier) {
    gesture_ = Gesture::Rectangle;
    emit feedbackChanged();
    return;
  }
  gesture_ = Gesture::Stroke;
  dab(e.pos, e.pos);
}

void ImageBrushTool::move(const CanvasEvent& e) {
  if (gesture_ == Gesture::Stroke) dab(last_, e.pos);
  last_ = e.pos;
  if (gesture_ == Gesture::Rectangle) emit feedbackChanged();
}

void ImageBrushTool::release(const CanvasEvent& e) {
  const Frame* frame = frames_->current();
  if (gesture_ == Gesture::Rectangle && frame) {
    const auto colours = ctab::coloursInRect(
        frame->view(), static_cast<int>(std::floor(anchor_.x())), static_cast<int>(std::floor(anchor_.y())),
        static_cast<int>(std::floor(e.pos.x())), static_cast<int>(std::floor(e.pos.y())));
    document_->paintColours(stroke_, colours, brush_->colourRadius(), brush_->mode(),
                            brush_->classes());
  } else if (gesture_ == Gesture::Stroke) {
    dab(last_, e.pos);
  }
  gesture_ = Gesture::None;
  emit feedbackChanged();
}

void ImageBrushTool::dab(QPointF from, QPointF to) {
  const Frame* frame = frames_->current();
  if (!frame) return;
  const auto colours = ctab::coloursAlongStroke(frame->view(), from.x(), from.y(), to.x(), to.y(),
                                                brush_->imageRadius());
  document_->paintColours(stroke_, colours, brush_->colourRadius(), brush_->mode(),
                          brush_->classes());
  last_ = to;
}

void ImageBrushTool::paintFeedback(QPainter& painter, const QTransform& imageToView) const {
  if (gesture_ != Gesture::Rectangle) return;
  const QRectF image = QRectF(anchor_, last_).normalized();
  const QRectF pixels(QPointF(std::floor(image.left()), std::floor(image.top())),
                      QPointF(std::floor(image.right()) + 1, std::floor(image.bottom()) + 1));
  painter.setPen(QPen(Qt::white, 1, Qt::DashLine));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(imageToView.mapRect(pixels));
}

}  // namespace studio
