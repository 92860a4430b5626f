#include "actions/editor_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QWidget>

#include "document/editor_document.h"
#include "flows/notifier.h"
#include "panels/class_palette.h"
#include "tools/brush_state.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"
#include "views/view_transform.h"

namespace studio {

QAction* EditorActions::make(const QString& text, const QList<QKeySequence>& keys,
                             const QString& tip) {
  auto* action = new QAction(text, window_);
  action->setShortcuts(keys);
  QString plain = QString(text).remove('&');
  if (!keys.isEmpty()) plain += "  (" + keys.first().toString(QKeySequence::NativeText) + ")";
  action->setToolTip(tip.isEmpty() ? plain : plain + "\n" + tip);
  action->setStatusTip(tip);
  window_->addAction(action);  // window-wide: shortcuts work wherever the focus is
  return action;
}

EditorActions::EditorActions(QWidget* window) : QObject(window), window_(window) {
  using K = QKeySequence;
  newTable = make(tr("&New"), {K::New},
                  tr("A new document: one empty table with the default classes (Add Table adds "
                     "one to this document)"));
  open = make(tr("&Open Table..."), {K::Open}, tr("Open a .ctab table"));
  save = make(tr("&Save"), {K::Save}, tr("Save the table (.ctab)"));
  saveAs = make(tr("Save &As..."), {K("Ctrl+Shift+S")}, tr("Save the table under another name"));
  importTable =
      make(tr("&Import..."), {K("Ctrl+I")},
           tr("Replace the cells by a .c64, .raw or .cdt table or another team's (undoable)"));
  exportTable = make(tr("&Export..."), {K("Ctrl+E")},
                     tr("Write the table as .c64, .raw, .cdt or another team's format"));
  metadata = make(tr("&Metadata..."), {}, tr("Venue, lighting, camera, author, notes"));
  quit = make(tr("&Quit"), {K::Quit}, {});
  openFrames = make(tr("Open &Frames..."), {K("Ctrl+Shift+O")},
                    tr("Open camera frames: PNG, JPEG, BMP, raw .yuyv / .yuv"));
  openFolder = make(tr("Open Frame Fol&der..."), {}, tr("Open every frame of a folder"));
  nextFrame = make(tr("Ne&xt Frame"), {K(Qt::Key_PageDown)}, {});
  previousFrame = make(tr("&Previous Frame"), {K(Qt::Key_PageUp)}, {});

  // The current table's history (each table has its own).
  undo = make(tr("&Undo"), {K::Undo}, {});
  redo = make(tr("&Redo"), {K("Ctrl+Shift+Z"), K("Ctrl+Y")}, {});

  addTable = make(tr("Add &Table..."), {K("Ctrl+T")},
                  tr("A new empty table in this document, e.g. for another camera"));
  duplicateTable =
      make(tr("D&uplicate Table..."), {}, tr("A new table with this table's cells, to adapt"));
  renameTable = make(tr("Re&name Table..."), {}, tr("Rename the current table"));
  removeTable = make(tr("Rem&ove Table"), {}, tr("Remove the current table from the document"));
  nextTable = make(tr("Ne&xt Table"), {K("Ctrl+Tab"), K(Qt::CTRL | Qt::Key_PageDown)},
                   tr("Show the next table of the document"));
  previousTable = make(tr("Pre&vious Table"), {K("Ctrl+Shift+Tab"), K(Qt::CTRL | Qt::Key_PageUp)},
                       tr("Show the previous table of the document"));

  growClass =
      make(tr("&Grow Class"), {}, tr("Add the brush's class to every cell next to one of it"));
  shrinkClass =
      make(tr("&Shrink Class"), {}, tr("Remove the brush's class from its cells at the border"));
  clearClass = make(tr("&Clear Class"), {}, tr("Remove the brush's class from every cell"));
  clearAll = make(tr("Clear &All"), {}, tr("Make every cell none"));
  copyClasses = make(tr("Copy Classes &From..."), {},
                     tr("Copy classes by name from another table (e.g. another camera's)"));
  compare = make(tr("Compare &With..."), {},
                 tr("Show the cells and pixels another table classifies differently"));
  endCompare = make(tr("&End Comparison"), {}, tr("Hide the comparison"));
  endCompare->setEnabled(false);
  editClasses = make(tr("C&lasses..."), {K("Ctrl+Shift+L")},
                     tr("Rename, recolour, add, remove and reorder the classes"));
  cdtMode = make(tr("C&DT Mode"), {K("Ctrl+Shift+D")},
                 tr("Edit the table as a Colour Detection Table: one rectangle per class and Y "
                    "level"));
  cdtMode->setCheckable(true);
  calibrateMode = make(tr("Calibrate From Clic&ks"), {K("C")},
                       tr("Click the objects of each class on the frames: the table follows from "
                          "the clicks (Shift+click: a colour to stay none; right-click removes one)"));
  calibrateMode->setCheckable(true);
  calibrateMode->setIconText(tr("Calibrate"));
  acceptCalibration = make(tr("Acce&pt Calibration"), {K("Ctrl+Return")},
                           tr("Make the clicks' table the table (one undo step); the mode stays on"));
  acceptCalibration->setIconText(tr("Accept"));
  leaveCalibration = make(tr("Leave Cal&ibrate Mode"), {K("Esc")},
                          tr("Back to the brush; the clicks stay, unaccepted clicks change no cell"));
  leaveCalibration->setEnabled(false);
  mergeCalibration =
      make(tr("&Merge Calibration Into Table"), {},
           tr("Accept keeps the table's cells where the clicks leave cells empty"));
  mergeCalibration->setCheckable(true);
  learnFromFrames = make(tr("Lea&rn From Labelled Frames..."), {},
                         tr("A table learned from the open frames' ground truth, scored before you "
                            "take it"));

  openSource = make(tr("Open Sour&ce..."), {K("Ctrl+L")},
                    tr("Play a video file, a network stream (HTTP MJPEG, RTSP), a camera "
                       "(/dev/videoN) or watch a folder as frames arrive in it"));
  openSource->setIconText(tr("Open"));
  reconnectSource = make(tr("Reco&nnect"), {K("Ctrl+Shift+R")},
                         tr("Open the last source again (after its stream or camera went away)"));
  reconnectSource->setIconText(tr("Reconnect"));
  stopSource = make(tr("&Stop Source"), {}, tr("Close the live source; its kept frames stay"));
  stopSource->setIconText(tr("Stop"));
  loopVideo = make(tr("&Loop Video"), {}, tr("A video file starts again at its end"));
  loopVideo->setIconText(tr("Loop"));
  loopVideo->setCheckable(true);
  freezeLive = make(tr("&Freeze"), {K(Qt::Key_Space)},
                    tr("Hold the live frame to paint on it and step through the last frames "
                       "(Space again resumes; held and dragged on the frame, Space pans)"));
  freezeLive->setIconText(tr("Freeze"));
  freezeLive->setCheckable(true);
  stepBack = make(tr("Step &Back"), {K(Qt::Key_Left)}, tr("The frame before, while frozen"));
  stepBack->setIconText(tr("Back"));
  stepForward = make(tr("Step For&ward"), {K(Qt::Key_Right)}, tr("The frame after, while frozen"));
  stepForward->setIconText(tr("Forward"));
  keepFrame = make(tr("&Keep Frame"), {K("K")},
                   tr("Add the live frame to the frame set as a lossless PNG in the keep folder"));
  keepFrame->setIconText(tr("Keep"));
  recordLive = make(tr("&Record"), {K("Ctrl+R")},
                    tr("Write every incoming frame as a PNG to the keep folder until stopped"));
  recordLive->setIconText(tr("Record"));
  recordLive->setCheckable(true);
  chooseKeepFolder = make(tr("Keep F&older..."), {},
                          tr("Where kept and recorded frames go (remembered per document)"));
  chooseKeepFolder->setIconText(tr("Folder"));

  modes = new QActionGroup(this);
  auto mode = [&](const QString& text, const QString& key, const QString& tip, ctab::PaintOp op) {
    QAction* act = make(text, {K(key)}, tip);
    act->setCheckable(true);
    act->setData(static_cast<int>(op));
    modes->addAction(act);
    return act;
  };
  modeAdd = mode(tr("&Add"), "A", tr("Add the class: a cell with another class becomes ambiguous"),
                 ctab::PaintOp::Add);
  modeReplace =
      mode(tr("&Replace"), "R", tr("Cells become exactly the chosen classes"), ctab::PaintOp::SetExclusive);
  modeRemove = mode(tr("Remove &Class"), "D", tr("Remove the chosen classes from the cells"),
                    ctab::PaintOp::Remove);
  modeErase = mode(tr("&Erase"), "E", tr("Cells become none"), ctab::PaintOp::Clear);
  modeRemove->setIconText(tr("Remove"));  // the toolbar's short name; menus say which
  modeAdd->setChecked(true);

  imageSmaller = make(tr("Smaller Image Brush"), {K("[")}, tr("Brush radius in image pixels"));
  imageLarger = make(tr("Larger Image Brush"), {K("]")}, tr("Brush radius in image pixels"));
  // One sequence per key press: "{" is what Shift+[ types, and X11 matches a press
  // against every spelling of it, so a second one ("Shift+[") made each press an
  // ambiguous overload that triggered nothing.
  colourSmaller = make(tr("Smaller Colour Brush"), {K("{")}, tr("Brush radius in table cells"));
  colourLarger = make(tr("Larger Colour Brush"), {K("}")}, tr("Brush radius in table cells"));
  connectedDab =
      make(tr("Connected Pixels Only"), {K("W")},
           tr("A dab takes only the pixels joined to the one under the cursor through similar "
              "colours (within the tolerance); off: every pixel of the disc"));
  connectedDab->setCheckable(true);
  connectedDab->setIconText(tr("Connected"));
  toleranceSmaller = make(tr("Smaller Tolerance"), {K(",")},
                          tr("Colour tolerance of a connected dab, in cells"));
  toleranceLarger =
      make(tr("Larger Tolerance"), {K(".")}, tr("Colour tolerance of a connected dab, in cells"));

  overlays = new QActionGroup(this);
  auto overlay = [&](const QString& text, const QString& key, const QString& tip, Overlay o) {
    QAction* act = make(text, {K(key)}, tip);
    act->setCheckable(true);
    act->setData(static_cast<int>(o));
    overlays->addAction(act);
    return act;
  };
  viewOriginal = overlay(tr("&Original"), "F2", tr("The camera frame alone"), Overlay::Original);
  viewRaw = overlay(tr("Ra&w Classes"), "F3", tr("The table's classes; ambiguous cells striped"),
                    Overlay::Raw);
  viewResolved =
      overlay(tr("Re&solved"), "F4", tr("What the robot sees after resolution"), Overlay::Resolved);
  viewResolved->setChecked(true);
  viewBlobs = make(tr("&Blobs"), {K("B")}, tr("Bounding boxes, centroids and class names of the blobs"));
  viewBlobs->setCheckable(true);
  viewSplit = make(tr("S&plit View"), {K("F5")}, tr("Original and resolved side by side, zoom in sync"));
  viewSplit->setCheckable(true);
  fit = make(tr("&Fit"), {K("Ctrl+0")}, tr("The whole frame in the view"));
  actualSize = make(tr("&1:1"), {K("Ctrl+1")}, tr("One frame pixel per screen pixel"));
  // Ctrl+= too: + is Shift+= on most keyboards, and users press Ctrl+= for it.
  zoomIn = make(tr("Zoom &In"), {K::ZoomIn, K("Ctrl+=")}, {});
  zoomOut = make(tr("Zoom O&ut"), {K::ZoomOut}, {});

  help = make(tr("&Keys and Mouse"), {K(Qt::Key_F1)}, tr("Every key and mouse binding"));

  for (int bit = 0; bit < ctab::kMaxClasses; ++bit)
    classes << make(tr("Class %1").arg(bit + 1), {K(QString::number(bit + 1))},
                    tr("Paint with class %1").arg(bit + 1));
}

void EditorActions::bindBrush(BrushState* brush, ClassPalette* palette) {
  for (QAction* act : modes->actions())
    connect(act, &QAction::triggered, brush,
            [brush, act] { brush->setMode(static_cast<ctab::PaintOp>(act->data().toInt())); });
  connect(imageSmaller, &QAction::triggered, brush,
          [brush] { brush->setImageRadius(brush->imageRadius() - 1); });
  connect(imageLarger, &QAction::triggered, brush,
          [brush] { brush->setImageRadius(brush->imageRadius() + 1); });
  connect(colourSmaller, &QAction::triggered, brush,
          [brush] { brush->setColourRadius(brush->colourRadius() - 1); });
  connect(colourLarger, &QAction::triggered, brush,
          [brush] { brush->setColourRadius(brush->colourRadius() + 1); });
  connect(connectedDab, &QAction::toggled, brush, &BrushState::setConnectedOnly);
  connect(toleranceSmaller, &QAction::triggered, brush,
          [brush] { brush->setTolerance(brush->tolerance() - 1); });
  connect(toleranceLarger, &QAction::triggered, brush,
          [brush] { brush->setTolerance(brush->tolerance() + 1); });
  for (int bit = 0; bit < classes.size(); ++bit)
    connect(classes[bit], &QAction::triggered, palette, [palette, bit] { palette->choose(bit, false); });
  auto follow = [this, brush] {
    connectedDab->setChecked(brush->connectedOnly());
    for (QAction* act : modes->actions())
      if (act->data().toInt() == static_cast<int>(brush->mode())) act->setChecked(true);
  };
  connect(brush, &BrushState::changed, this, follow);
  follow();
}

void EditorActions::bindViews(ImageViewArea* area) {
  for (QAction* act : overlays->actions())
    connect(act, &QAction::triggered, area,
            [area, act] { area->setOverlay(static_cast<Overlay>(act->data().toInt())); });
  connect(viewBlobs, &QAction::toggled, area, &ImageViewArea::setBlobsShown);
  connect(viewSplit, &QAction::toggled, area, &ImageViewArea::setSplit);
  connect(fit, &QAction::triggered, area, &ImageViewArea::fit);
  connect(actualSize, &QAction::triggered, area, &ImageViewArea::actualSize);
  auto zoomCentre = [area](double f) {
    area->transform()->zoomAbout(QRectF(area->primary()->rect()).center(), f);
  };
  connect(zoomIn, &QAction::triggered, area, [zoomCentre] { zoomCentre(1.25); });
  connect(zoomOut, &QAction::triggered, area, [zoomCentre] { zoomCentre(0.8); });
}

void EditorActions::bindHistory(EditorDocument* document, Notifier* notifier) {
  auto step = [document, notifier](bool undoing) {
    const QString why = undoing ? document->undoBlocker() : document->redoBlocker();
    if (!why.isEmpty()) {
      notifier->say(why, 8000);
      QApplication::beep();
      return;
    }
    undoing ? document->undo() : document->redo();
  };
  connect(undo, &QAction::triggered, document, [step] { step(true); });
  connect(redo, &QAction::triggered, document, [step] { step(false); });
  connect(document, &EditorDocument::undoStateChanged, this, [this, document] { showHistory(document); });
  showHistory(document);
}

void EditorActions::showHistory(EditorDocument* document) {
  // Enabled whenever the table has a step to undo: a blocked linked step says why
  // when tried, instead of a greyed-out action that does not. The Edit menu and the
  // tooltips name the step; the toolbar's buttons stay short, or a long name ("Copy
  // orange, yellow, ... from table top") pushes the brush's sizes into the overflow.
  undo->setEnabled(document->undoStack()->canUndo());
  redo->setEnabled(document->undoStack()->canRedo());
  const QString undoText = document->undoText(), redoText = document->redoText();
  undo->setText(undoText.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(undoText));
  redo->setText(redoText.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(redoText));
  undo->setIconText(tr("Undo"));
  redo->setIconText(tr("Redo"));
  undo->setToolTip(tr("%1  (%2)")
                       .arg(undoText.isEmpty() ? tr("Undo") : tr("Undo %1").arg(undoText))
                       .arg(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText)));
  redo->setToolTip(
      tr("%1  (Ctrl+Shift+Z)").arg(redoText.isEmpty() ? tr("Redo") : tr("Redo %1").arg(redoText)));
  undo->setStatusTip(document->undoBlocker());
  redo->setStatusTip(document->redoBlocker());
}

void EditorActions::showClasses(const ctab::ClassSet& set) {
  for (int bit = 0; bit < classes.size(); ++bit) {
    QAction* act = classes[bit];
    const bool present = bit < set.size();
    const QString name = present ? QString::fromStdString(set.at(bit).name) : QString();
    act->setEnabled(present);
    act->setText(present ? tr("Class &%1: %2").arg(bit + 1).arg(name) : tr("Class %1").arg(bit + 1));
    act->setToolTip(present ? tr("Paint with %1  (%2)").arg(name).arg(bit + 1)
                            : tr("No class %1: add one in Table > Classes").arg(bit + 1));
  }
}

bool EditorActions::setViewByName(const QString& name) {
  viewSplit->setChecked(name == "split");
  viewBlobs->setChecked(name == "blobs");
  if (name == "original")
    viewOriginal->trigger();
  else if (name == "raw")
    viewRaw->trigger();
  else if (name == "resolved" || name == "blobs" || name == "split")
    viewResolved->trigger();
  else
    return false;
  return true;
}

}  // namespace studio
