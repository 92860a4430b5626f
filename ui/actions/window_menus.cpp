#include "actions/window_menus.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QToolBar>

#include "actions/editor_actions.h"
#include "panels/brush_controls.h"

namespace studio {

FilledMenus buildMenus(QMainWindow* window, const EditorActions& a,
                       const QList<QDockWidget*>& panels) {
  FilledMenus filled;
  QMenuBar* bar = window->menuBar();
  QMenu* file = bar->addMenu(QObject::tr("&File"));
  file->addActions({a.newTable, a.open});
  filled.recent = file->addMenu(QObject::tr("Open &Recent"));
  filled.recent->setObjectName("recentMenu");
  file->addActions({a.save, a.saveAs});
  file->addSeparator();
  file->addActions({a.importTable, a.exportTable, a.metadata});
  file->addSeparator();
  file->addActions({a.openFrames, a.openFolder, a.openSource, a.nextFrame, a.previousFrame});
  file->addSeparator();
  file->addAction(a.quit);
  QMenu* edit = bar->addMenu(QObject::tr("&Edit"));
  edit->addActions({a.undo, a.redo});
  QMenu* table = bar->addMenu(QObject::tr("&Table"));
  table->setToolTipsVisible(true);
  table->addAction(a.editClasses);
  table->addAction(a.cdtMode);
  table->addSeparator();
  table->addActions({a.calibrateMode, a.acceptCalibration, a.leaveCalibration, a.mergeCalibration,
                     a.learnFromFrames});
  table->addSeparator();
  table->addActions({a.growClass, a.shrinkClass, a.clearClass});
  table->addSeparator();
  table->addAction(a.clearAll);
  table->addSeparator();
  table->addAction(a.copyClasses);
  filled.copyFromTable = table->addMenu(QObject::tr("Copy Classes From Ta&ble"));
  filled.copyFromTable->setObjectName("copyFromTableMenu");
  filled.copyFromTable->setToolTipsVisible(true);
  filled.copyFromTable->menuAction()->setToolTip(
      QObject::tr("Copy classes by name from another table of this document"));
  table->addAction(a.compare);
  filled.compareWithTable = table->addMenu(QObject::tr("Compare Wit&h Table"));
  filled.compareWithTable->setObjectName("compareWithTableMenu");
  table->addAction(a.endCompare);
  table->addSeparator();
  table->addActions({a.addTable, a.duplicateTable, a.renameTable, a.removeTable});
  table->addActions({a.nextTable, a.previousTable});
  QMenu* live = bar->addMenu(QObject::tr("&Live"));
  live->setToolTipsVisible(true);
  live->addActions({a.openSource, a.reconnectSource, a.stopSource, a.loopVideo});
  live->addSeparator();
  live->addActions({a.freezeLive, a.stepBack, a.stepForward});
  live->addSeparator();
  live->addActions({a.keepFrame, a.recordLive, a.chooseKeepFolder});
  QMenu* brush = bar->addMenu(QObject::tr("&Brush"));
  brush->addActions(a.modes->actions());
  brush->addSeparator();
  brush->addActions({a.imageSmaller, a.imageLarger, a.colourSmaller, a.colourLarger});
  brush->addSeparator();
  brush->addActions({a.connectedDab, a.toleranceSmaller, a.toleranceLarger});
  brush->addSeparator();
  brush->addActions(a.classes);
  QMenu* view = bar->addMenu(QObject::tr("&View"));
  view->addActions(a.overlays->actions());
  view->addActions({a.viewBlobs, a.viewSplit});
  view->addSeparator();
  view->addActions({a.fit, a.actualSize, a.zoomIn, a.zoomOut});
  QMenu* panelMenu = view->addMenu(QObject::tr("Pa&nels"));
  for (QDockWidget* dock : panels)
    panelMenu->addAction(dock->toggleViewAction());
  bar->addMenu(QObject::tr("&Help"))->addAction(a.help);
  return filled;
}

void buildToolBars(QMainWindow* window, const EditorActions& a, BrushControls* brushControls,
                   QWidget* opacity, QWidget* minBlobArea, QWidget* palette) {
  QToolBar* fileBar = window->addToolBar(QObject::tr("File"));
  fileBar->setObjectName("fileToolBar");
  fileBar->addActions({a.open, a.save, a.openFrames});
  fileBar->addSeparator();
  fileBar->addActions({a.undo, a.redo});

  QToolBar* viewBar = window->addToolBar(QObject::tr("View"));
  viewBar->setObjectName("viewToolBar");
  viewBar->addActions(a.overlays->actions());
  viewBar->addActions({a.viewBlobs, a.viewSplit});

  QToolBar* displayBar = window->addToolBar(QObject::tr("Display"));
  displayBar->setObjectName("displayToolBar");
  displayBar->addWidget(new QLabel(QObject::tr(" Opacity "), displayBar));
  displayBar->addWidget(opacity);
  displayBar->addWidget(new QLabel(QObject::tr(" Blobs \u2265 "), displayBar));
  displayBar->addWidget(minBlobArea);
  displayBar->addSeparator();
  displayBar->addActions({a.fit, a.actualSize});

  window->addToolBarBreak();
  QToolBar* brushBar = window->addToolBar(QObject::tr("Brush"));
  brushBar->setObjectName("brushToolBar");
  brushBar->addActions(a.modes->actions());
  brushBar->addAction(a.calibrateMode);
  brushBar->addAction(a.acceptCalibration);
  brushBar->addSeparator();
  brushControls->addTo(brushBar);

  window->addToolBarBreak();
  QToolBar* classBar = window->addToolBar(QObject::tr("Classes"));
  classBar->setObjectName("classToolBar");
  classBar->addWidget(palette);
}

}  // namespace studio
