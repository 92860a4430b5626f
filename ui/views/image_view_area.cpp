#include "views/image_view_area.h"

#include <QSplitter>
#include <QVBoxLayout>

#include "document/frame_library.h"
#include "preview/motion_preview.h"
#include "preview/segmentation_preview.h"
#include "views/image_canvas.h"
#include "views/view_transform.h"

namespace studio {

ImageViewArea::ImageViewArea(SegmentationPreview* preview, QWidget* parent)
    : QWidget(parent), preview_(preview), transform_(new ViewTransform(this)) {
  splitter_ = new QSplitter(Qt::Horizontal, this);
  primary_ = new ImageCanvas(transform_, splitter_);
  secondary_ = new ImageCanvas(transform_, splitter_);
  primary_->setObjectName("imageCanvas");
  secondary_->setObjectName("resolvedCanvas");
  secondary_->hide();
  connect(primary_, &ImageCanvas::spaceTapped, this, &ImageViewArea::spaceTapped);
  connect(secondary_, &ImageCanvas::spaceTapped, this, &ImageViewArea::spaceTapped);
  splitter_->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);
  setFocusProxy(primary_);
  for (ImageCanvas* canvas : {primary_, secondary_})
    connect(canvas, &ImageCanvas::hovered, this, &ImageViewArea::hovered);
  connect(preview_, &SegmentationPreview::updated, this, &ImageViewArea::refresh);
}

void ImageViewArea::setClasses(const ctab::ClassSet* classes) {
  classes_ = classes;
  refresh();
}

void ImageViewArea::setTool(CanvasTool* tool) {
  primary_->setTool(tool);
  secondary_->setTool(tool);
}

void ImageViewArea::setCursorRadius(int pixels) {
  primary_->setCursorRadius(pixels);
  secondary_->setCursorRadius(pixels);
}

void ImageViewArea::setOverlay(Overlay overlay) {
  overlay_ = overlay;
  refresh();
}

void ImageViewArea::setBlobsShown(bool shown) {
  blobs_ = shown;
  refresh();
}

void ImageViewArea::setSplit(bool split) {
  split_ = split;
  secondary_->setVisible(split);
  if (split) splitter_->setSizes({1, 1});
  refresh();
}

void ImageViewArea::setOverlayOpacity(double opacity) {
  opacity_ = opacity;
  refresh();
}

void ImageViewArea::setMinBlobArea(int pixels) {
  minBlobArea_ = pixels;
  refresh();
}

void ImageViewArea::fit() {
  transform_->fit(primary_->size(), primary_->image().size());
}

void ImageViewArea::actualSize() {
  transform_->actualSize(primary_->size(), primary_->image().size(), devicePixelRatioF());
}

void ImageViewArea::refresh() {
  const Frame* frame = preview_->frame();
  const QImage image = frame ? frame->rgb : QImage();
  // Only the overlay shown is asked for: the preview draws each on demand.
  const auto chosenOverlay = [this] {
    return overlay_ == Overlay::Raw        ? preview_->rawOverlay(opacity_)
           : overlay_ == Overlay::Resolved ? preview_->resolvedOverlay(opacity_)
                                           : QImage();
  };
  const auto* blobs = blobs_ && frame ? &preview_->segmentation().blobs : nullptr;
  primary_->setImage(image);
  const bool shifts = motion_ && motion_->showCorrectedCentroids() && frame;
  primary_->setCentroidShifts(shifts ? &motion_->centroidShifts() : nullptr, minBlobArea_);
  if (split_ && motion_ && motion_->showCorrectedImage() && !motion_->correctedImage().isNull()) {
    // Left as recorded, right as if the whole frame had been taken at once.
    primary_->setOverlay(chosenOverlay());
    primary_->setBlobs(blobs, classes_, minBlobArea_);
    secondary_->setImage(motion_->correctedImage());
    secondary_->setOverlay(QImage());
    secondary_->setBlobs(nullptr, classes_, minBlobArea_);
    return;
  }
  if (split_) {
    // Left the camera's view, right the robot's: the classes it resolves.
    primary_->setOverlay(QImage());
    primary_->setBlobs(nullptr, classes_, minBlobArea_);
    secondary_->setImage(image);
    secondary_->setOverlay(preview_->resolvedOverlay(opacity_));
    secondary_->setBlobs(blobs, classes_, minBlobArea_);
    return;
  }
  primary_->setOverlay(chosenOverlay());
  primary_->setBlobs(blobs, classes_, minBlobArea_);
}

}  // namespace studio
