// The open table: class set, cells, metadata, file path and undo history, and in
// CDT mode the Colour Detection Table whose rasterization the cells always are. Every
// change goes through the undo stack as a TableEditCommand; the stack's clean state
// is the saved state. Views subscribe to the signals and never edit the table
// themselves.
#pragma once

#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "ctab/class_copy.h"
#include "ctab/class_edit.h"
#include "ctab/color_detection_table.h"
#include "ctab/table_document.h"
#include "ctab/table_io.h"

namespace studio {

struct DocumentStep;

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
  /// Opens a table file; on failure the current document stays as it was. A .ctab or
  /// a .cdt becomes the document's file (a .cdt opens in CDT mode); other formats are
  /// imported copies without a file.
  ctab::Status open(const QString& path, const ctab::LoadOptions& options = {});
  /// Saves to path (atomically) and makes it the document's file. A .cdt keeps the
  /// rectangles and needs CDT mode (a free table would lose cells: export it instead).
  ctab::Result<ctab::SaveWarnings> saveAs(const QString& path);
  /// Writes a copy in another format; the document's file and state stay.
  ctab::Result<ctab::SaveWarnings> exportTo(const QString& path) const;
  /// The bytes exportTo() would write and its report, unwritten (to show first).
  ctab::Result<ctab::EncodedTable> encodeExport(const QString& path,
                                                const ctab::SaveOptions& options) const;
  /// How many tables the .ctab at path holds (0: none there, or not a .ctab).
  static std::size_t tablesIn(const QString& path);
  /// Replaces the cells (and classes) by a file's, as one undoable command.
  ctab::Status importFrom(const QString& path, const ctab::LoadOptions& options = {});
  /// The same with a table already read (after the user saw its report).
  void importDocument(const ctab::TableDocument& doc, const QString& fileName);

  /// A brush dab on colours of the image (stroke: see TableEditCommand).
  void paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
                    ctab::PaintOp op, ctab::ClassBits classes);
  /// A brush dab on cells of the colour-space slice.
  void paintCells(int stroke, const std::vector<std::uint32_t>& cells, ctab::PaintOp op,
                  ctab::ClassBits classes);
  void setMetadata(const ctab::Metadata& metadata);

  // Whole-table operations, each one undoable command; they return how many cells
  // changed (0: nothing to do, no command). In CDT mode clearing removes rectangles;
  // growing, shrinking and copying work on free cells only and do nothing.
  int growClass(int bit);    ///< the core's dilation by one cell
  int shrinkClass(int bit);  ///< the core's erosion by one cell
  int clearClass(int bit);   ///< the class removed from every cell
  int clearAll();            ///< every cell none
  /// Classes copied by name from another table (the core's copyClasses).
  ctab::Result<int> copyClassesFrom(const ctab::TableDocument& source, const QString& sourceName,
                                    const std::vector<std::string>& names,
                                    ctab::ClassCopyMode mode);

  // Classes, each edit one undoable command; a refused edit (a bad name, a ninth
  // class) changes nothing and says why.
  ctab::Status renameClass(int bit, const QString& name);
  ctab::Status recolourClass(int bit, ctab::Rgb colour);
  /// Appends an empty class, in the colour fromNames() gives the name.
  ctab::Status addClass(const QString& name);
  /// Clears the class's bit everywhere and moves the classes above it down.
  ctab::Status removeClass(int bit);
  /// Moves class `from` to position `to`, the others keep their order.
  ctab::Status moveClass(int from, int to);
  /// Cells holding the class (alone or in an ambiguous set).
  int cellsWithClass(int bit) const;

  // Colour Detection Table mode: the cells are the rasterization of rectangles;
  // painting grows them, erasing cuts them by the least area (the core's rules).
  bool isCdtMode() const { return cdt_.has_value(); }
  /// Null outside CDT mode.
  const ctab::ColorDetectionTable* cdt() const { return cdt_ ? &*cdt_ : nullptr; }
  /// The cells that entering CDT mode would change (fromTable only ever covers more).
  int cdtConversionChanges() const;
  /// Switches to CDT mode (one undoable command); returns the cells it changed.
  int enterCdtMode();
  /// Back to free painting; the rasterized cells stay as they are.
  void leaveCdtMode();
  /// One class's rectangle at a CDT level (a drag of an edge: stroke as for painting).
  void setCdtRect(int stroke, int classIndex, int level, std::optional<ctab::CdtRect> rect);

  // For the commands only: the document's state as redo and undo leave it.
  void applyFromCommand(const DocumentStep& step, bool forward);
  void setMetadataFromCommand(const ctab::Metadata& metadata);

 signals:
  void tableChanged();
  /// How many cells one edit (or its undo) changed, before tableChanged.
  void cellsChanged(int cells);
  void classesChanged();
  /// A class edit (or its undo) moved classes between bits: where each comes from.
  void classesRemapped(const ctab::ClassMapping& mapping);
  void cdtModeChanged(bool cdtMode);
  void metadataChanged();
  /// A new, opened or saved-as document: path, history and everything else new.
  void documentReset();
  void pathChanged();
  void modifiedChanged(bool modified);

 private:
  void pushEdit(ctab::ChangeList changes, const QString& text, int stroke);
  void pushClassEdit(ctab::Result<ctab::ClassMapping> mapping, const QString& text);
  /// The step from the current CDT to `next`; returns the cells its rasterization
  /// changes (0: no step).
  int pushCdtEdit(ctab::ColorDetectionTable next, const QString& text, int stroke);
  QString className(int bit) const;
  ctab::TableDocument doc_;
  std::optional<ctab::ColorDetectionTable> cdt_;
  QString path_;
  QUndoStack undo_;
};

/// Text for a paint operation as the user sees it in the undo history.
QString paintOpName(ctab::PaintOp op);

}  // namespace studio
