// Every action of the editor, as Tiled's ActionManager holds them: created once with
// its text, its one key sequence per key press, its tooltip (which names the key) and
// status tip, added to the window so that its shortcut works wherever the focus is.
// Menus, toolbars, the F1 list and the flows find them here; the bind* functions link
// the actions that only set a state (brush, views, history) to that state.
#pragma once

#include <QKeySequence>
#include <QList>
#include <QObject>

#include "ctab/class_set.h"

class QAction;
class QActionGroup;
class QWidget;

namespace studio {

class BrushState;
class ClassPalette;
class EditorDocument;
class ImageViewArea;
class Notifier;

class EditorActions : public QObject {
  Q_OBJECT
 public:
  /// The actions are children of `window` and added to it.
  explicit EditorActions(QWidget* window);

  // File
  QAction *newTable, *open, *save, *saveAs, *importTable, *exportTable, *metadata, *quit;
  QAction *openFrames, *openFolder, *nextFrame, *previousFrame;
  // Edit
  QAction *undo, *redo;
  // Table
  QAction *addTable, *duplicateTable, *renameTable, *removeTable, *nextTable, *previousTable;
  QAction *growClass, *shrinkClass, *clearClass, *clearAll, *copyClasses, *compare, *endCompare;
  QAction *editClasses, *cdtMode;
  // Calibrate: a first table from clicks, and a table learned from labelled frames
  QAction *calibrateMode, *acceptCalibration, *leaveCalibration, *mergeCalibration, *learnFromFrames;
  // Live: a video, stream, camera or watched folder
  QAction *openSource, *reconnectSource, *stopSource, *loopVideo;
  QAction *freezeLive, *stepBack, *stepForward, *keepFrame, *recordLive, *chooseKeepFolder;
  // Brush
  QAction *modeAdd, *modeReplace, *modeRemove, *modeErase;
  QAction *imageSmaller, *imageLarger, *colourSmaller, *colourLarger;
  QAction *connectedDab, *toleranceSmaller, *toleranceLarger;
  QList<QAction*> classes;  ///< keys 1-8
  QActionGroup *modes, *overlays;
  // View
  QAction *viewOriginal, *viewRaw, *viewResolved, *viewBlobs, *viewSplit;
  QAction *fit, *actualSize, *zoomIn, *zoomOut;
  QAction* help;

  /// The brush's actions set the brush; the checked mode follows it.
  void bindBrush(BrushState* brush, ClassPalette* palette);
  /// The view actions drive the image area (overlay, blobs, split, zoom).
  void bindViews(ImageViewArea* area);
  /// Undo and redo step the document's current table; a blocked step says why.
  void bindHistory(EditorDocument* document, Notifier* notifier);
  /// Keys 1-8 name the classes they paint with, and only the classes there are.
  void showClasses(const ctab::ClassSet& classes);
  /// The view a screenshot shows: original, raw, resolved, blobs or split.
  bool setViewByName(const QString& name);

 private:
  QAction* make(const QString& text, const QList<QKeySequence>& keys, const QString& tip);
  void showHistory(EditorDocument* document);

  QWidget* window_;
};

}  // namespace studio
