// A document of several tables (a .ctab set: one per camera), driven as a user
// drives it: the tables as tabs, each with its own undo history and frames; Save
// writing every table; copying classes between tables and comparing two of them;
// class edits changing every table and undone together; tables added, renamed and
// removed; imports keeping the set's classes; recovery holding every table.
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QStatusBar>
#include <QTabBar>
#include <QUndoStack>

#include "ctab/table_comparison.h"
#include "ctab/table_io.h"

#include "document/autosave.h"
#include "document/editor_document.h"
#include "preview/comparison_preview.h"
#include "studio_test_support.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::test;

namespace {
// Cells of a table for the tests: a block of `bits` at Y level `level`.
void fillBlock(ctab::ColorTable& table, int level, int cb0, int cr0, ctab::ClassBits bits) {
  for (int cb = cb0; cb < cb0 + 4; ++cb)
    for (int cr = cr0; cr < cr0 + 4; ++cr)
      (void)table.setCell(ctab::cellIndex(ctab::CellCoord{level, cb, cr}), bits);
}
}  // namespace

class TestEditorTables : public QObject {
  Q_OBJECT
 private:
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
  QAction* action(const QString& text) {
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == text) return a;
    return nullptr;
  }

 private slots:
  void init() {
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
  void cleanup() {
    doc()->reset();  // nothing unsaved: no question on teardown
    window_.reset();
  }

  void aSetOpensAsTabs() {
    QVERIFY(tabs()->isVisible());
    QCOMPARE(tabs()->count(), 2);
    QCOMPARE(tabs()->tabText(0), QString("top"));
    QCOMPARE(tabs()->tabText(1), QString("bottom"));
    QCOMPARE(doc()->path(), QFileInfo(setPath_).absoluteFilePath());
    QVERIFY(doc()->table() == set_.tables[0].table);
    QVERIFY(window_->windowTitle().startsWith("robot.ctab : top"));
    QCOMPARE(QString::fromStdString(doc()->metadata().at("camera")), QString("top"));
    QCOMPARE(QString::fromStdString(doc()->metadata().at("venue")), QString("RoboCup 2027"));
    clickTab(1);
    QVERIFY(doc()->table() == set_.tables[1].table);
    QVERIFY(window_->windowTitle().startsWith("robot.ctab : bottom"));
    QCOMPARE(QString::fromStdString(doc()->metadata().at("camera")), QString("bottom"));
    QVERIFY(!doc()->isModified());  // looking is not editing
  }

  void aSingleTableShowsNoTabs() {
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    QCOMPARE(doc()->tableCount(), 1);
    QVERIFY(!tabs()->isVisible());
  }

  void eachTableHasItsOwnHistoryAndFrames() {
    paintStroke();
    const ctab::ColorTable topPainted = doc()->table();
    QVERIFY(topPainted != set_.tables[0].table);
    QCOMPARE(doc()->undoStack()->count(), 1);
    // The tab of the edited table says so; the other's does not.
    QCOMPARE(tabs()->tabText(0), QString("top*"));
    QCOMPARE(tabs()->tabText(1), QString("bottom"));

    key(Qt::Key_Tab);  // Ctrl+Tab: the next table
    QCOMPARE(doc()->currentTable(), 1);
    QCOMPARE(window_->frames()->count(), 0);  // bottom's frames are its own
    QVERIFY(!doc()->canUndo());
    key(Qt::Key_Z);  // nothing of top's is undone from bottom
    QVERIFY(doc()->table() == set_.tables[1].table);
    window_->openFrames({sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    QCOMPARE(window_->frames()->count(), 1);

    clickTab(0);
    QCOMPARE(window_->frames()->count(), 1);
    QVERIFY(window_->frames()->current()->path.endsWith("scene_001.png"));
    QVERIFY(doc()->table() == topPainted);
    key(Qt::Key_Z);
    QVERIFY(doc()->table() == set_.tables[0].table);
    QCOMPARE(tabs()->tabText(0), QString("top"));  // back at the saved state
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(doc()->table() == topPainted);

    clickTab(1);
    QVERIFY(window_->frames()->current()->path.endsWith("scene_002.png"));
    QVERIFY(doc()->table() == set_.tables[1].table);
  }

  void aTableOpensItsFramesOfTheLastTime() {
    clickTab(1);
    window_->openFrames({sourcePath("sample_images/scene_002.png")});
    window_.reset();
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(setPath_));
    // Top had scene_001 (opened in init), bottom scene_002.
    QCOMPARE(window_->frames()->count(), 1);
    QVERIFY(window_->frames()->current()->path.endsWith("scene_001.png"));
    clickTab(1);
    QCOMPARE(window_->frames()->count(), 1);
    QVERIFY(window_->frames()->current()->path.endsWith("scene_002.png"));
  }

  void cdtModeBelongsToOneTable() {
    doc()->enterCdtMode();
    QVERIFY(doc()->isCdtMode());
    QVERIFY(window_->windowTitle().contains("[CDT]"));
    clickTab(1);
    QVERIFY(!doc()->isCdtMode());
    QVERIFY(doc()->table() == set_.tables[1].table);
    QVERIFY(!window_->windowTitle().contains("[CDT]"));
    clickTab(0);
    QVERIFY(doc()->isCdtMode());
    QVERIFY(doc()->table() == doc()->cdt()->rasterize());
  }

  void saveWritesEveryTable() {
    paintStroke();
    const ctab::ColorTable top = doc()->table();
    clickTab(1);
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    paintStroke();
    const ctab::ColorTable bottom = doc()->table();
    QVERIFY(window_->windowTitle().contains('*'));
    key(Qt::Key_S);
    QVERIFY(!doc()->isModified());
    QVERIFY(!window_->windowTitle().contains('*'));
    auto saved = ctab::loadTableSet(setPath_.toStdString());
    QVERIFY2(saved.ok(), saved ? "" : saved.error().message.c_str());
    QCOMPARE(QString::fromStdString(saved->names()), QString("top, bottom"));
    QVERIFY(saved->tables[0].table == top);
    QVERIFY(saved->tables[1].table == bottom);
    // Each table's own metadata stays its own, the set's the set's.
    QCOMPARE(saved->metadata.at("venue"), std::string("RoboCup 2027"));
    QCOMPARE(saved->tables[1].metadata.at("camera"), std::string("bottom"));
    QVERIFY(saved->tables[1].metadata.count("venue") == 0);
  }

  void copyingClassesFromAnotherTableIsOneUndo() {
    clickTab(1);
    const int steps = doc()->undoStack()->count();
    QAction* fromTop = menuEntry("copyFromTableMenu", "top");
    QVERIFY(fromTop);
    answerNextDialog([](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("copyClassesDialog"));
      for (QCheckBox* box : dialog->findChildren<QCheckBox*>())
        box->setChecked(box->objectName() == "copy_orange");
      dialog->findChild<QRadioButton*>("copyReplace")->setChecked(true);
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    fromTop->trigger();
    window_->activateWindow();  // as the window manager does when the dialog closes
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    // Bottom's orange is now exactly top's; top's other class did not come along.
    ctab::ColorTable expected;
    fillBlock(expected, 30, 10, 40, 1);
    QVERIFY(doc()->table() == expected);
    QCOMPARE(doc()->undoStack()->count(), steps + 1);
    key(Qt::Key_Z);
    QVERIFY(doc()->table() == set_.tables[1].table);
    clickTab(0);
    QVERIFY(doc()->table() == set_.tables[0].table);  // the source is untouched
  }

  void comparingTwoTablesShowsWhereTheyDiffer() {
    clickTab(1);
    QAction* withTop = menuEntry("compareWithTableMenu", "top");
    QVERIFY(withTop);
    QString summary;
    answerNextDialog([&summary](QWidget* box) {
      summary = static_cast<QMessageBox*>(box)->text();
      static_cast<QMessageBox*>(box)->accept();
    });
    withTop->trigger();
    const ctab::TableComparison expected =
        ctab::compareTables(set_.tables[1].table, set_.tables[0].table);
    QVERIFY(window_->comparison()->active());
    QCOMPARE(window_->comparison()->comparison().changes.size(), expected.changes.size());
    QVERIFY(summary.startsWith(QString::number(expected.changes.size()) + " of 262144"));
    std::size_t marked = 0;
    for (std::uint8_t c : window_->comparison()->differingCells())
      marked += c;
    QCOMPARE(marked, expected.changes.size());
    // The comparison belongs to the table shown: another tab ends it.
    clickTab(0);
    QVERIFY(!window_->comparison()->active());
  }

  void aClassEditChangesEveryTableAndUndoesTogether() {
    // Moving orange (bit 0) to the third place moves it in both tables' cells.
    QVERIFY(doc()->moveClass(0, 2).ok());
    const ctab::ClassBits movedOrange = 1u << 2;
    QCOMPARE(QString::fromStdString(doc()->classes().at(2).name), QString("orange"));
    ctab::ColorTable bottomMoved;
    fillBlock(bottomMoved, 30, 30, 40, movedOrange);
    clickTab(1);
    QVERIFY(doc()->table() == bottomMoved);
    QCOMPARE(doc()->undoText(), QString("Move orange"));  // in bottom's history too

    // A later edit of bottom holds the class edit back in top, with the reason.
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    paintStroke();
    QVERIFY(doc()->table() != bottomMoved);
    clickTab(0);
    key(Qt::Key_Z);
    QCOMPARE(QString::fromStdString(doc()->classes().at(2).name), QString("orange"));
    QVERIFY(window_->statusBar()->currentMessage().contains("bottom"));
    QVERIFY(!doc()->undoBlocker().isEmpty());

    // Bottom's stroke undone, the class edit undoes in both tables at once.
    clickTab(1);
    key(Qt::Key_Z);
    QVERIFY(doc()->table() == bottomMoved);
    key(Qt::Key_Z);
    QCOMPARE(QString::fromStdString(doc()->classes().at(0).name), QString("orange"));
    QVERIFY(doc()->table() == set_.tables[1].table);
    clickTab(0);
    QVERIFY(doc()->table() == set_.tables[0].table);
    QVERIFY(!doc()->canUndo());
    // And redoes in both.
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(QString::fromStdString(doc()->classes().at(2).name), QString("orange"));
    clickTab(1);
    QVERIFY(doc()->table() == bottomMoved);
    // Saved, the set holds one class set that fits both tables.
    key(Qt::Key_S);
    auto saved = ctab::loadTableSet(setPath_.toStdString());
    QVERIFY(saved.ok());
    QCOMPARE(saved->classes.at(2).name, std::string("orange"));
    QVERIFY(saved->tables[1].table == bottomMoved);
  }

  void tablesAreAddedRenamedAndRemoved() {
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    const ctab::ColorTable original = doc()->table();
    answerNextDialog([](QWidget* dialog) {
      auto* input = static_cast<QInputDialog*>(dialog);
      input->setTextValue("bottom");
      input->accept();
    });
    key(Qt::Key_T);  // Ctrl+T: Add Table
    QVERIFY(tabs()->isVisible());
    QCOMPARE(doc()->tableNames(), QStringList({"table1", "bottom"}));
    QCOMPARE(doc()->currentTable(), 1);
    QVERIFY(doc()->table() == ctab::ColorTable());
    QVERIFY(doc()->isModified());

    answerNextDialog([](QWidget* dialog) {
      auto* input = static_cast<QInputDialog*>(dialog);
      input->setTextValue("top");
      input->accept();
    });
    QTest::mouseDClick(tabs(), Qt::LeftButton, {}, tabs()->tabRect(0).center());
    QCOMPARE(tabs()->tabText(0), QString("top"));

    // A name the format refuses is refused, with the reason.
    answerNextDialog([](QWidget* dialog) {
      auto* input = static_cast<QInputDialog*>(dialog);
      input->setTextValue("top");
      answerNextDialog(
          [](QWidget* error) {
            QCOMPARE(error->objectName(), QString("errorBox"));
            QVERIFY(static_cast<QMessageBox*>(error)->text().contains("two tables are called"));
            static_cast<QMessageBox*>(error)->accept();
          },
          input);
      input->accept();
    });
    action("Duplicate Table...")->trigger();
    QCOMPARE(doc()->tableCount(), 2);

    answerNextDialog([](QWidget* box) {
      QCOMPARE(box->objectName(), QString("removeTableBox"));
      static_cast<QMessageBox*>(box)->button(QMessageBox::Ok)->click();
    });
    action("Remove Table")->trigger();
    QCOMPARE(doc()->tableNames(), QStringList({"top"}));
    QVERIFY(doc()->table() == original);
    const QString path = dir_.filePath("one.ctab");
    QVERIFY(doc()->saveAs(path).ok());
    auto saved = ctab::loadTableSet(path.toStdString());
    QVERIFY(saved.ok());
    QCOMPARE(QString::fromStdString(saved->names()), QString("top"));
    QVERIFY(saved->tables[0].table == original);
  }

  void anImportIntoASetKeepsTheSetsClasses() {
    clickTab(1);
    // The same classes in another order: the cells come in under the set's names.
    ctab::TableDocument other;
    auto classes = ctab::ClassSet::fromList("green,orange");
    QVERIFY(classes.ok());
    other.classes = classes.value();
    fillBlock(other.table, 40, 5, 5, 1u << 1);  // orange in the file's order
    QVERIFY(doc()->importDocument(other, "other.ctab").ok());
    ctab::ColorTable expected;
    fillBlock(expected, 40, 5, 5, 1);  // orange in the set's
    QVERIFY(doc()->table() == expected);
    QVERIFY(doc()->classes() == set_.classes);
    // A class the set lacks is refused by name, and nothing changes.
    auto goal = ctab::ClassSet::fromList("orange,goal");
    QVERIFY(goal.ok());
    other.classes = goal.value();
    const auto refused = doc()->importDocument(other, "goal.ctab");
    QVERIFY(!refused.ok());
    QVERIFY2(QString::fromStdString(refused.error().message).contains("goal.ctab") &&
                 QString::fromStdString(refused.error().message).contains("no class goal"),
             refused.error().message.c_str());
    QVERIFY(doc()->table() == expected);
  }

  void recoveryHoldsEveryTable() {
    paintStroke();
    const ctab::ColorTable top = doc()->table();
    QVERIFY(window_->autosave()->saveNow());
    QString original;
    auto recovered = Autosave::load(window_->autosave()->recoveryPath(), &original);
    QVERIFY(recovered.ok());
    QCOMPARE(original, QFileInfo(setPath_).absoluteFilePath());
    QCOMPARE(recovered->tables.size(), std::size_t(2));
    QVERIFY(recovered->tables[0].table == top);
    QVERIFY(recovered->tables[1].table == set_.tables[1].table);
    doc()->recover(recovered.value(), original);
    QCOMPARE(doc()->tableNames(), QStringList({"top", "bottom"}));
    QVERIFY(doc()->isModified());
    window_->autosave()->discard();
  }
};

QTEST_MAIN(TestEditorTables)
#include "test_editor_tables.moc"
