// The window's actions, menus and toolbars. Every action carries its shortcut in its
// tooltip, and the F1 overlay lists them from here.
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>

#include "document/editor_document.h"
#include "main_window.h"
#include "panels/brush_controls.h"
#include "panels/class_palette.h"
#include "panels/help_overlay.h"
#include "preview/comparison_preview.h"
#include "tools/brush_state.h"
#include "views/image_canvas.h"
#include "views/view_transform.h"

namespace studio {

QAction* MainWindow::makeAction(const QString& text, const QList<QKeySequence>& keys,
                                const QString& tip) {
  auto* action = new QAction(text, this);
  action->setShortcuts(keys);
  QString plain = QString(text).remove('&');
  if (!keys.isEmpty()) plain += "  (" + keys.first().toString(QKeySequence::NativeText) + ")";
  action->setToolTip(tip.isEmpty() ? plain : plain + "\n" + tip);
  action->setStatusTip(tip);
  addAction(action);  // window-wide: shortcuts work wherever the focus is
  return action;
}

void MainWindow::createActions() {
  using K = QKeySequence;
  a_.newTable = makeAction(tr("&New"), {K::New},
                           tr("A new document: one empty table with the default classes (Add Table "
                              "adds one to this document)"));
  a_.open = makeAction(tr("&Open Table..."), {K::Open}, tr("Open a .ctab table"));
  a_.save = makeAction(tr("&Save"), {K::Save}, tr("Save the table (.ctab)"));
  a_.saveAs =
      makeAction(tr("Save &As..."), {K("Ctrl+Shift+S")}, tr("Save the table under another name"));
  a_.importTable = makeAction(
      tr("&Import..."), {K("Ctrl+I")},
      tr("Replace the cells by a .c64, .raw or .cdt table or another team's (undoable)"));
  a_.exportTable = makeAction(tr("&Export..."), {K("Ctrl+E")},
                              tr("Write the table as .c64, .raw, .cdt or another team's format"));
  a_.metadata = makeAction(tr("&Metadata..."), {}, tr("Venue, lighting, camera, author, notes"));
  a_.quit = makeAction(tr("&Quit"), {K::Quit}, {});
  a_.openFrames = makeAction(tr("Open &Frames..."), {K("Ctrl+Shift+O")},
                             tr("Open camera frames: PNG, JPEG, BMP, raw .yuyv / .yuv"));
  a_.openFolder = makeAction(tr("Open Frame F&older..."), {}, tr("Open every frame of a folder"));
  a_.nextFrame = makeAction(tr("&Next Frame"), {K(Qt::Key_PageDown)}, {});
  a_.previousFrame = makeAction(tr("&Previous Frame"), {K(Qt::Key_PageUp)}, {});

  // The current table's history (each table has its own).
  a_.undo = makeAction(tr("&Undo"), {K::Undo}, {});
  a_.undo->setToolTip(
      tr("Undo the table's last stroke or edit  (%1)").arg(K(K::Undo).toString(K::NativeText)));
  a_.redo = makeAction(tr("&Redo"), {K("Ctrl+Shift+Z"), K("Ctrl+Y")}, {});
  a_.redo->setToolTip(tr("Redo  (Ctrl+Shift+Z)"));
  auto step = [this](bool undoing) {
    const QString why = undoing ? document_->undoBlocker() : document_->redoBlocker();
    if (!why.isEmpty()) {
      statusBar()->showMessage(why, 8000);
      QApplication::beep();
      return;
    }
    undoing ? document_->undo() : document_->redo();
  };
  connect(a_.undo, &QAction::triggered, this, [step] { step(true); });
  connect(a_.redo, &QAction::triggered, this, [step] { step(false); });

  a_.addTable = makeAction(tr("Add &Table..."), {K("Ctrl+T")},
                           tr("A new empty table in this document, e.g. for another camera"));
  a_.duplicateTable = makeAction(tr("D&uplicate Table..."), {},
                                 tr("A new table with this table's cells, to adapt"));
  a_.renameTable = makeAction(tr("Re&name Table..."), {}, tr("Rename the current table"));
  a_.removeTable =
      makeAction(tr("Remo&ve Table"), {}, tr("Remove the current table from the document"));
  a_.nextTable = makeAction(tr("Ne&xt Table"), {K("Ctrl+Tab"), K(Qt::CTRL | Qt::Key_PageDown)},
                            tr("Show the next table of the document"));
  a_.previousTable =
      makeAction(tr("Pre&vious Table"), {K("Ctrl+Shift+Tab"), K(Qt::CTRL | Qt::Key_PageUp)},
                 tr("Show the previous table of the document"));
  connect(a_.addTable, &QAction::triggered, this, [this] { addTableDialog(false); });
  connect(a_.duplicateTable, &QAction::triggered, this, [this] { addTableDialog(true); });
  connect(a_.renameTable, &QAction::triggered, this,
          [this] { renameTableDialog(document_->currentTable()); });
  connect(a_.removeTable, &QAction::triggered, this,
          [this] { removeTableDialog(document_->currentTable()); });
  auto cycle = [this](int by) {
    const int n = document_->tableCount();
    document_->setCurrentTable((document_->currentTable() + by + n) % n);
  };
  connect(a_.nextTable, &QAction::triggered, this, [cycle] { cycle(1); });
  connect(a_.previousTable, &QAction::triggered, this, [cycle] { cycle(-1); });

  a_.growClass = makeAction(tr("&Grow Class"), {},
                            tr("Add the brush's class to every cell next to one of it"));
  a_.shrinkClass = makeAction(tr("&Shrink Class"), {},
                              tr("Remove the brush's class from its cells at the border"));
  a_.clearClass =
      makeAction(tr("&Clear Class"), {}, tr("Remove the brush's class from every cell"));
  a_.clearAll = makeAction(tr("Clear &All"), {}, tr("Make every cell none"));
  a_.copyClasses =
      makeAction(tr("Copy Classes &From..."), {},
                 tr("Copy classes by name from another table (e.g. another camera's)"));
  connect(a_.copyClasses, &QAction::triggered, this, &MainWindow::copyClassesDialog);
  a_.compare = makeAction(tr("Com&pare With..."), {},
                          tr("Show the cells and pixels another table classifies differently"));
  a_.endCompare = makeAction(tr("&End Comparison"), {}, tr("Hide the comparison"));
  a_.endCompare->setEnabled(false);
  connect(a_.compare, &QAction::triggered, this, &MainWindow::compareDialog);
  connect(a_.endCompare, &QAction::triggered, comparison_, &ComparisonPreview::clear);
  connect(a_.growClass, &QAction::triggered, this,
          [this] { runTableOperation(tr("Grew"), &EditorDocument::growClass); });
  connect(a_.shrinkClass, &QAction::triggered, this,
          [this] { runTableOperation(tr("Shrank"), &EditorDocument::shrinkClass); });
  connect(a_.clearClass, &QAction::triggered, this,
          [this] { runTableOperation(tr("Cleared"), &EditorDocument::clearClass); });
  connect(a_.clearAll, &QAction::triggered, this, [this] {
    const int n = document_->clearAll();
    statusBar()->showMessage(tr("Cleared all: %n cell(s) changed", "", n), 6000);
  });

  a_.editClasses = makeAction(tr("C&lasses..."), {K("Ctrl+Shift+L")},
                              tr("Rename, recolour, add, remove and reorder the classes"));
  connect(a_.editClasses, &QAction::triggered, this, [this] { openClassEditor(); });
  a_.cdtMode = makeAction(
      tr("C&DT Mode"), {K("Ctrl+Shift+D")},
      tr("Edit the table as a Colour Detection Table: one rectangle per class and Y level"));
  a_.cdtMode->setCheckable(true);
  connect(a_.cdtMode, &QAction::triggered, this, [this](bool on) { setCdtMode(on); });

  a_.modes = new QActionGroup(this);
  auto mode = [&](const QString& text, const QString& key, const QString& tip, ctab::PaintOp op) {
    QAction* act = makeAction(text, {K(key)}, tip);
    act->setCheckable(true);
    act->setData(static_cast<int>(op));
    a_.modes->addAction(act);
    connect(act, &QAction::triggered, this, [this, op] { brush_->setMode(op); });
    return act;
  };
  a_.modeAdd =
      mode(tr("&Add"), "A", tr("Add the class: a cell with another class becomes ambiguous"),
           ctab::PaintOp::Add);
  a_.modeReplace = mode(tr("&Replace"), "R", tr("Cells become exactly the chosen classes"),
                        ctab::PaintOp::SetExclusive);
  a_.modeRemove = mode(tr("Remove &Class"), "D", tr("Remove the chosen classes from the cells"),
                       ctab::PaintOp::Remove);
  a_.modeErase = mode(tr("&Erase"), "E", tr("Cells become none"), ctab::PaintOp::Clear);
  a_.modeRemove->setIconText(tr("Remove"));  // the toolbar's short name; menus say which
  a_.modeAdd->setChecked(true);

  a_.imageSmaller =
      makeAction(tr("Smaller Image Brush"), {K("[")}, tr("Brush radius in image pixels"));
  a_.imageLarger =
      makeAction(tr("Larger Image Brush"), {K("]")}, tr("Brush radius in image pixels"));
  // One sequence per key press: "{" is what Shift+[ types, and X11 matches a press
  // against every spelling of it, so a second one ("Shift+[") made each press an
  // ambiguous overload that triggered nothing.
  a_.colourSmaller =
      makeAction(tr("Smaller Colour Brush"), {K("{")}, tr("Brush radius in table cells"));
  a_.colourLarger =
      makeAction(tr("Larger Colour Brush"), {K("}")}, tr("Brush radius in table cells"));
  a_.connectedDab = makeAction(
      tr("Connected Pixels Only"), {K("W")},
      tr("A dab takes only the pixels joined to the one under the cursor through similar "
         "colours (within the tolerance); off: every pixel of the disc"));
  a_.connectedDab->setCheckable(true);
  a_.connectedDab->setIconText(tr("Connected"));
  a_.toleranceSmaller = makeAction(tr("Smaller Tolerance"), {K(",")},
                                   tr("Colour tolerance of a connected dab, in cells"));
  a_.toleranceLarger = makeAction(tr("Larger Tolerance"), {K(".")},
                                  tr("Colour tolerance of a connected dab, in cells"));
  connect(a_.connectedDab, &QAction::toggled, brush_, &BrushState::setConnectedOnly);
  connect(a_.toleranceSmaller, &QAction::triggered, this,
          [this] { brush_->setTolerance(brush_->tolerance() - 1); });
  connect(a_.toleranceLarger, &QAction::triggered, this,
          [this] { brush_->setTolerance(brush_->tolerance() + 1); });
  connect(a_.imageSmaller, &QAction::triggered, this,
          [this] { brush_->setImageRadius(brush_->imageRadius() - 1); });
  connect(a_.imageLarger, &QAction::triggered, this,
          [this] { brush_->setImageRadius(brush_->imageRadius() + 1); });
  connect(a_.colourSmaller, &QAction::triggered, this,
          [this] { brush_->setColourRadius(brush_->colourRadius() - 1); });
  connect(a_.colourLarger, &QAction::triggered, this,
          [this] { brush_->setColourRadius(brush_->colourRadius() + 1); });

  a_.overlays = new QActionGroup(this);
  auto overlay = [&](const QString& text, const QString& key, const QString& tip, Overlay o) {
    QAction* act = makeAction(text, {K(key)}, tip);
    act->setCheckable(true);
    a_.overlays->addAction(act);
    connect(act, &QAction::triggered, this, [this, o] { imageArea_->setOverlay(o); });
    return act;
  };
  a_.viewOriginal = overlay(tr("&Original"), "F2", tr("The camera frame alone"), Overlay::Original);
  a_.viewRaw = overlay(tr("Ra&w Classes"), "F3", tr("The table's classes; ambiguous cells striped"),
                       Overlay::Raw);
  a_.viewResolved =
      overlay(tr("Re&solved"), "F4", tr("What the robot sees after resolution"), Overlay::Resolved);
  a_.viewResolved->setChecked(true);
  a_.viewBlobs = makeAction(tr("&Blobs"), {K("B")},
                            tr("Bounding boxes, centroids and class names of the blobs"));
  a_.viewBlobs->setCheckable(true);
  connect(a_.viewBlobs, &QAction::toggled, imageArea_, &ImageViewArea::setBlobsShown);
  a_.viewSplit = makeAction(tr("S&plit View"), {K("F5")},
                            tr("Original and resolved side by side, zoom in sync"));
  a_.viewSplit->setCheckable(true);
  connect(a_.viewSplit, &QAction::toggled, imageArea_, &ImageViewArea::setSplit);
  a_.fit = makeAction(tr("&Fit"), {K("Ctrl+0")}, tr("The whole frame in the view"));
  a_.actualSize = makeAction(tr("&1:1"), {K("Ctrl+1")}, tr("One frame pixel per screen pixel"));
  // Ctrl+= too: + is Shift+= on most keyboards, and users press Ctrl+= for it.
  a_.zoomIn = makeAction(tr("Zoom &In"), {K::ZoomIn, K("Ctrl+=")}, {});
  a_.zoomOut = makeAction(tr("Zoom O&ut"), {K::ZoomOut}, {});
  connect(a_.fit, &QAction::triggered, imageArea_, &ImageViewArea::fit);
  connect(a_.actualSize, &QAction::triggered, imageArea_, &ImageViewArea::actualSize);
  auto zoomCentre = [this](double f) {
    imageArea_->transform()->zoomAbout(QRectF(imageArea_->primary()->rect()).center(), f);
  };
  connect(a_.zoomIn, &QAction::triggered, this, [zoomCentre] { zoomCentre(1.25); });
  connect(a_.zoomOut, &QAction::triggered, this, [zoomCentre] { zoomCentre(0.8); });

  a_.help = makeAction(tr("&Keys and Mouse"), {K(Qt::Key_F1)}, tr("Every key and mouse binding"));
  connect(a_.help, &QAction::triggered, help_, &HelpOverlay::toggle);

  for (int bit = 0; bit < ctab::kMaxClasses; ++bit) {
    QAction* act = makeAction(tr("Class %1").arg(bit + 1), {K(QString::number(bit + 1))},
                              tr("Paint with class %1").arg(bit + 1));
    connect(act, &QAction::triggered, this, [this, bit] { palette_->choose(bit, false); });
    a_.classes << act;
  }

  connect(a_.newTable, &QAction::triggered, this, &MainWindow::newTable);
  connect(a_.open, &QAction::triggered, this, &MainWindow::openTableDialog);
  connect(a_.save, &QAction::triggered, this, &MainWindow::save);
  connect(a_.saveAs, &QAction::triggered, this, &MainWindow::saveAs);
  connect(a_.importTable, &QAction::triggered, this, &MainWindow::importTable);
  connect(a_.exportTable, &QAction::triggered, this, &MainWindow::exportTable);
  connect(a_.metadata, &QAction::triggered, this, &MainWindow::editMetadata);
  connect(a_.quit, &QAction::triggered, this, &QWidget::close);
  connect(a_.openFrames, &QAction::triggered, this, &MainWindow::openFramesDialog);
  connect(a_.openFolder, &QAction::triggered, this, &MainWindow::openFolderDialog);
  connect(a_.nextFrame, &QAction::triggered, frames_, &FrameLibrary::next);
  connect(a_.previousFrame, &QAction::triggered, frames_, &FrameLibrary::previous);
  help_->setActions(actions());
}

void MainWindow::createMenusAndToolbars() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({a_.newTable, a_.open});
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName("recentMenu");
  file->addActions({a_.save, a_.saveAs});
  file->addSeparator();
  file->addActions({a_.importTable, a_.exportTable, a_.metadata});
  file->addSeparator();
  file->addActions({a_.openFrames, a_.openFolder, a_.nextFrame, a_.previousFrame});
  file->addSeparator();
  file->addAction(a_.quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions({a_.undo, a_.redo});
  QMenu* table = menuBar()->addMenu(tr("&Table"));
  table->addAction(a_.editClasses);
  table->addAction(a_.cdtMode);
  table->addSeparator();
  table->addActions({a_.growClass, a_.shrinkClass, a_.clearClass});
  table->addSeparator();
  table->addAction(a_.clearAll);
  table->addSeparator();
  table->addAction(a_.copyClasses);
  copyFromTableMenu_ = table->addMenu(tr("Copy Classes From Ta&ble"));
  copyFromTableMenu_->setObjectName("copyFromTableMenu");
  copyFromTableMenu_->setToolTipsVisible(true);
  copyFromTableMenu_->menuAction()->setToolTip(
      tr("Copy classes by name from another table of this document"));
  table->setToolTipsVisible(true);
  table->addAction(a_.compare);
  compareWithTableMenu_ = table->addMenu(tr("Compare With Tab&le"));
  compareWithTableMenu_->setObjectName("compareWithTableMenu");
  table->addAction(a_.endCompare);
  table->addSeparator();
  table->addActions({a_.addTable, a_.duplicateTable, a_.renameTable, a_.removeTable});
  table->addActions({a_.nextTable, a_.previousTable});
  QMenu* brush = menuBar()->addMenu(tr("&Brush"));
  brush->addActions(a_.modes->actions());
  brush->addSeparator();
  brush->addActions({a_.imageSmaller, a_.imageLarger, a_.colourSmaller, a_.colourLarger});
  brush->addSeparator();
  brush->addActions({a_.connectedDab, a_.toleranceSmaller, a_.toleranceLarger});
  brush->addSeparator();
  brush->addActions(a_.classes);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addActions(a_.overlays->actions());
  view->addActions({a_.viewBlobs, a_.viewSplit});
  view->addSeparator();
  view->addActions({a_.fit, a_.actualSize, a_.zoomIn, a_.zoomOut});
  QMenu* panels = view->addMenu(tr("&Panels"));
  for (QDockWidget* dock :
       {sliceDock_, overviewDock_, statisticsDock_, stageTimesDock_, motionDock_, framesDock_,
        problemsDock_})
    panels->addAction(dock->toggleViewAction());
  menuBar()->addMenu(tr("&Help"))->addAction(a_.help);

  QToolBar* fileBar = addToolBar(tr("File"));
  fileBar->setObjectName("fileToolBar");
  fileBar->addActions({a_.open, a_.save, a_.openFrames});
  fileBar->addSeparator();
  fileBar->addActions({a_.undo, a_.redo});

  // Three rows that fit a 1000-pixel-wide window: files and views; the brush, its
  // sizes never in the overflow; the classes. The display settings, which the View
  // menu and its keys reach too, come last in the first row and overflow first.
  QToolBar* viewBar = addToolBar(tr("View"));
  viewBar->setObjectName("viewToolBar");
  viewBar->addActions(a_.overlays->actions());
  viewBar->addActions({a_.viewBlobs, a_.viewSplit});
  QToolBar* displayBar = addToolBar(tr("Display"));
  displayBar->setObjectName("displayToolBar");
  displayBar->addWidget(new QLabel(tr(" Opacity "), displayBar));
  displayBar->addWidget(opacity_);
  displayBar->addWidget(new QLabel(tr(" Blobs \u2265 "), displayBar));
  displayBar->addWidget(minBlobArea_);
  displayBar->addSeparator();
  displayBar->addActions({a_.fit, a_.actualSize});

  addToolBarBreak();
  QToolBar* brushBar = addToolBar(tr("Brush"));
  brushBar->setObjectName("brushToolBar");
  brushBar->addActions(a_.modes->actions());
  brushBar->addSeparator();
  brushControls_ = new BrushControls(brush_, a_.connectedDab, brushBar);
  brushControls_->addTo(brushBar);


  addToolBarBreak();
  QToolBar* classBar = addToolBar(tr("Classes"));
  classBar->setObjectName("classToolBar");
  classBar->addWidget(palette_);
}

}  // namespace studio
