// The live preview: the current frame segmented with the document's table by the
// core's Segmenter, and the pictures the views draw of it. Edits only mark it stale;
// the segmentation runs once the event loop has taken every pending mouse event, so
// a slow frame drops intermediate segmentations, never strokes.
#pragma once

#include <QImage>
#include <QObject>

#include "ctab/segmentation.h"
#include "ctab/segmentation_summary.h"

#include "preview/stage_statistics.h"

namespace studio {

class EditorDocument;
struct Frame;

class SegmentationPreview : public QObject {
  Q_OBJECT
 public:
  SegmentationPreview(EditorDocument* document, QObject* parent = nullptr);

  void setFrame(const Frame* frame);
  const Frame* frame() const { return frame_; }
  ctab::Status setOptions(const ctab::SegmenterOptions& options);
  const ctab::SegmenterOptions& options() const { return segmenter_.options(); }

  /// Marks the preview stale and schedules one update.
  void invalidate();
  /// Brings the preview up to date now (tests, the screenshot mode).
  void flush();
  bool isStale() const { return stale_; }
  /// Counts finished updates (a benchmark waits for the next one).
  std::uint64_t updates() const { return updates_; }

  const ctab::Segmentation& segmentation() const { return result_; }
  const ctab::ClassImage& resolvedClasses() const { return resolved_; }
  /// The pictures of the raw and the resolved classes at an opacity, each drawn when
  /// first asked for after an update or at another opacity: a view shows one of them
  /// (none while the frame is shown plain), and each costs a pass over the frame.
  const QImage& rawOverlay(double opacity = 1.0) const;
  const QImage& resolvedOverlay(double opacity = 1.0) const;
  const ctab::SegmentationSummary& summary() const { return summary_; }
  const StageStatistics& statistics() const { return statistics_; }
  /// What happened at a pixel of the current frame (see ctab::Segmenter::explain).
  ctab::PixelExplanation explain(int x, int y) const;

 signals:
  void updated();

 protected:
  bool event(QEvent* event) override;

 private:
  void update();

  EditorDocument* document_;
  const Frame* frame_ = nullptr;
  ctab::Segmenter segmenter_;
  ctab::Segmentation result_;
  ctab::ClassImage resolved_;
  // A class image's picture, drawn when asked for: null until then, and again after
  // an update or at another opacity.
  struct OverlayCache {
    QImage image;
    double opacity = 1.0;
    const QImage& at(const ctab::ClassImage& classes, const ctab::ClassSet& set, double opacity);
  };
  mutable OverlayCache rawOverlay_, resolvedOverlay_;
  ctab::SegmentationSummary summary_;
  StageStatistics statistics_;
  bool stale_ = false;
  bool scheduled_ = false;  ///< an update event is posted
  std::uint64_t updates_ = 0;
};

}  // namespace studio
