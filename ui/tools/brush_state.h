// What the brush paints and how big it is: the mode, the class set, the image radius
// (pixels), the colour radius (cells) and which pixels of its disc a dab takes (those
// joined to the cursor's pixel within a colour tolerance, or all). A calibrate click
// has an image radius of its own (a wide painting brush is not a wide click): while
// calibrating, the image radius is the click's. Shared by the
// tools, the palette and the toolbar; settings keep the sizes between sessions.
#pragma once

#include <QObject>

class QSettings;

#include "ctab/brush_sampling.h"
#include "ctab/class_edit.h"
#include "ctab/class_set.h"
#include "ctab/color_table.h"

namespace studio {

class BrushState : public QObject {
  Q_OBJECT
 public:
  static constexpr int kMaxImageRadius = 64;
  static constexpr int kMaxColourRadius = 16;
  static constexpr int kMaxTolerance = 16;

  explicit BrushState(QObject* parent = nullptr) : QObject(parent) {}

  ctab::PaintOp mode() const { return mode_; }
  /// What to say when a stroke of this brush changed no cell: why it did not.
  QString noChangeMessage(const ctab::ClassSet& classes) const;
  ctab::ClassBits classes() const { return classes_; }
  /// The dab's radius: the brush's, or while calibrating the click's.
  int imageRadius() const { return calibrating_ ? clickRadius_ : imageRadius_; }
  bool calibrating() const { return calibrating_; }
  int colourRadius() const { return colourRadius_; }
  /// Connected dabs take only the pixels joined to the cursor's within the tolerance.
  bool connectedOnly() const { return connected_; }
  int tolerance() const { return tolerance_; }
  /// The dab these settings make, for the core's selection.
  ctab::DabOptions dabOptions() const {
    return {static_cast<double>(imageRadius_), tolerance_,
            connected_ ? ctab::DabShape::Connected : ctab::DabShape::Disc};
  }

  void setMode(ctab::PaintOp mode);
  void setClasses(ctab::ClassBits classes);
  /// Sets the radius of the dab in use (the click's while calibrating).
  void setImageRadius(int radius);
  void setCalibrating(bool on);
  void setColourRadius(int radius);
  void setConnectedOnly(bool connected);
  void setTolerance(int cells);
  /// The classes again after a class edit moved their bits (the first class if none is
  /// left).
  void followClassEdit(const ctab::ClassMapping& mapping);

  /// The sizes kept between sessions (group "brush" of the settings).
  void restore(const QSettings& settings);
  void save(QSettings& settings) const;

 signals:
  void changed();

 private:
  ctab::PaintOp mode_ = ctab::PaintOp::Add;
  ctab::ClassBits classes_ = 1;  // the first class: a new user's first drag paints
  int imageRadius_ = 3;
  int clickRadius_ = 3;  // the strokes-to-calibrate simulation's R (docs/QUALITY.md)
  bool calibrating_ = false;
  int colourRadius_ = 1;
  bool connected_ = true;
  int tolerance_ = ctab::DabOptions{}.tolerance;
};

}  // namespace studio
