// Zoom and pan of an image in a view, shared by the two halves of the split view so
// that they move together: view = image * scale + offset.
#pragma once

#include <QObject>
#include <QPointF>
#include <QSize>
#include <QTransform>

namespace studio {

class ViewTransform : public QObject {
  Q_OBJECT
 public:
  static constexpr double kMinScale = 0.05;
  static constexpr double kMaxScale = 64.0;

  explicit ViewTransform(QObject* parent = nullptr) : QObject(parent) {}

  double scale() const { return scale_; }
  QPointF offset() const { return offset_; }
  /// Whether the image follows the view's size (until the user zooms or pans).
  bool fitting() const { return fitting_; }
  QTransform imageToView() const;
  QPointF toImage(QPointF view) const { return (view - offset_) / scale_; }
  QPointF toView(QPointF image) const { return image * scale_ + offset_; }

  /// Scales by factor keeping the image point under viewPos where it is.
  void zoomAbout(QPointF viewPos, double factor);
  void panBy(QPointF delta);
  /// The whole image, centred, as large as the view allows (aspect ratio kept).
  void fit(QSize view, QSize image);
  /// One image pixel per device pixel, centred on the view's centre.
  void actualSize(QSize view, QSize image, double devicePixelRatio);
  void set(double scale, QPointF offset);

 signals:
  void changed();

 private:
  double scale_ = 1.0;
  QPointF offset_;
  bool fitting_ = true;
};

}  // namespace studio
