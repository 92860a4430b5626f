// The central view: one image canvas with the chosen overlay, or the split view with
// the original on the left and the resolved classes on the right, zoom and pan in
// sync. It shows what the preview computed and forwards gestures to the tool.
#pragma once

#include <QWidget>

#include "ctab/class_set.h"

class QSplitter;

namespace studio {

class CanvasTool;
class ImageCanvas;
class MotionPreview;
class SegmentationPreview;
class ViewTransform;
struct Frame;

enum class Overlay { Original, Raw, Resolved };

class ImageViewArea : public QWidget {
  Q_OBJECT
 public:
  ImageViewArea(SegmentationPreview* preview, QWidget* parent = nullptr);

  void setClasses(const ctab::ClassSet* classes);
  void setTool(CanvasTool* tool);
  void setCursorRadius(int pixels);

  Overlay overlay() const { return overlay_; }
  bool blobsShown() const { return blobs_; }
  bool split() const { return split_; }
  void setOverlay(Overlay overlay);
  void setBlobsShown(bool shown);
  void setSplit(bool split);
  void setOverlayOpacity(double opacity);
  void setMinBlobArea(int pixels);
  /// The rolling-shutter view: its corrected frame replaces the split view's right
  /// side, its centroid shifts are drawn over the recorded frame.
  void setMotion(const MotionPreview* motion) { motion_ = motion; }

  void fit();
  void actualSize();

  ImageCanvas* primary() const { return primary_; }
  ImageCanvas* secondary() const { return secondary_; }
  ViewTransform* transform() const { return transform_; }

 signals:
  void hovered(QPoint pixel);
  /// Space tapped on either canvas (see ImageCanvas::spaceTapped).
  void spaceTapped();

 public slots:
  /// Takes the preview's frame and pictures into the canvases.
  void refresh();

 private:
  SegmentationPreview* preview_;
  const MotionPreview* motion_ = nullptr;
  const ctab::ClassSet* classes_ = nullptr;
  ViewTransform* transform_;
  QSplitter* splitter_;
  ImageCanvas* primary_;
  ImageCanvas* secondary_;
  Overlay overlay_ = Overlay::Resolved;
  double opacity_ = 0.85;  ///< drawn into the overlay pictures, not by the canvases
  bool blobs_ = false, split_ = false;
  int minBlobArea_ = 20;
};

}  // namespace studio
