// The open document: one table, or a .ctab's set of named tables (top and bottom
// camera, per robot) sharing one class set. Each table has its own cells, metadata,
// undo history and, in CDT mode, the Colour Detection Table whose rasterization its
// cells always are; one of them is the current table, which every view shows and
// every edit changes. Every change goes through the current table's undo stack as a
// TableEditCommand; the stacks' clean states are the saved state. A class edit
// changes every table (they share the classes): it is one linked step in each
// table's history, undone and redone in all of them at once. Views subscribe to the
// signals and never edit the table themselves.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <QObject>
#include <QString>
#include <QStringList>
#include <QUndoStack>

#include "ctab/class_copy.h"
#include "ctab/class_edit.h"
#include "ctab/color_detection_table.h"
#include "ctab/file_io.h"
#include "ctab/table_document.h"
#include "ctab/table_io.h"

namespace studio {

struct DocumentStep;

class EditorDocument : public QObject {
  Q_OBJECT
 public:
  explicit EditorDocument(QObject* parent = nullptr);
  ~EditorDocument() override;

  /// The current table as a document (the classes, its cells, its metadata, its clicks).
  const ctab::TableDocument& content() const { return doc_; }
  /// The cells the views show: the current table's, or while a calibration is shown
  /// (setCalibrationPreview) the table it would make; edits and saves go to the
  /// current table's own cells (content().table).
  const ctab::ColorTable& table() const { return preview_ ? *preview_ : doc_.table; }
  const ctab::ClassSet& classes() const { return doc_.classes; }
  const ctab::Metadata& metadata() const { return doc_.metadata; }
  /// Empty for a document never saved.
  const QString& path() const { return path_; }
  /// "default.ctab", or "Untitled" before the first save.
  QString displayName() const;
  /// Unsaved work in any table, or tables added, renamed or removed since the save.
  bool isModified() const { return modified_; }
  /// The current table's history (each table has its own).
  QUndoStack* undoStack() { return table_().undo.get(); }

  // Undo and redo of the current table. A linked step (a class edit, which changes
  // every table) is undone only while it is the last step of every table, and then
  // in all of them; otherwise the blocker says which table has later edits.
  bool canUndo() const;
  bool canRedo() const;
  QString undoText() const;
  QString redoText() const;
  /// Why the next undo (redo) cannot be done now, "" when it can (or there is none).
  QString undoBlocker() const;
  QString redoBlocker() const;
  void undo();
  void redo();

  /// Starts a document of one table (empty, with the default classes, unless given).
  void reset(ctab::TableDocument content = {}, const QString& path = QString());
  /// Starts a document of a set's tables, the first current.
  void resetSet(ctab::TableSet set, const QString& path);
  /// A document recovered after a crash: as resetSet(), but unsaved until saved.
  void recover(ctab::TableSet set, const QString& path);
  /// Opens a table file; on failure the current document stays as it was. A .ctab
  /// (every table of it) or a .cdt becomes the document's file (a .cdt opens in CDT
  /// mode); other formats are imported copies without a file.
  ctab::Status open(const QString& path, const ctab::LoadOptions& options = {});
  /// Saves every table to path (atomically) and makes it the document's file. A .cdt
  /// keeps the rectangles of a single table and needs CDT mode (a free table would
  /// lose cells: export it instead).
  ctab::Result<ctab::SaveWarnings> saveAs(const QString& path);
  /// Whether another program (another editor) wrote the document's file since this
  /// document last opened or saved it. A file deleted since is not "changed": saving
  /// over it loses nobody's work.
  bool changedOnDisk() const;
  /// Writes a copy of the current table in another format; the document's file and
  /// state stay.
  ctab::Result<ctab::SaveWarnings> exportTo(const QString& path) const;
  /// The bytes exportTo() would write and its report, unwritten (to show first).
  ctab::Result<ctab::EncodedTable> encodeExport(const QString& path,
                                                const ctab::SaveOptions& options) const;
  /// Replaces the current table's cells (and, for a single table, the classes) by a
  /// file's, as one undoable command.
  ctab::Status importFrom(const QString& path, const ctab::LoadOptions& options = {});
  /// The same with a table already read (after the user saw its report). In a set the
  /// classes stay the set's: the file's are matched by name or by `mapping` (pairs of
  /// the file's class and the set's; the file's classes it drops are left out), and
  /// one the set lacks otherwise is refused by name.
  ctab::Status importDocument(const ctab::TableDocument& doc, const QString& fileName,
                              const ctab::ForeignClassMap& mapping = {});

