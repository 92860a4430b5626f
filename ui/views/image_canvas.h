// One image view: a camera frame with an optional class overlay and blobs, zoomed
// with the wheel about the cursor, panned with the middle button or Space + drag,
// nearest-neighbour pixels, aspect ratio always kept. Left-button gestures go to the
// current tool; the brush's image radius is drawn as the cursor's outline.
#pragma once

#include <optional>
#include <vector>

#include <QImage>
#include <QWidget>

#include "ctab/class_set.h"
#include "ctab/pixel_mask.h"
#include "ctab/segmentation.h"

#include "preview/motion_preview.h"

namespace studio {

class CanvasTool;
class ViewTransform;

class ImageCanvas : public QWidget {
  Q_OBJECT
 public:
  ImageCanvas(ViewTransform* transform, QWidget* parent = nullptr);

  void setImage(const QImage& image);
  /// What the empty canvas asks for (e.g. naming the table the frames are for); ""
  /// for the usual request.
  void setEmptyText(const QString& text);
  /// Drawn as given, its opacity inside it (see classOverlay); a null image shows none.
  void setOverlay(const QImage& overlay);
  /// A translucent layer over the overlay and the outline of the pixels it marks (a
  /// comparison's changed pixels): what is painted stays visible under them.
  void setMarks(const QImage& marks, const ctab::PixelMask& outline);
  const QImage& marks() const { return marks_; }
  void setBlobs(const std::vector<ctab::Blob>* blobs, const ctab::ClassSet* classes, int minArea);
  /// Lines from recorded to corrected blob centroids (null: none), drawn over the frame.
  void setCentroidShifts(const std::vector<CentroidShift>* shifts, int minArea);
  /// The tool that left-button gestures go to; its cursor and banner are shown.
  void setTool(CanvasTool* tool);
  void setCursorRadius(int imagePixels);

  const QImage& image() const { return image_; }
  const QImage& overlay() const { return overlay_; }
  ViewTransform* transform() const { return transform_; }
  /// The image pixel under a view position, or nullopt outside the image.
  std::optional<QPoint> pixelAt(QPointF viewPos) const;

 signals:
  void hovered(QPoint pixel);  ///< (-1, -1) when the cursor left the image
  /// Space pressed and released without panning: the live view's freeze key (held and
  /// dragged, Space pans, as in image editors).
  void spaceTapped();
  void zoomChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  bool event(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void paintBlobs(QPainter& painter) const;
  void paintCentroidShifts(QPainter& painter) const;
  void paintBanner(QPainter& painter, const QString& text) const;
  void restoreToolCursor();
  void reportHover(QPointF viewPos);

  ViewTransform* transform_;
  QImage image_, overlay_, marks_;
  ctab::PixelMask marksOutline_;
  const std::vector<ctab::Blob>* blobs_ = nullptr;
  const ctab::ClassSet* classes_ = nullptr;
  int minBlobArea_ = 1;
  const std::vector<CentroidShift>* shifts_ = nullptr;
  int minShiftArea_ = 1;
  CanvasTool* tool_ = nullptr;
  int cursorRadius_ = -1;
  std::optional<QPointF> mouse_;
  bool spaceHeld_ = false, panning_ = false, toolActive_ = false, pannedWithSpace_ = false;
  QPointF panFrom_;
  QString emptyText_;
};

}  // namespace studio
