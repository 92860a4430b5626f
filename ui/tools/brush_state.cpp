#include "tools/brush_state.h"

#include <algorithm>

#include <QSettings>

namespace studio {

void BrushState::setMode(ctab::PaintOp mode) {
  if (mode == mode_) return;
  mode_ = mode;
  emit changed();
}

void BrushState::setClasses(ctab::ClassBits classes) {
  if (classes == classes_ || classes == 0) return;
  classes_ = classes;
  emit changed();
}

void BrushState::setImageRadius(int radius) {
  radius = std::clamp(radius, 0, kMaxImageRadius);
  int& inUse = calibrating_ ? clickRadius_ : imageRadius_;
  if (radius == inUse) return;
  inUse = radius;
  emit changed();
}

void BrushState::setCalibrating(bool on) {
  if (on == calibrating_) return;
  calibrating_ = on;
  emit changed();
}

void BrushState::setColourRadius(int radius) {
  radius = std::clamp(radius, 0, kMaxColourRadius);
  if (radius == colourRadius_) return;
  colourRadius_ = radius;
  emit changed();
}

void BrushState::setConnectedOnly(bool connected) {
  if (connected == connected_) return;
  connected_ = connected;
  emit changed();
}

void BrushState::setTolerance(int cells) {
  cells = std::clamp(cells, 0, kMaxTolerance);
  if (cells == tolerance_) return;
  tolerance_ = cells;
  emit changed();
}

void BrushState::followClassEdit(const ctab::ClassMapping& mapping) {
  // The brush keeps painting the same classes wherever their bits moved.
  const ctab::ClassBits moved = ctab::remapBits(classes_, mapping);
  setClasses(moved ? moved : ctab::ClassBits(1));
}

void BrushState::restore(const QSettings& s) {
  imageRadius_ = std::clamp(s.value("brush/imageRadius", imageRadius_).toInt(), 0, kMaxImageRadius);
  clickRadius_ = std::clamp(s.value("brush/clickRadius", clickRadius_).toInt(), 0, kMaxImageRadius);
  emit changed();
  setColourRadius(s.value("brush/colourRadius", colourRadius_).toInt());
  setConnectedOnly(s.value("brush/connected", connected_).toBool());
  setTolerance(s.value("brush/tolerance", tolerance_).toInt());
}

void BrushState::save(QSettings& s) const {
  s.setValue("brush/imageRadius", imageRadius_);
  s.setValue("brush/clickRadius", clickRadius_);
  s.setValue("brush/colourRadius", colourRadius_);
  s.setValue("brush/connected", connected_);
  s.setValue("brush/tolerance", tolerance_);
}

QString BrushState::noChangeMessage(const ctab::ClassSet& set) const {
  const QString classes = QString::fromStdString(set.describe(classes_));
  switch (mode_) {
    case ctab::PaintOp::Add:
      return tr("No cell changed: they already hold %1").arg(classes);
    case ctab::PaintOp::SetExclusive:
      return tr("No cell changed: they already hold exactly %1").arg(classes);
    case ctab::PaintOp::Remove:
      return tr("No cell changed: none of them holds %1").arg(classes);
    case ctab::PaintOp::Clear:
      break;
  }
  return tr("No cell changed: they are already none");
}

}  // namespace studio
