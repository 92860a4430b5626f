#include "preview/segmentation_preview.h"

#include <QCoreApplication>

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "render/class_overlay.h"

namespace studio {
namespace {

// The event that runs a scheduled update. A posted event, not a zero-length timer:
// Qt posts a widget's repaint at low priority, so the update runs before the views
// repaint and they paint once, with the new segmentation, instead of first repainting
// the stale one (an edit's cursor feedback asks for a repaint too). Window-system
// events still come first: every pending mouse event is taken before it runs.
const QEvent::Type kUpdateEvent = static_cast<QEvent::Type>(QEvent::registerEventType());

}  // namespace

SegmentationPreview::SegmentationPreview(EditorDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  connect(document_, &EditorDocument::tableChanged, this, &SegmentationPreview::invalidate);
  connect(document_, &EditorDocument::classesChanged, this, &SegmentationPreview::invalidate);
}

void SegmentationPreview::setFrame(const Frame* frame) {
  frame_ = frame;
  invalidate();
}

ctab::Status SegmentationPreview::setOptions(const ctab::SegmenterOptions& options) {
  ctab::Status status = segmenter_.setOptions(options);
  if (status) invalidate();
  return status;
}

void SegmentationPreview::invalidate() {
  stale_ = true;
  if (scheduled_) return;
  scheduled_ = true;
  QCoreApplication::postEvent(this, new QEvent(kUpdateEvent));
}

bool SegmentationPreview::event(QEvent* event) {
  if (event->type() != kUpdateEvent) return QObject::event(event);
  scheduled_ = false;
  if (stale_) update();
  return true;
}

void SegmentationPreview::flush() {
  if (stale_) update();
}

void SegmentationPreview::update() {
  stale_ = false;
  if (!frame_) {
    result_ = {};
    resolved_ = {};
    summary_ = {};
  } else {
    if (!segmenter_.segment(frame_->view(), document_->table(), result_)) return;
    statistics_.add(result_.timings);
    ctab::renderRuns(result_.runs, result_.width, result_.height, resolved_);
    summary_ = ctab::summarize(result_);
  }
  rawOverlay_.image = resolvedOverlay_.image = QImage();
  ++updates_;
  emit updated();
}

const QImage& SegmentationPreview::OverlayCache::at(const ctab::ClassImage& classes,
                                                    const ctab::ClassSet& set, double wanted) {
  // Without a frame the class image is empty, and so is its picture.
  if ((image.isNull() && !classes.pixels.empty()) || wanted != opacity)
    image = classOverlay(classes, set, 2, wanted);
  opacity = wanted;
  return image;
}

const QImage& SegmentationPreview::rawOverlay(double opacity) const {
  return rawOverlay_.at(result_.rawClasses, document_->classes(), opacity);
}

const QImage& SegmentationPreview::resolvedOverlay(double opacity) const {
  return resolvedOverlay_.at(resolved_, document_->classes(), opacity);
}

ctab::PixelExplanation SegmentationPreview::explain(int x, int y) const {
  return segmenter_.explain(result_, x, y);
}

}  // namespace studio
