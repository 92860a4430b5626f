// The editor's window. It only wires the document, the frames, the preview, the tools,
// the views and the panels together, and owns the actions; every computation lives in
// the core, every piece of the window in its own class.
#pragma once

#include <map>
#include <optional>

#include <QMainWindow>
#include <QPointer>

#include "ctab/class_edit.h"
#include "ctab/table_io.h"

#include "dialogs/conversion_dialog.h"
#include "document/frame_library.h"
#include "views/image_view_area.h"

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QListWidget;
class QMenu;
class QSlider;
class QSpinBox;
class QTabBar;

namespace studio {

class Autosave;
class BrushControls;
class BrushState;
class ClassEditorDialog;
class ComparisonPreview;
class ClassPalette;
class EditorDocument;
class FrameStrip;
class HelpOverlay;
class ImageBrushTool;
class MotionPanel;
class MotionPreview;
class SegmentationPreview;
class SliceOverview;
class SlicePanel;
class StageTimesPanel;
class StatisticsPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  EditorDocument* document() const { return document_; }
  FrameLibrary* frames() const { return frames_; }
  SegmentationPreview* preview() const { return preview_; }
  MotionPreview* motion() const { return motion_; }
  ComparisonPreview* comparison() const { return comparison_; }
  BrushState* brush() const { return brush_; }
  ImageBrushTool* imageTool() const { return imageTool_; }
  ImageViewArea* imageArea() const { return imageArea_; }
  SlicePanel* slicePanel() const { return slicePanel_; }
  SliceOverview* overview() const { return overview_; }
  HelpOverlay* helpOverlay() const { return help_; }
  QLabel* hoverLabel() const { return hoverLabel_; }
  /// The document's tables, one tab each (hidden for a single unnamed table).
  QTabBar* tableTabs() const { return tableTabs_; }

  /// Opens a table as the document; shows the error and keeps the document on failure.
  bool openTable(const QString& path);
  /// Opens frames and folders; unreadable files go to the problems panel.
  void openFrames(const QStringList& paths);
  /// Raw frames of every folder in this layout, without asking (the command line's --raw).
  void setFixedRawFormat(std::optional<RawFrameFormat> format) { fixedRawFormat_ = format; }
  /// The view a screenshot shows: original, raw, resolved, blobs or split.
  bool setViewByName(const QString& name);
  bool save();
  bool saveAs();
  /// Offers back the work of an editor that crashed: each recovery file newer than
  /// its document (recover, discard or later); a damaged one is reported and kept.
  void offerRecovery();
  Autosave* autosave() const { return autosave_; }
  /// Asks to save, discard or cancel when there is unsaved work; true to go on.
  bool maybeSave();
  /// Opens (or raises) the class editor.
  ClassEditorDialog* openClassEditor();
  /// Enters CDT mode (asking first when the conversion changes cells) or leaves it.
  void setCdtMode(bool on);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  // main_window_actions.cpp
  void createActions();
  void createMenusAndToolbars();
  QAction* makeAction(const QString& text, const QList<QKeySequence>& keys, const QString& tip);
  // main_window_files.cpp
  void newTable();
  void openTableDialog();
  void openFramesDialog();
  void openFolderDialog();
  void importTable();
  void exportTable();
  // Reads another format into the document, after the user accepted its report.
  void importTableFile(const QString& path, const std::string& format);
  // The policies the user chooses for a lossy conversion, seeing the cells each
  // decides (the defaults at once when none did); nullopt when cancelled.
  // A failed first try is asked about only for an export with classes to map
  // (exportSpec); otherwise its error is shown.
  std::optional<ConversionPolicies> chooseConversion(
      const QString& title, const QString& path, const ctab::Result<ctab::ConversionReport>& first,
      const ctab::ForeignSpec* exportSpec, const ConversionDialog::Rerun& rerun);
  void editMetadata();
  void copyClassesDialog();
  void compareDialog();
  // main_window_tables.cpp
  void createTableTabs();
  void rebuildTableTabs();
  void refreshTableTabTexts();
  void updateEmptyFrameText();
  /// Shows the current table: its frames come back, the other's are kept aside.
  void showCurrentTable();
  /// Where the settings keep the frames last opened for the current table of the
  /// current file ("" for a table without a file or a name).
  QString tableFramesKey() const;
  void rememberTableFrames();
  /// Opens the frames the current table had last session, when none are open.
  void openRememberedFrames();
  void addTableDialog(bool copyCurrent);
  void renameTableDialog(int index);
  void removeTableDialog(int index);
  void rebuildTableMenus();
  void copyClassesFromTable(int index);
  void compareWithTable(int index);
  /// The comparison's summary in a box, whichever table it is with.
  void showComparison(const QString& name);
  void copyClassesFrom(const ctab::TableDocument& source, const QString& name);
  void updateUndoActions();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  std::optional<RawFrameFormat> askRawFormat(const QString& folder, const QString& sample);
  void showError(const QString& message);
  /// Where file dialogs start: the current document's folder ("" without a file).
  QString startFolder() const;
  // main_window_table.cpp
  /// Runs a whole-table operation on the brush's class and says how many cells changed.
  void runTableOperation(const QString& what, int (EditorDocument::*operation)(int));
  void classesChanged();
  void followClassEdit(const ctab::ClassMapping& mapping);
  void cdtModeChanged(bool cdtMode);
  /// The actions that edit free cells, greyed out with the reason in CDT mode.
  void updateFreeCellActions();
  // main_window.cpp
  void createDocks();
  void applyDefaultDockSizes();
  void updateTitle();
  void showHover(QPoint pixel);
  void refreshHover();
  void showSliceHover(int level, int cb, int cr);
  void frameChanged();
  void pickColour(ctab::Ycbcr colour, ctab::ClassBits classes);
  void syncBrushControls();
  void restoreSettings();
  void saveSettings() const;
  void refreshProblems();

