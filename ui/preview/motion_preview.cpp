#include "preview/motion_preview.h"

#include <cmath>

#include <QDir>
#include <QFileInfo>

#include "ctab/image_io.h"

#include "document/frame_library.h"
#include "preview/segmentation_preview.h"

namespace studio {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

bool sameSpec(const ctab::MotionSpec& a, const ctab::MotionSpec& b) {
  return a.camera.f == b.camera.f && a.camera.cx == b.camera.cx && a.camera.cy == b.camera.cy &&
         a.camera.width == b.camera.width && a.camera.height == b.camera.height &&
         a.rPrev == b.rPrev && a.rCur == b.rCur && a.dt == b.dt && a.frameRate == b.frameRate &&
         a.refFraction == b.refFraction;
}

}  // namespace

MotionPreview::MotionPreview(SegmentationPreview* preview, QObject* parent)
    : QObject(parent), preview_(preview) {
  connect(preview_, &SegmentationPreview::updated, this, &MotionPreview::recompute);
}

void MotionPreview::setSource(MotionSource source) {
  source_ = source;
  recompute();
}
void MotionPreview::setManual(const ManualMotion& manual) {
  manual_ = manual;
  recompute();
}
void MotionPreview::setModel(ctab::CompensationModel model) {
  model_ = model;
  recompute();
}
void MotionPreview::setShowCorrectedImage(bool show) {
  showImage_ = show;
  recompute();
}
void MotionPreview::setShowCorrectedCentroids(bool show) {
  showCentroids_ = show;
  recompute();
}

bool MotionPreview::loadFile(const QString& path) {
  auto file = ctab::loadMotionFile(path.toStdString());
  if (!file) {
    problem_ = QString::fromStdString(file.error().message);
    emit changed();
    return false;
  }
  file_ = std::move(file.value());
  filePath_ = path;
  problem_.clear();
  model_ = file_->model;
  source_ = MotionSource::File;
  recompute();
  return true;
}

void MotionPreview::lookBeside(const QString& framePath) {
  const QString candidate = QFileInfo(framePath).dir().filePath("motion.json");
  if (candidate == filePath_ || !QFileInfo::exists(candidate)) return;
  loadFile(candidate);
}

void MotionPreview::recompute() {
  motion_.reset();
  corrected_ = QImage();
  shifts_.clear();
  const Frame* frame = preview_->frame();
  if (frame && source_ == MotionSource::File && file_) {
    if (const ctab::RollingShutterMotion* m = file_->find(frame->path.toStdString()))
      if (m->spec().camera.width == frame->view().width &&
          m->spec().camera.height == frame->view().height)
        motion_ = *m;
  } else if (frame && source_ == MotionSource::Manual) {
    ctab::MotionSpec spec;
    const int w = frame->view().width, h = frame->view().height;
    spec.camera = {manual_.f > 0 ? manual_.f : 0.9 * w,
                   manual_.cx >= 0 ? manual_.cx : (w - 1) / 2.0,
                   manual_.cy >= 0 ? manual_.cy : (h - 1) / 2.0, w, h};
    spec.frameRate = manual_.frameRate;
    spec.refFraction = manual_.refFraction;
    spec.dt = 1 / manual_.frameRate;
    // The head turned by its rates over one frame: R_prev is that far back.
    spec.rPrev = ctab::rotationFromPanTiltRoll(-manual_.panRateDegPerS * kDeg * spec.dt,
                                               -manual_.tiltRateDegPerS * kDeg * spec.dt,
                                               -manual_.rollRateDegPerS * kDeg * spec.dt);
    auto m = ctab::RollingShutterMotion::create(spec);
    if (m) motion_ = m.value();
  }
  if (motion_ && showImage_) {
    if (!warp_ || !warpSpec_ || !sameSpec(*warpSpec_, motion_->spec()) || warpModel_ != model_) {
      auto warp = ctab::CorrectionWarp::build(*motion_, model_);
      if (warp) {
        warp_ = warp.value();
        warpSpec_ = motion_->spec();
        warpModel_ = model_;
      }
    }
    ctab::YcbcrImage out;
    if (warp_ && warp_->apply(frame->view(), out)) {
      const std::vector<std::uint8_t> rgb = ctab::toRgb(out.view());
      corrected_ =
          QImage(rgb.data(), out.width, out.height, out.width * 3, QImage::Format_RGB888).copy();
    }
  }
  if (motion_ && showCentroids_) {
    for (const ctab::Blob& b : preview_->segmentation().blobs) {
      ctab::Point2 c;
      if (motion_->correctPoint({b.cx, b.cy}, model_, c))
        shifts_.push_back({QPointF(b.cx, b.cy), QPointF(c.x, c.y), b.area});
    }
  }
  emit changed();
}

}  // namespace studio
