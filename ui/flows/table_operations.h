// The Table menu's whole-table work: grow, shrink and clear the brush's class, clear
// every cell, copy classes from a file or another table of the set, compare with one,
// the class editor, and CDT mode on and off (asking first when converting changes
// cells). Operations on free cells are greyed out, with the reason, in CDT mode.
#pragma once

#include <optional>

#include <QObject>
#include <QPointer>

#include "ctab/table_document.h"

class QMenu;

namespace studio {

class BrushState;
class ClassEditorDialog;
class ComparisonPreview;
class DocumentFiles;
class EditorActions;
class EditorDocument;
class Notifier;

class TableOperations : public QObject {
  Q_OBJECT
 public:
  TableOperations(EditorDocument* document, BrushState* brush, ComparisonPreview* comparison,
                  DocumentFiles* files, Notifier* notifier, QObject* parent = nullptr);

  /// Links the Table menu's actions; `copyFromTable` is the per-table copy menu.
  void bindActions(const EditorActions& actions, QMenu* copyFromTable);

  /// Opens (or raises) the class editor.
  ClassEditorDialog* openClassEditor();
  /// Enters CDT mode (asking first when the conversion changes cells) or leaves it.
  void setCdtMode(bool on);
  void copyClassesFromTable(int index);
  void compareWithTable(int index);
  /// The actions that edit free cells, greyed out with the reason in CDT mode.
  void updateFreeCellActions();

 private:
  /// Runs a whole-table operation on the brush's class and says how many cells changed.
  void runOnBrushClass(const QString& what, int (EditorDocument::*operation)(int));
  struct NamedTable {
    ctab::TableDocument table;
    QString name;  ///< the file's name, for messages and the history
  };
  /// A table file the user chooses, read; nullopt when cancelled or unreadable (said).
  std::optional<NamedTable> askForTable(const QString& title);
  void copyClassesFromFile();
  void copyClassesFrom(const ctab::TableDocument& source, const QString& name);
  void compareWithFile();
  /// The comparison's summary in a box, whichever table it is with.
  void showComparison(const QString& name);

  EditorDocument* document_;
  BrushState* brush_;
  ComparisonPreview* comparison_;
  DocumentFiles* files_;
  Notifier* notifier_;
  const EditorActions* actions_ = nullptr;
  QMenu* copyFromTable_ = nullptr;
  QPointer<ClassEditorDialog> classEditor_;
};

}  // namespace studio
