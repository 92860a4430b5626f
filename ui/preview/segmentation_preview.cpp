#include "preview/segmentation_preview.h"

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "render/class_overlay.h"

namespace studio {

SegmentationPreview::SegmentationPreview(EditorDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setSingleShot(true);
  timer_.setInterval(0);
  connect(&timer_, &QTimer::timeout, this, &SegmentationPreview::update);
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
  if (!timer_.isActive()) timer_.start();
}

void SegmentationPreview::flush() {
  if (stale_) update();
}

void SegmentationPreview::update() {
  timer_.stop();
  stale_ = false;
  if (!frame_) {
    result_ = {};
    resolved_ = {};
    rawOverlay_ = resolvedOverlay_ = QImage();
    summary_ = {};
  } else {
    if (!segmenter_.segment(frame_->view(), document_->table(), result_)) return;
    statistics_.add(result_.timings);
    ctab::renderRuns(result_.runs, result_.width, result_.height, resolved_);
    rawOverlay_ = classOverlay(result_.rawClasses, document_->classes());
    resolvedOverlay_ = classOverlay(resolved_, document_->classes());
    summary_ = ctab::summarize(result_);
  }
  ++updates_;
  emit updated();
}

ctab::PixelExplanation SegmentationPreview::explain(int x, int y) const {
  return segmenter_.explain(result_, x, y);
}

}  // namespace studio
