#include "views/image_canvas.h"

#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "render/class_overlay.h"
#include "render/mask_outline.h"
#include "tools/canvas_tool.h"
#include "views/view_transform.h"

namespace studio {

ImageCanvas::ImageCanvas(ViewTransform* transform, QWidget* parent)
    : QWidget(parent), transform_(transform) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setCursor(Qt::CrossCursor);
  setMinimumSize(160, 120);
  connect(transform_, &ViewTransform::changed, this, [this] {
    update();
    emit zoomChanged();
  });
}

void ImageCanvas::setImage(const QImage& image) {
  const bool resized = image.size() != image_.size();
  image_ = image;
  if (resized || transform_->fitting()) transform_->fit(size(), image_.size());
  update();
}

void ImageCanvas::setOverlay(const QImage& overlay) {
  overlay_ = overlay;
  update();
}

void ImageCanvas::setBlobs(const std::vector<ctab::Blob>* blobs, const ctab::ClassSet* classes,
                           int minArea) {
  blobs_ = blobs;
  classes_ = classes;
  minBlobArea_ = minArea;
  update();
}

void ImageCanvas::setTool(CanvasTool* tool) {
  tool_ = tool;
  restoreToolCursor();
  update();
}

void ImageCanvas::restoreToolCursor() {
  setCursor(tool_ ? tool_->cursorAt({}) : Qt::CrossCursor);
}

void ImageCanvas::setCursorRadius(int imagePixels) {
  cursorRadius_ = imagePixels;
  update();
}

std::optional<QPoint> ImageCanvas::pixelAt(QPointF viewPos) const {
  const QPointF p = transform_->toImage(viewPos);
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  if (image_.isNull() || x < 0 || y < 0 || x >= image_.width() || y >= image_.height())
    return std::nullopt;
  return QPoint(x, y);
}

void ImageCanvas::setEmptyText(const QString& text) {
  emptyText_ = text;
  update();
}

void ImageCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(48, 48, 48));
  if (image_.isNull()) {
    painter.setPen(QColor(200, 200, 200));
    painter.drawText(rect(), Qt::AlignCenter,
                     emptyText_.isEmpty()
                         ? tr("Open camera frames (Ctrl+Shift+O) or drop them here")
                         : emptyText_);
    return;
  }
  // No smoothing: zoomed-in pixels stay sharp squares, as the segmenter sees them.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.setTransform(transform_->imageToView());
  painter.drawImage(QPointF(0, 0), image_);
  if (!overlay_.isNull()) painter.drawImage(QPointF(0, 0), overlay_);
  if (!marks_.isNull()) painter.drawImage(QPointF(0, 0), marks_);
  painter.resetTransform();
  drawMaskOutline(painter, marksOutline_, transform_->imageToView(), QColor(255, 0, 255));
  painter.setRenderHint(QPainter::Antialiasing, true);
  if (blobs_ && classes_) paintBlobs(painter);
  if (shifts_) paintCentroidShifts(painter);
  if (tool_) tool_->paintFeedback(painter, transform_->imageToView());
  if (tool_ && !tool_->banner().isEmpty()) paintBanner(painter, tool_->banner());
  if (mouse_ && cursorRadius_ >= 0) {
    const QPointF centre = *mouse_;
    const double r = (cursorRadius_ + 0.5) * transform_->scale();
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(0, 0, 0, 160), 3));
    painter.drawEllipse(centre, r, r);
    painter.setPen(QPen(Qt::white, 1));
    painter.drawEllipse(centre, r, r);
  }
}

void ImageCanvas::paintBanner(QPainter& painter, const QString& text) const {
  // Top left, over the frame, small enough to leave the frame visible.
  QFont font = painter.font();
  font.setBold(true);
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const QRect box =
      metrics.boundingRect(QRect(0, 0, width() - 16, height()), Qt::TextWordWrap, text)
          .adjusted(-6, -3, 6, 3);
  const QRect at = box.translated(8 - box.left(), 8 - box.top());
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(20, 20, 20, 190));
  painter.drawRoundedRect(at, 4, 4);
  painter.setPen(QColor(255, 235, 130));
  painter.drawText(at.adjusted(6, 3, -6, -3), Qt::TextWordWrap, text);
}

void ImageCanvas::setMarks(const QImage& marks, const ctab::PixelMask& outline) {
  marks_ = marks;
  marksOutline_ = outline;
  update();
}

void ImageCanvas::setCentroidShifts(const std::vector<CentroidShift>* shifts, int minArea) {
  shifts_ = shifts;
  minShiftArea_ = minArea;
  update();
}

