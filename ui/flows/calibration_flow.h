// The calibrate mode (issue 22): a first table from clicks. Each click (or short drag)
// on a frame adds the pixels the brush's dab takes there as samples of the brush's
// class (Shift: of none, colours to stay unclassified); the core builds the table from
// every click on every frame of the current table, shown live in every view in place
// of the table's cells. Accept makes it the table, or merges it in (cells the clicks
// leave empty keep the table's), as one undoable step; leaving the mode without
// accepting changes no cell. The clicks are part of the document.
#pragma once

#include <optional>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>

#include "ctab/autocalibration.h"
#include "ctab/click_samples.h"
#include "ctab/color_table.h"

namespace studio {

class BrushState;
class EditorActions;
class EditorDocument;
class FrameLibrary;
class Notifier;

class CalibrationFlow : public QObject {
  Q_OBJECT
 public:
  CalibrationFlow(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                  Notifier* notifier, QObject* parent = nullptr);

  /// Links the calibrate actions (the mode, accept, merge).
  void bindActions(const EditorActions& actions);

  bool active() const { return active_; }
  /// Enters or leaves the mode; leaving without accepting changes nothing.
  void setActive(bool on);
  bool merging() const { return merge_; }
  void setMerging(bool merge);
  /// The table the clicks make (merged into the table's cells when merging).
  const ctab::ColorTable& candidate() const { return candidate_; }
  const std::vector<ctab::TeachQuality>& qualities() const { return qualities_; }
  const ctab::AutocalOptions& options() const { return options_; }

  /// A click at image position `pos` of the current frame, of the brush's class or
  /// of none; a drag from `from` to `to` takes the dabs along it as one click.
  void addClick(QPointF from, QPointF to, bool none);
  /// Removes the current frame's click nearest `pos` within `reach` image pixels;
  /// false when none is that near.
  bool removeClickNear(QPointF pos, double reach);
  /// What a click of these pixels of the current frame would change (nothing when
  /// the mode is off or no class is chosen).
  ctab::ClickEffect effectOf(const ctab::PixelMask& pixels, bool none) const;
  /// The class a click teaches now: the brush's (its first member), or none.
  QString taughtName(bool none) const;
  /// Makes the candidate the table (one undoable step); the mode stays on.
  void accept();
  /// Asks for the open frames' truth and offers the table learned from it, with its
  /// scores; taking it is one undoable step.
  void learnFromLabelledFrames();

 signals:
  void activeChanged(bool active);
  /// The candidate and the teach qualities were built again.
  void rebuilt();
  /// One line per frame that has clicks but is not open (while some frames are): the
  /// clicks are kept, and count, but their markers cannot be shown.
  void missingFramesChanged(const QStringList& lines);

 private:
  void rebuild();
  void reportMissingFrames();
  /// The bit a click teaches (kNoClass for none); nullopt when no class is chosen.
  std::optional<int> taughtBit(bool none) const;
  std::vector<ctab::ColourSample> samplesOf(const ctab::PixelMask& pixels, int bit) const;
  /// The effect of these samples on the current frame (one must be shown).
  ctab::ClickEffect effectOfSamples(const std::vector<ctab::ColourSample>& samples) const;

  EditorDocument* document_;
  FrameLibrary* frames_;
  BrushState* brush_;
  Notifier* notifier_;
  const EditorActions* actions_ = nullptr;
  ctab::AutocalOptions options_;
  bool active_ = false, merge_ = false, rebuilding_ = false;
  ctab::Autocalibration calibration_;  // the clicks' table, its distances kept
  ctab::ColorTable candidate_;         // what is shown: the calibration, merged when merging
  std::vector<ctab::TeachQuality> qualities_;
};

}  // namespace studio
