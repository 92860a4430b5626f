// The editor's window. It only creates the parts (document, frames, preview, tools,
// views, panels, the actions and the flows), lays out the docks and connects them;
// every computation lives in the core, every flow and piece of the window in a class
// of its own (docs/ARCHITECTURE.md draws who talks to whom).
#pragma once

#include <optional>

#include <QMainWindow>

#include "document/frame_library.h"
#include "flows/document_files.h"

class QDockWidget;
class QLabel;
class QSlider;
class QSpinBox;
class QTabBar;

namespace studio {

class Autosave;
class BrushControls;
class CalibrateTool;
class CalibrationFlow;
class SamplesPanel;
class BrushState;
class ClassPalette;
class ComparisonPreview;
class ConversionFlow;
class FileWatch;
class EditorActions;
class EditorDocument;
class FrameStrip;
class HelpOverlay;
class ImageBrushTool;
class ImageViewArea;
class LivePanel;
class LiveSourceFlow;
class LiveStatus;
class MotionPanel;
class MotionPreview;
class Notifier;
class PixelReadout;
class ProblemsPanel;
class SegmentationPreview;
class SliceOverview;
class SlicePanel;
class StageTimesPanel;
class StatisticsPanel;
class TableOperations;
class TableSetTabs;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // The parts, for the command line, the tests and the benchmarks.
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
  QLabel* hoverLabel() const;
  Autosave* autosave() const { return autosave_; }
  EditorActions* editorActions() const { return actions_; }
  DocumentFiles* files() const { return files_; }
  FileWatch* fileWatch() const { return fileWatch_; }
  ConversionFlow* conversions() const { return conversions_; }
  TableOperations* tableOperations() const { return tableOperations_; }
  CalibrationFlow* calibration() const { return calibration_; }
  CalibrateTool* calibrateTool() const { return calibrateTool_; }
  LiveSourceFlow* live() const { return live_; }
  /// The document's tables, one tab each (hidden for a single unnamed table).
  QTabBar* tableTabs() const;

  // What the command line asks of the window, handed to the flows.
  bool openTable(const QString& path) { return files_->openTable(path); }
  void openFrames(const QStringList& paths) { files_->openFrames(paths); }
  void setFixedRawFormat(std::optional<RawFrameFormat> f) { files_->setFixedRawFormat(f); }
  bool save() { return files_->save(); }
  void offerRecovery() { files_->offerRecovery(); }
  /// Plays a URL, video file or camera, or watches a folder (ctab-studio --source).
  void openSource(const QString& source);
  /// The view a screenshot shows: original, raw, resolved, blobs or split.
  bool setViewByName(const QString& name);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void createDocks();
  void applyDefaultDockSizes();
  void connectParts();
  void updateTitle();
  void restoreSettings();
  void saveSettings() const;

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
  ProblemsPanel* problems_;
  ClassPalette* palette_;
  HelpOverlay* help_;
  PixelReadout* readout_;
  QLabel* modeLabel_;
  QSlider* opacity_;
  QSpinBox* minBlobArea_;
  Notifier* notifier_;
  EditorActions* actions_;
  BrushControls* brushControls_;
  DocumentFiles* files_;
  FileWatch* fileWatch_;
  ConversionFlow* conversions_;
  TableOperations* tableOperations_;
  TableSetTabs* tables_;
  CalibrationFlow* calibration_;
  CalibrateTool* calibrateTool_;
  SamplesPanel* samples_;
  LiveSourceFlow* live_;
  LivePanel* livePanel_;
  LiveStatus* liveStatus_;
  QDockWidget *sliceDock_ = nullptr, *overviewDock_ = nullptr, *statisticsDock_ = nullptr,
              *stageTimesDock_ = nullptr, *motionDock_ = nullptr, *framesDock_ = nullptr,
              *problemsDock_ = nullptr, *samplesDock_ = nullptr, *liveDock_ = nullptr;
  /// Whether the split view was on when the Motion dock's corrected frame turned it on.
  std::optional<bool> splitBeforeCorrected_;
  bool layoutRestored_ = false, defaultDocksApplied_ = false;
};

}  // namespace studio
