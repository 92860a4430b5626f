// The document's tables as tabs above the frame (as Tiled's DocumentManager keeps its
// documents' tabs): adding, duplicating, renaming and removing tables, each table
// keeping its own frames (set aside while another is shown, and those of the last
// session opened again), the Table menu's per-table entries, and what the empty
// canvas asks for.
#pragma once

#include <map>

#include <QObject>

#include "document/frame_library.h"

class QMenu;
class QTabBar;
class QWidget;

namespace studio {

class ComparisonPreview;
class EditorActions;
class EditorDocument;
class ImageCanvas;
class Notifier;

class TableSetTabs : public QObject {
  Q_OBJECT
 public:
  TableSetTabs(EditorDocument* document, FrameLibrary* frames, ComparisonPreview* comparison,
               ImageCanvas* canvas, Notifier* notifier, QWidget* parent);

  /// Links the table actions; the per-table menus are filled with the other tables.
  void bindActions(const EditorActions& actions, QMenu* copyFromTable, QMenu* compareWithTable);

  /// The tab bar (hidden for a single unnamed table), for the window to place.
  QTabBar* tabBar() const { return tabs_; }

  /// Remembers the frames open now as the current table's (per file and table name).
  void rememberFrames();

 signals:
  /// Another table is shown, or the set's tables changed.
  void tablesShown();
  /// The user chose a table in Table > Copy Classes From Table / Compare With Table.
  void copyClassesRequested(int table);
  void compareRequested(int table);

 private:
  void rebuildTabs();
  void refreshTabTexts();
  void updateEmptyFrameText();
  /// Shows the current table: its frames come back, the other's are kept aside.
  void showCurrentTable();
  /// Where the settings keep the frames last opened for the current table of the
  /// current file ("" for a table without a file or a name).
  QString framesKey() const;
  /// Opens the frames the current table had last session, when none are open.
  void openRememberedFrames();
  void addTableDialog(bool copyCurrent);
  void renameTableDialog(int index);
  void removeTableDialog(int index);
  void rebuildTableMenus();

  EditorDocument* document_;
  FrameLibrary* frames_;
  ComparisonPreview* comparison_;
  ImageCanvas* canvas_;
  Notifier* notifier_;
  QTabBar* tabs_;
  const EditorActions* actions_ = nullptr;
  QMenu* copyFromTable_ = nullptr;
  QMenu* compareWithTable_ = nullptr;
  /// The frames of the tables not shown, by table id.
  std::map<int, FrameLibrary::Contents> parkedFrames_;
  int shownTableId_ = 0;
};

}  // namespace studio