void ImageCanvas::paintCentroidShifts(QPainter& painter) const {
  const QTransform t = transform_->imageToView();
  painter.setRenderHint(QPainter::Antialiasing, true);
  for (const CentroidShift& s : *shifts_) {
    if (s.area < static_cast<std::uint32_t>(minShiftArea_)) continue;
    const QPointF from = t.map(s.recorded + QPointF(0.5, 0.5)),
                  to = t.map(s.corrected + QPointF(0.5, 0.5));
    painter.setPen(QPen(QColor(0, 0, 0, 200), 3));
    painter.drawLine(from, to);
    painter.setPen(QPen(QColor(255, 230, 0), 1.5));
    painter.drawLine(from, to);
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(to, 4, 4);
  }
}

void ImageCanvas::paintBlobs(QPainter& painter) const {
  const QTransform t = transform_->imageToView();
  QFont font = painter.font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.9));
  painter.setFont(font);
  for (const ctab::Blob& b : *blobs_) {
    if (b.area < static_cast<std::uint32_t>(minBlobArea_)) continue;
    const QRectF box = t.mapRect(QRectF(QPointF(b.x0, b.y0), QPointF(b.x1 + 1, b.y1 + 1)));
    const QColor colour = toQColor(classes_->displayColor(b.cls));
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(0, 0, 0, 180), 3));
    painter.drawRect(box);
    painter.setPen(QPen(colour, 1.5));
    painter.drawRect(box);
    const QPointF c = t.map(QPointF(b.cx + 0.5, b.cy + 0.5));  // centre of the mean pixel
    painter.setPen(QPen(Qt::white, 1.5));
    painter.drawLine(c - QPointF(5, 0), c + QPointF(5, 0));
    painter.drawLine(c - QPointF(0, 5), c + QPointF(0, 5));
    const QString name = QString::fromStdString(classes_->describe(b.cls));
    const QPointF textAt = box.topLeft() + QPointF(2, -4);
    painter.setPen(QColor(0, 0, 0));
    painter.drawText(textAt + QPointF(1, 1), name);
    painter.setPen(colour.lighter(130));
    painter.drawText(textAt, name);
  }
}

void ImageCanvas::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && spaceHeld_)) {
    panning_ = true;
    pannedWithSpace_ = spaceHeld_;
    panFrom_ = event->localPos();
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() == Qt::LeftButton && tool_ && !image_.isNull()) {
    toolActive_ = true;
    tool_->press({transform_->toImage(event->localPos()), event->modifiers()});
  } else if (event->button() == Qt::RightButton && tool_ && !image_.isNull()) {
    tool_->rightPress({transform_->toImage(event->localPos()), event->modifiers(),
                       1.0 / std::max(1e-9, transform_->scale())});
  }
}

void ImageCanvas::mouseMoveEvent(QMouseEvent* event) {
  mouse_ = event->localPos();
  if (panning_) {
    transform_->panBy(event->localPos() - panFrom_);
    panFrom_ = event->localPos();
  } else if (toolActive_) {
    tool_->move({transform_->toImage(event->localPos()), event->modifiers()});
  } else if (tool_ && !image_.isNull() && !spaceHeld_) {
    tool_->hover({transform_->toImage(event->localPos()), event->modifiers()});
  }
  reportHover(event->localPos());
  update();
}

void ImageCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_ && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
    panning_ = false;
    restoreToolCursor();
    return;
  }
  if (event->button() == Qt::LeftButton && toolActive_) {
    toolActive_ = false;
    tool_->release({transform_->toImage(event->localPos()), event->modifiers()});
  }
}

void ImageCanvas::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0 || image_.isNull()) return;
  transform_->zoomAbout(event->position(), std::pow(1.25, steps));
  event->accept();
}

bool ImageCanvas::event(QEvent* event) {
  // Space is the canvas's own while it has the focus (pan, or tap to freeze): a
  // window shortcut on it would take the key before keyPressEvent saw it.
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_Space && key->modifiers() == Qt::NoModifier) {
      event->accept();
      return true;
    }
  }
  return QWidget::event(event);
}

void ImageCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    spaceHeld_ = true;
    pannedWithSpace_ = false;
    setCursor(Qt::OpenHandCursor);
    return;
  }
  QWidget::keyPressEvent(event);
}

void ImageCanvas::keyReleaseEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    spaceHeld_ = false;
    restoreToolCursor();
    if (!pannedWithSpace_) emit spaceTapped();
    return;
  }
  QWidget::keyReleaseEvent(event);
}

void ImageCanvas::leaveEvent(QEvent*) {
  mouse_.reset();
  if (tool_) tool_->leave();
  emit hovered(QPoint(-1, -1));
  update();
}

void ImageCanvas::resizeEvent(QResizeEvent*) {
  if (transform_->fitting()) transform_->fit(size(), image_.size());
}

void ImageCanvas::reportHover(QPointF viewPos) {
  emit hovered(pixelAt(viewPos).value_or(QPoint(-1, -1)));
}

}  // namespace studio
