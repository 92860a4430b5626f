// The open table: class set, cells, metadata, file path and undo history. Every
// change of the table goes through the undo stack as a TableEditCommand; the stack's
// clean state is the saved state. Views subscribe to the signals and never edit the
// table themselves.
#pragma once

#include <vector>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "ctab/class_copy.h"
#include "ctab/table_document.h"
#include "ctab/table_io.h"

namespace studio {

class EditorDocument : public QObject {
  Q_OBJECT
 public:
  explicit EditorDocument(QObject* parent = nullptr);

  const ctab::TableDocument& content() const { return doc_; }
  const ctab::ColorTable& table() const { return doc_.table; }
  const ctab::ClassSet& classes() const { return doc_.classes; }
  const ctab::Metadata& metadata() const { return doc_.metadata; }
  /// Empty for a document never saved.
  const QString& path() const { return path_; }
  /// "default.ctab", or "Untitled" before the first save.
  QString displayName() const;
  bool isModified() const { return !undo_.isClean(); }
  QUndoStack* undoStack() { return &undo_; }

  /// Starts an empty table with the default classes (no undo history).
  void reset(ctab::TableDocument content = {}, const QString& path = QString());
  /// A document recovered after a crash: as reset(), but unsaved until saved.
  void recover(ctab::TableDocument content, const QString& path);
  /// Opens a table file; on failure the current document stays as it was.
  ctab::Status open(const QString& path, const ctab::LoadOptions& options = {});
  /// Saves to path (atomically) and makes it the document's file.
  ctab::Result<ctab::SaveWarnings> saveAs(const QString& path);
  /// Writes a copy in another format; the document's file and state stay.
  ctab::Result<ctab::SaveWarnings> exportTo(const QString& path) const;
  /// Replaces the cells (and classes) by a file's, as one undoable command.
  ctab::Status importFrom(const QString& path, const ctab::LoadOptions& options = {});

  /// A brush dab on colours of the image (stroke: see TableEditCommand).
  void paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
                    ctab::PaintOp op, ctab::ClassBits classes);
  /// A brush dab on cells of the colour-space slice.
  void paintCells(int stroke, const std::vector<std::uint32_t>& cells, ctab::PaintOp op,
                  ctab::ClassBits classes);
  void setMetadata(const ctab::Metadata& metadata);

  // Whole-table operations, each one undoable command; they return how many cells
  // changed (0: nothing to do, no command).
  int growClass(int bit);    ///< the core's dilation by one cell
  int shrinkClass(int bit);  ///< the core's erosion by one cell
  int clearClass(int bit);   ///< the class removed from every cell
  int clearAll();            ///< every cell none
  /// Classes copied by name from another table (the core's copyClasses).
  ctab::Result<int> copyClassesFrom(const ctab::TableDocument& source, const QString& sourceName,
                                    const std::vector<std::string>& names,
                                    ctab::ClassCopyMode mode);

  // For the commands only: the document's state as redo and undo leave it.
  void applyFromCommand(const ctab::ChangeList& changes, bool forward);
  void setClassesFromCommand(const ctab::ClassSet& classes);
  void setMetadataFromCommand(const ctab::Metadata& metadata);

 signals:
  void tableChanged();
  /// How many cells one edit (or its undo) changed, before tableChanged.
  void cellsChanged(int cells);
  void classesChanged();
  void metadataChanged();
  /// A new, opened or saved-as document: path, history and everything else new.
  void documentReset();
  void pathChanged();
  void modifiedChanged(bool modified);

 private:
  void pushEdit(ctab::ChangeList changes, const QString& text, int stroke);
  ctab::TableDocument doc_;
  QString path_;
  QUndoStack undo_;
};

/// Text for a paint operation as the user sees it in the undo history.
QString paintOpName(ctab::PaintOp op);

}  // namespace studio