  EditorDocument* document_;
  Autosave* autosave_;
  FrameLibrary* frames_;
  SegmentationPreview* preview_;
  BrushState* brush_;
  ImageBrushTool* imageTool_;
  ImageViewArea* imageArea_;
  SlicePanel* slicePanel_;
  SliceOverview* overview_;
  StatisticsPanel* statistics_;
  StageTimesPanel* stageTimes_;
  MotionPreview* motion_;
  ComparisonPreview* comparison_;
  MotionPanel* motionPanel_;
  FrameStrip* strip_;
  QListWidget* problems_;
  ClassPalette* palette_;
  HelpOverlay* help_;
  QLabel* hoverLabel_;
  QTabBar* tableTabs_ = nullptr;
  /// The frames of the tables not shown, by table id.
  std::map<int, FrameLibrary::Contents> parkedFrames_;
  int shownTableId_ = 0;
  QMenu* copyFromTableMenu_ = nullptr;
  QMenu* compareWithTableMenu_ = nullptr;
  BrushControls* brushControls_ = nullptr;
  QSlider* opacity_;
  QSpinBox* minBlobArea_;
  QDockWidget* sliceDock_ = nullptr;
  QDockWidget* overviewDock_ = nullptr;
  QDockWidget* statisticsDock_ = nullptr;
  QDockWidget* stageTimesDock_ = nullptr;
  QDockWidget* motionDock_ = nullptr;
  QDockWidget* framesDock_ = nullptr;
  QDockWidget* problemsDock_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QLabel* modeLabel_ = nullptr;
  QPointer<ClassEditorDialog> classEditor_;
  std::optional<RawFrameFormat> fixedRawFormat_;
  /// Whether the split view was on when the Motion dock's corrected frame turned it on.
  std::optional<bool> splitBeforeCorrected_;
  /// What the status bar's readout explains: an image pixel or a slice cell.
  std::optional<QPoint> hoveredPixel_;
  struct HoveredCell {
    int level, cb, cr;
  };
  std::optional<HoveredCell> hoveredCell_;
  bool layoutRestored_ = false, defaultDocksApplied_ = false;

  struct Actions {
    QAction *newTable, *open, *save, *saveAs, *importTable, *exportTable, *metadata, *quit;
    QAction *addTable, *duplicateTable, *renameTable, *removeTable, *nextTable, *previousTable;
    QAction *openFrames, *openFolder, *nextFrame, *previousFrame;
    QAction *undo, *redo;
    QAction *growClass, *shrinkClass, *clearClass, *clearAll, *copyClasses, *compare, *endCompare;
    QAction *editClasses, *cdtMode;
    QAction *modeAdd, *modeReplace, *modeRemove, *modeErase;
    QAction *imageSmaller, *imageLarger, *colourSmaller, *colourLarger;
    QAction *connectedDab, *toleranceSmaller, *toleranceLarger;
    QAction *viewOriginal, *viewRaw, *viewResolved, *viewBlobs, *viewSplit;
    QAction *fit, *actualSize, *zoomIn, *zoomOut;
    QAction* help;
    QList<QAction*> classes;
    QActionGroup *modes, *overlays;
  } a_{};
};

}  // namespace studio
