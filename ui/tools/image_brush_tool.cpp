#include "tools/image_brush_tool.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "render/mask_outline.h"
#include "tools/brush_state.h"

namespace studio {

int nextStrokeNumber() {
  static int counter = 0;
  return ++counter;
}

ImageBrushTool::ImageBrushTool(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                               QObject* parent)
    : QObject(parent), document_(document), frames_(frames), brush_(brush) {
  // What a press would take changes with the frame and the brush, not only the cursor.
  connect(brush_, &BrushState::changed, this, &ImageBrushTool::refreshHover);
  connect(frames_, &FrameLibrary::currentChanged, this, &ImageBrushTool::refreshHover);
}

void ImageBrushTool::press(const CanvasEvent& e) {
  const Frame* frame = frames_->current();
  if (!frame) return;
  if (e.modifiers & Qt::AltModifier) {
    const int x = static_cast<int>(std::floor(e.pos.x())),
              y = static_cast<int>(std::floor(e.pos.y()));
    if (x < 0 || y < 0 || x >= frame->view().width || y >= frame->view().height) return;
    std::uint8_t p[3];
    ctab::pixelAt(frame->view(), x, y, p);
    emit picked(ctab::Ycbcr{p[0], p[1], p[2]}, document_->table().classify(p[0], p[1], p[2]));
    return;
  }
  stroke_ = nextStrokeNumber();
  strokeCells_ = strokeColours_ = 0;
  anchor_ = last_ = e.pos;
  if (e.modifiers & Qt::ShiftModifier) {
    gesture_ = Gesture::Rectangle;
    selection_ = {};
    setReach({});
    emit feedbackChanged();
    return;
  }
  gesture_ = Gesture::Stroke;
  setReach({});
  dab(e.pos, e.pos);
}

void ImageBrushTool::move(const CanvasEvent& e) {
  hovered_ = e.pos;
  if (gesture_ == Gesture::Stroke) dab(last_, e.pos);
  last_ = e.pos;
  if (gesture_ == Gesture::Rectangle) emit feedbackChanged();
}

void ImageBrushTool::release(const CanvasEvent& e) {
  const Frame* frame = frames_->current();
  if (gesture_ == Gesture::Rectangle && frame) {
    const auto colours = ctab::coloursInRect(
        frame->view(), static_cast<int>(std::floor(anchor_.x())),
        static_cast<int>(std::floor(anchor_.y())), static_cast<int>(std::floor(e.pos.x())),
        static_cast<int>(std::floor(e.pos.y())));
    strokeColours_ += int(colours.size());
    strokeCells_ += document_->paintColours(stroke_, colours, brush_->colourRadius(),
                                            brush_->mode(), brush_->classes());
  } else if (gesture_ == Gesture::Stroke) {
    dab(last_, e.pos);
  }
  if (gesture_ != Gesture::None) sayIfNothingChanged();
  gesture_ = Gesture::None;
  hovered_ = e.pos;
  refreshHover();
}

void ImageBrushTool::hover(const CanvasEvent& e) {
  // Shift and Alt presses take a rectangle or a single colour, not a dab.
  hovered_ = e.modifiers & (Qt::ShiftModifier | Qt::AltModifier) ? std::nullopt
                                                                 : std::optional<QPointF>(e.pos);
  refreshHover();
}

void ImageBrushTool::leave() {
  if (gesture_ != Gesture::None) return;
  hovered_.reset();
  refreshHover();
}

void ImageBrushTool::refreshHover() {
  if (gesture_ != Gesture::None) return;  // a stroke shows its own dabs
  const Frame* frame = frames_->current();
  if (!frame || !hovered_) {
    selection_ = {};
    setReach({});
  } else {
    selection_ = ctab::selectDab(frame->view(), hovered_->x(), hovered_->y(), brush_->dabOptions());
    setReach(ctab::coloursOf(frame->view(), selection_));
  }
  emit feedbackChanged();
}

void ImageBrushTool::dab(QPointF from, QPointF to) {
  const Frame* frame = frames_->current();
  if (!frame) return;
  const ctab::DabOptions options = brush_->dabOptions();
  const ctab::PixelMask taken =
      ctab::selectStroke(frame->view(), from.x(), from.y(), to.x(), to.y(), options);
  const auto colours = ctab::coloursOf(frame->view(), taken);
  strokeColours_ += int(colours.size());
  strokeCells_ += document_->paintColours(stroke_, colours, brush_->colourRadius(), brush_->mode(),
                                          brush_->classes());
  last_ = to;
  // The outline follows the cursor's dab; the slice shows the whole stroke's reach.
  selection_ = ctab::selectDab(frame->view(), to.x(), to.y(), options);
  std::vector<ctab::Ycbcr> reach = reach_;
  reach.insert(reach.end(), colours.begin(), colours.end());
  setReach(std::move(reach));
  emit feedbackChanged();
}

void ImageBrushTool::sayIfNothingChanged() {
  if (strokeCells_ > 0 || strokeColours_ == 0) return;
  emit changedNothing(brush_->noChangeMessage(document_->classes()));
}

void ImageBrushTool::setReach(std::vector<ctab::Ycbcr> colours) {
  auto cell = [](const ctab::Ycbcr& c) { return ctab::cellIndex(c.y, c.cb, c.cr); };
  std::sort(colours.begin(), colours.end(),
            [&](const ctab::Ycbcr& a, const ctab::Ycbcr& b) { return cell(a) < cell(b); });
  colours.erase(
      std::unique(colours.begin(), colours.end(),
                  [&](const ctab::Ycbcr& a, const ctab::Ycbcr& b) { return cell(a) == cell(b); }),
      colours.end());
  const bool same =
      colours.size() == reach_.size() &&
      std::equal(colours.begin(), colours.end(), reach_.begin(),
                 [&](const ctab::Ycbcr& a, const ctab::Ycbcr& b) { return cell(a) == cell(b); });
  if (same) return;
  reach_ = std::move(colours);
  emit reachChanged();
}

void ImageBrushTool::paintFeedback(QPainter& painter, const QTransform& imageToView) const {
  if (gesture_ == Gesture::Rectangle) {
    const QRectF image = QRectF(anchor_, last_).normalized();
    const QRectF pixels(QPointF(std::floor(image.left()), std::floor(image.top())),
                        QPointF(std::floor(image.right()) + 1, std::floor(image.bottom()) + 1));
    painter.setPen(QPen(Qt::white, 1, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(imageToView.mapRect(pixels));
    return;
  }
  drawMaskOutline(painter, selection_, imageToView, QColor(255, 255, 120));
}

}  // namespace studio
