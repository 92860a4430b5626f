// One undoable change of a document: the cells it changed (the core's ChangeList),
// and for an import also the class set before and after. The dabs of one brush
// stroke share a stroke number and merge into one command, so one stroke is one undo.
#pragma once

#include <QUndoCommand>
#include <optional>

#include "ctab/color_table.h"
#include "ctab/table_document.h"

namespace studio {

class EditorDocument;

class TableEditCommand : public QUndoCommand {
 public:
  /// @param stroke 0 for a command of its own; equal non-zero strokes merge.
  TableEditCommand(EditorDocument* document, ctab::ChangeList changes, const QString& text,
                   int stroke = 0);

  /// Also swaps the class set (imports that bring their own classes).
  void setClassChange(ctab::ClassSet before, ctab::ClassSet after);

  void redo() override;
  void undo() override;
  int id() const override { return stroke_ ? kStrokeId : -1; }
  bool mergeWith(const QUndoCommand* other) override;

  const ctab::ChangeList& changes() const { return changes_; }

 private:
  static constexpr int kStrokeId = 0x57e0;
  EditorDocument* document_;
  ctab::ChangeList changes_;
  int stroke_;
  std::optional<std::pair<ctab::ClassSet, ctab::ClassSet>> classes_;
};

/// Metadata edits are undoable too, so that the saved state follows the undo stack.
class MetadataCommand : public QUndoCommand {
 public:
  MetadataCommand(EditorDocument* document, ctab::Metadata before, ctab::Metadata after);
  void redo() override;
  void undo() override;

 private:
  EditorDocument* document_;
  ctab::Metadata before_, after_;
};

/// Joins two sorted change lists of successive edits into the one edit they make
/// together: each cell's first `before` and last `after`; cells back where they
/// started drop out.
ctab::ChangeList composeChanges(const ctab::ChangeList& first, const ctab::ChangeList& second);

}  // namespace studio
