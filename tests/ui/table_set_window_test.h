// A window on a .ctab set of two cameras' tables (top and bottom: different cells,
// the default classes) showing scene_001, for the tests of a document of several
// tables: its state and the helpers that drive it.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QStatusBar>
#include <QTabBar>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include "ctab/table_comparison.h"
#include "ctab/table_io.h"

#include "document/autosave.h"
#include "document/editor_document.h"
#include "preview/comparison_preview.h"
#include "studio_test_support.h"
#include "views/image_view_area.h"

namespace studio::test {

// Cells of a table for the tests: a block of `bits` at Y level `level`.
inline void fillBlock(ctab::ColorTable& table, int level, int cb0, int cr0, ctab::ClassBits bits) {
  for (int cb = cb0; cb < cb0 + 4; ++cb)
    for (int cr = cr0; cr < cr0 + 4; ++cr)
      (void)table.setCell(ctab::cellIndex(ctab::CellCoord{level, cb, cr}), bits);
}

// The test classes derive from it and call openSet() in init(), closeSet() in cleanup().
class TableSetWindowTest : public QObject {
 protected:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  QString setPath_;
  ctab::TableSet set_;

  EditorDocument* doc() const { return window_->document(); }
  QTabBar* tabs() const { return window_->tableTabs(); }
  ImageCanvas* canvas() const { return window_->imageArea()->primary(); }
  void clickTab(int index) {
    QTest::mouseClick(tabs(), Qt::LeftButton, {}, tabs()->tabRect(index).center());
    QCOMPARE(doc()->currentTable(), index);
  }
  void key(int k, Qt::KeyboardModifiers modifiers = Qt::ControlModifier) {
    QTest::keyClick(window_.get(), Qt::Key(k), modifiers);
  }
  // A stroke across the middle of the frame (the field of scene_001).
  void paintStroke() {
    drag(canvas(), {viewPoint(canvas(), 100, 150), viewPoint(canvas(), 140, 160),
                    viewPoint(canvas(), 180, 150)});
    settle(*window_);
  }
  QAction* menuEntry(const char* menuName, const QString& entry) {
    auto* menu = window_->findChild<QMenu*>(menuName);
    if (!menu) return nullptr;
    for (QAction* a : menu->actions())
      if (a->text() == entry) return a;
    return nullptr;
  }
  // Answers the next table-name dialog with `name` ("": its proposal) and Enter.
  void answerTableName(const QString& name) {
    answerNextDialog([name](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("tableNameDialog"));
      auto* edit = dialog->findChild<QLineEdit*>("tableName");
      QVERIFY(edit);
      if (!name.isEmpty()) edit->setText(name);
      QTest::keyClick(edit, Qt::Key_Return);
    });
  }
  QAction* action(const QString& text) {
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == text) return a;
    return nullptr;
  }

  void openSet() {
    isolateSettings();
    QSettings().clear();  // no frames remembered from another test
    QVERIFY(dir_.isValid());
    // Two cameras' tables: different cells, the default classes.
    set_ = ctab::TableSet{};
    set_.metadata["venue"] = "RoboCup 2027";
    set_.tables.push_back({"top", ctab::ColorTable(), {{"camera", "top"}}});
    set_.tables.push_back({"bottom", ctab::ColorTable(), {{"camera", "bottom"}}});
    fillBlock(set_.tables[0].table, 30, 10, 40, 1);  // orange
    fillBlock(set_.tables[0].table, 20, 20, 20, 1u << 5);
    fillBlock(set_.tables[1].table, 30, 30, 40, 1);
    setPath_ = dir_.filePath("robot.ctab");
    QVERIFY(ctab::saveTableSet(setPath_.toStdString(), set_).ok());
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(setPath_));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
  }
  void closeSet() {
    doc()->reset();  // nothing unsaved: no question on teardown
    window_.reset();
  }
};

}  // namespace studio::test