  // The tables. A document of one table may leave it unnamed; a set's are named.
  int tableCount() const { return static_cast<int>(tables_.size()); }
  int currentTable() const { return current_; }
  /// "" for a document's one unnamed table.
  QString tableName(int index) const;
  QStringList tableNames() const;
  /// Whether table `index` has edits since the last save (its own history's state).
  bool isTableModified(int index) const;
  /// An identity that stays while tables are added, renamed and removed (for what the
  /// window keeps per table, as its frames).
  int tableId(int index) const;
  void setCurrentTable(int index);
  /// Table `index` as a document: the shared classes, its cells and metadata.
  ctab::TableDocument tableContent(int index) const;
  /// Every table as the .ctab set Save writes.
  ctab::TableSet contentSet() const;
  /// Adds a table after the others (empty, or a copy of the current one's cells and
  /// metadata) and makes it current. An unnamed single table is named "table1" first.
  ctab::Status addTable(const QString& name, bool copyCurrent);
  ctab::Status renameTable(int index, const QString& name);
  /// Whether `name` can name a table beside all but table `except` (-1: all).
  ctab::Status checkTableName(const QString& name, int except) const;
  /// Removes a table and its history (the last one stays).
  ctab::Status removeTable(int index);

  /// A brush dab on colours of the image (stroke: see TableEditCommand).
  /// @return the cells it changed (0: they already held what the brush paints)
  int paintColours(int stroke, const std::vector<ctab::Ycbcr>& colours, int radius,
                   ctab::PaintOp op, ctab::ClassBits classes);
  /// A brush dab on cells of the colour-space slice.
  /// @return the cells it changed (0: they already held what the brush paints)
  int paintCells(int stroke, const std::vector<std::uint32_t>& cells, ctab::PaintOp op,
                 ctab::ClassBits classes);
  void setMetadata(const ctab::Metadata& metadata);

  // The calibrate mode's clicks on the current table's frames (part of the document,
  // saved with it): adding and removing one is an undoable step.
  const std::vector<ctab::CalibrationClick>& clicks() const { return doc_.clicks; }
  void addClick(ctab::CalibrationClick click);
  void removeClick(std::size_t index);
  /// Shows `preview` instead of the table's cells (nullopt: the cells again); no step.
  void setCalibrationPreview(std::optional<ctab::ColorTable> preview);
  bool hasCalibrationPreview() const { return preview_.has_value(); }
  /// The current table's cells become `cells`, one undoable step named `text` (a
  /// calibration accepted, a table learned); returns how many cells changed.
  int replaceCells(const ctab::ColorTable& cells, const QString& text);

  // Whole-table operations, each one undoable command; they return how many cells
  // changed (0: nothing to do, no command). In CDT mode clearing removes rectangles;
  // growing, shrinking and copying work on free cells only and do nothing.
  int growClass(int bit);    ///< the core's dilation by one cell
  int shrinkClass(int bit);  ///< the core's erosion by one cell
  int clearClass(int bit);   ///< the class removed from every cell
  int clearAll();            ///< every cell none
  /// Classes copied by name from another table (the core's copyClasses): a file's, or
  /// another table of this document's.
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
  /// What entering CDT mode makes of the free cells: the step, with the cells it
  /// changes (fromTable only ever covers more), to show before it is taken.
  struct CdtConversion {
    ctab::ColorDetectionTable cdt;
    ctab::ChangeList changes;
  };
  CdtConversion cdtConversion() const;
  /// Switches to CDT mode (one undoable command); returns the cells it changed.
  int enterCdtMode(CdtConversion conversion);
  int enterCdtMode() { return enterCdtMode(cdtConversion()); }
  /// Back to free painting; the rasterized cells stay as they are.
  void leaveCdtMode();
  /// One class's rectangle at a CDT level (a drag of an edge: stroke as for painting).
  void setCdtRect(int stroke, int classIndex, int level, std::optional<ctab::CdtRect> rect);

