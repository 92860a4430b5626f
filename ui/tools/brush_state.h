// What the brush paints and how big it is: the mode, the class set, the image radius
// (pixels) and the colour radius (cells). Shared by the tools, the palette and the
// toolbar; settings keep the sizes between sessions.
#pragma once

#include <QObject>

#include "ctab/color_table.h"

namespace studio {

class BrushState : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMaxImageRadius = 64;
  static constexpr int kMaxColourRadius = 16;

  explicit BrushState(QObject* parent = nullptr) : QObject(parent) {}

  ctab::PaintOp mode() const { return mode_; }
  ctab::ClassBits classes() const { return classes_; }
  int imageRadius() const { return imageRadius_; }
  int colourRadius() const { return colourRadius_; }

  void setMode(ctab::PaintOp mode);
  void setClasses(ctab::ClassBits classes);
  void setImageRadius(int radius);
  void setColourRadius(int radius);

 signals:
  void changed();

 private:
  ctab::PaintOp mode_ = ctab::PaintOp::Add;
  ctab::ClassBits classes_ = 1;  // the first class: a new user's first drag paints
  int imageRadius_ = 3;
  int colourRadius_ = 1;
};

}  // namespace studio
