// The rolling-shutter view of the current frame: its motion (typed in by the user,
// or read from a motion.json beside the frames), the frame corrected by the core's
// CorrectionWarp, and the blob centroids corrected by the core's compensator.
// Nothing here computes a correction itself.
#pragma once

#include <optional>
#include <vector>

#include <QImage>
#include <QObject>
#include <QPointF>
#include <QString>

#include "ctab/compensation.h"
#include "ctab/correction_warp.h"
#include "ctab/motion_file.h"

namespace studio {

class SegmentationPreview;
struct Frame;

/// A motion typed in by the user: the head's rates over one frame and the camera.
struct ManualMotion {
  double panRateDegPerS = 0, tiltRateDegPerS = 0, rollRateDegPerS = 0;
  double f = 0;             ///< 0: from the frame's width (a 58-degree lens)
  double cx = -1, cy = -1;  ///< the optical centre; negative: the frame's centre
  double frameRate = 30;
  double refFraction = 0.75;
};

enum class MotionSource { None, Manual, File };

struct CentroidShift {
  QPointF recorded, corrected;
  std::uint32_t area = 0;  ///< the blob's, so that views apply their minimum blob size
};

class MotionPreview : public QObject {
  Q_OBJECT
 public:
  explicit MotionPreview(SegmentationPreview* preview, QObject* parent = nullptr);

  MotionSource source() const { return source_; }
  const ManualMotion& manual() const { return manual_; }
  ctab::CompensationModel model() const { return model_; }
  bool showCorrectedImage() const { return showImage_; }
  bool showCorrectedCentroids() const { return showCentroids_; }
  /// The motion file in use ("" for none) and why the last one could not be read.
  const QString& filePath() const { return filePath_; }
  const QString& problem() const { return problem_; }

  void setSource(MotionSource source);
  void setManual(const ManualMotion& manual);
  void setModel(ctab::CompensationModel model);
  void setShowCorrectedImage(bool show);
  void setShowCorrectedCentroids(bool show);
  /// Reads a motion file (a bad one is reported in problem() and not used).
  bool loadFile(const QString& path);
  /// Looks for motion.json beside a frame and loads it when found and not loaded yet.
  void lookBeside(const QString& framePath);

  /// The current frame's motion, when there is one.
  const std::optional<ctab::RollingShutterMotion>& motion() const { return motion_; }
  /// The corrected frame (null unless shown and a motion is known).
  const QImage& correctedImage() const { return corrected_; }
  /// Recorded and corrected centroid of every blob (empty unless shown).
  const std::vector<CentroidShift>& centroidShifts() const { return shifts_; }

 signals:
  void changed();

 private:
  void recompute();

  SegmentationPreview* preview_;
  MotionSource source_ = MotionSource::None;
  ManualMotion manual_;
  ctab::CompensationModel model_ = ctab::CompensationModel::Exact;
  bool showImage_ = false, showCentroids_ = false;
  QString filePath_, problem_;
  std::optional<ctab::MotionFile> file_;
  std::optional<ctab::RollingShutterMotion> motion_;
  std::optional<ctab::CorrectionWarp> warp_;
  std::optional<ctab::MotionSpec> warpSpec_;
  ctab::CompensationModel warpModel_ = ctab::CompensationModel::Exact;
  QImage corrected_;
  std::vector<CentroidShift> shifts_;
};

}  // namespace studio
