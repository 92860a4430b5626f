// The window's menus and toolbars, laid out from the actions: the same actions in the
// menus (full names, every binding) and in three toolbar rows that fit a window 1000
// pixels wide (files and views; the brush, its sizes never in the overflow, then the
// display settings, which the View menu reaches too; the classes).
#pragma once

#include <QList>

class QDockWidget;
class QMainWindow;
class QMenu;
class QWidget;

namespace studio {

class BrushControls;
class EditorActions;

/// The menus that flows fill at run time.
struct FilledMenus {
  QMenu* recent = nullptr;            ///< File > Open Recent
  QMenu* copyFromTable = nullptr;     ///< Table > Copy Classes From Table
  QMenu* compareWithTable = nullptr;  ///< Table > Compare With Table
};

/// The menu bar; View > Panels toggles each of `panels`.
FilledMenus buildMenus(QMainWindow* window, const EditorActions& actions,
                       const QList<QDockWidget*>& panels);

/// The toolbars, holding the brush's controls, the overlay opacity, the smallest blob
/// shown and the class palette.
void buildToolBars(QMainWindow* window, const EditorActions& actions, BrushControls* brush,
                   QWidget* opacity, QWidget* minBlobArea, QWidget* palette);

}  // namespace studio