  // For the commands only: a table's state as redo and undo leave it (tableId as
  // tableId() gives it).
  void applyFromCommand(int tableId, const DocumentStep& step, bool forward);
  void setMetadataFromCommand(int tableId, const ctab::Metadata& metadata);
  void setClicksFromCommand(int tableId, const std::vector<ctab::CalibrationClick>& clicks);

 signals:
  void tableChanged();
  /// How many cells one edit (or its undo) changed, before tableChanged.
  void cellsChanged(int cells);
  void classesChanged();
  /// A class edit (or its undo) moved classes between bits: where each comes from.
  void classesRemapped(const ctab::ClassMapping& mapping);
  void cdtModeChanged(bool cdtMode);
  void metadataChanged();
  /// The current table's clicks changed (or another table with its own is current).
  void clicksChanged();
  /// A new, opened or saved-as document: path, history and everything else new.
  void documentReset();
  /// Tables added, renamed or removed.
  void tablesChanged();
  /// Another table is current: its cells, metadata, mode and history are shown.
  void currentTableChanged(int index);
  /// What undo and redo would do (or why not) may have changed.
  void undoStateChanged();
  void pathChanged();
  void modifiedChanged(bool modified);

 private:
  struct Table {
    int id = 0;
    std::string name;
    // The current table's cells, metadata and CDT live in doc_ and cdt_; these hold
    // the others'.
    ctab::ColorTable cells;
    ctab::Metadata metadata;
    std::vector<ctab::CalibrationClick> clicks;
    std::optional<ctab::ColorDetectionTable> cdt;
    std::unique_ptr<QUndoStack> undo;
  };
  Table& table_() { return tables_[static_cast<std::size_t>(current_)]; }
  const Table& table_() const { return tables_[static_cast<std::size_t>(current_)]; }
  Table* tableWithId(int id);
  Table makeTable(std::string name);
  void push(QUndoCommand* command) { table_().undo->push(command); }
  void updateModified();
  void markStructureChanged();
  // The tables that a linked step at the current table's undo (redo) end needs at
  // theirs, and the first that has another step there.
  QString linkBlocker(bool undoing) const;
  void pushEdit(ctab::ChangeList changes, const QString& text, int stroke);
  void pushClassEdit(ctab::Result<ctab::ClassMapping> mapping, const QString& text);
  /// The step from the current CDT to `next`; returns the cells its rasterization
  /// changes (0: no step).
  int pushCdtEdit(ctab::ColorDetectionTable next, const QString& text, int stroke);
  QString className(int bit) const;
  ctab::TableDocument doc_;
  std::optional<ctab::ColorDetectionTable> cdt_;
  std::optional<ctab::ColorTable> preview_;
  QString path_;
  /// The file as this document last read or wrote it (changedOnDisk).
  ctab::FileStamp diskStamp_;
  /// The set's own metadata (what its tables share); each table's overlays it.
  ctab::Metadata setMetadata_;
  std::vector<Table> tables_;
  int current_ = 0;
  int nextTableId_ = 1;
  int nextLink_ = 1;
  bool structureChanged_ = false;
  bool modified_ = false;
};

/// Text for a paint operation as the user sees it in the undo history.
QString paintOpName(ctab::PaintOp op);

}  // namespace studio
