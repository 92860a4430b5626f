// One undoable change of a document, as a DocumentStep: the cells it changed (the
// core's ChangeList), and where the edit needs them the class set and the Colour
// Detection Table before and after. The dabs of one brush stroke (or one drag of a
// rectangle's edge) share a stroke number and merge into one command, so one stroke
// is one undo. A command belongs to one table of the document; a class edit, which
// changes every table, is one command per table sharing a link number.
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include <QUndoCommand>

#include "ctab/class_edit.h"
#include "ctab/color_detection_table.h"
#include "ctab/color_table.h"
#include "ctab/table_document.h"

namespace studio {

class EditorDocument;

/// How a step changes the Colour Detection Table (or the mode): the CDT before and
/// after; nullopt on a side means free painting (no CDT).
struct CdtChange {
  std::optional<ctab::ColorDetectionTable> before, after;
};

struct DocumentStep {
  using OptionalCdt = std::optional<ctab::ColorDetectionTable>;
  ctab::ChangeList changes;
  /// The class set before and after (imports and class edits).
  std::optional<std::pair<ctab::ClassSet, ctab::ClassSet>> classes;
  /// For a class edit: where each new class comes from, so that the brush can follow.
  std::optional<ctab::ClassMapping> mapping;
  /// Null for a step that leaves the CDT alone, as most do: a CDT takes 1.3 KB, and
  /// the history holds thousands of steps of a few changed cells each.
  std::unique_ptr<CdtChange> cdt;

  void setCdtChange(OptionalCdt before, OptionalCdt after) {
    cdt = std::make_unique<CdtChange>(CdtChange{std::move(before), std::move(after)});
  }
};

class TableEditCommand : public QUndoCommand {
 public:
  /// @param stroke 0 for a command of its own; equal non-zero strokes merge.
  /// @param link 0, or the number the commands of one edit of every table share.
  TableEditCommand(EditorDocument* document, int tableId, DocumentStep step, const QString& text,
                   int stroke = 0, int link = 0);

  void redo() override;
  void undo() override;
  int id() const override { return stroke_ ? kStrokeId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

  const DocumentStep& step() const { return step_; }
  int link() const { return link_; }

 private:
  static constexpr int kStrokeId = 0x57e0;
  EditorDocument* document_;
  int tableId_;
  DocumentStep step_;
  int stroke_;
  int link_;
};

/// The link number of a command of a document's stack (0: none, or not ours).
int linkOf(const QUndoCommand* command);

/// Metadata edits are undoable too, so that the saved state follows the undo stack.
class MetadataCommand : public QUndoCommand {
 public:
  MetadataCommand(EditorDocument* document, int tableId, ctab::Metadata before,
                  ctab::Metadata after);
  void redo() override;
  void undo() override;

 private:
  EditorDocument* document_;
  int tableId_;
  ctab::Metadata before_, after_;
};

/// The calibrate mode's clicks of one table before and after adding or removing one.
class ClicksCommand : public QUndoCommand {
 public:
  ClicksCommand(EditorDocument* document, int tableId, std::vector<ctab::CalibrationClick> before,
                std::vector<ctab::CalibrationClick> after, const QString& text);
  void redo() override;
  void undo() override;

 private:
  EditorDocument* document_;
  int tableId_;
  std::vector<ctab::CalibrationClick> before_, after_;
};

/// Joins two sorted change lists of successive edits into the one edit they make
/// together: each cell's first `before` and last `after`; cells back where they
/// started drop out.
ctab::ChangeList composeChanges(const ctab::ChangeList& first, const ctab::ChangeList& second);

}  // namespace studio
