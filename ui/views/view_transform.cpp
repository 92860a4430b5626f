#include "views/view_transform.h"

#include <algorithm>

namespace studio {

QTransform ViewTransform::imageToView() const {
  return QTransform(scale_, 0, 0, scale_, offset_.x(), offset_.y());
}

void ViewTransform::zoomAbout(QPointF viewPos, double factor) {
  const QPointF anchor = toImage(viewPos);
  scale_ = std::clamp(scale_ * factor, kMinScale, kMaxScale);
  offset_ = viewPos - anchor * scale_;
  fitting_ = false;
  emit changed();
}

void ViewTransform::panBy(QPointF delta) {
  offset_ += delta;
  fitting_ = false;
  emit changed();
}

void ViewTransform::fit(QSize view, QSize image) {
  fitting_ = true;
  if (image.isEmpty() || view.isEmpty()) return;
  scale_ = std::clamp(std::min(double(view.width()) / image.width(),
                               double(view.height()) / image.height()),
                      kMinScale, kMaxScale);
  offset_ = QPointF((view.width() - image.width() * scale_) / 2,
                    (view.height() - image.height() * scale_) / 2);
  emit changed();
}

void ViewTransform::actualSize(QSize view, QSize image, double devicePixelRatio) {
  fitting_ = false;
  scale_ = 1.0 / std::max(1.0, devicePixelRatio);
  offset_ = QPointF((view.width() - image.width() * scale_) / 2,
                    (view.height() - image.height() * scale_) / 2);
  emit changed();
}

void ViewTransform::set(double scale, QPointF offset) {
  scale_ = std::clamp(scale, kMinScale, kMaxScale);
  offset_ = offset;
  fitting_ = false;
  emit changed();
}

}  // namespace studio
