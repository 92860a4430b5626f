// The classes to paint with: one button per class in its display colour, keys 1-8
// (actions owned by the main window), Ctrl+click adds a class to an explicit
// ambiguous set. Shows the set the brush paints now.
#pragma once

#include <QWidget>
#include <vector>

#include "ctab/autocalibration.h"
#include "ctab/class_set.h"

class QLabel;
class QToolButton;
class QHBoxLayout;

namespace studio {

class BrushState;

class ClassPalette : public QWidget {
  Q_OBJECT
 public:
  ClassPalette(BrushState* brush, QWidget* parent = nullptr);

  void setClasses(const ctab::ClassSet& classes);
  /// Selects class `bit` alone, or toggles it in the set when `addToSet`.
  void choose(int bit, bool addToSet);
  QToolButton* button(int bit) const;
  /// In the calibrate mode, each class's teach quality beside its name, and in its
  /// tooltip what it collides with; empty: none shown.
  void setTeachQualities(const std::vector<ctab::TeachQuality>& qualities);

 private:
  void sync();
  BrushState* brush_;
  ctab::ClassSet classes_;
  QHBoxLayout* buttonsLayout_;
  std::vector<QToolButton*> buttons_;
  std::vector<ctab::TeachQuality> qualities_;
  void labelButtons();
  QLabel* current_;
};

}  // namespace studio
