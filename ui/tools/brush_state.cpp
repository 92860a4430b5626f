#include "tools/brush_state.h"

#include <algorithm>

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
  if (radius == imageRadius_) return;
  imageRadius_ = radius;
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

}  // namespace studio
