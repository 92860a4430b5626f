// A document of several tables (a .ctab set: one per camera), driven as a user
// drives it: the tables as tabs, each with its own undo history and frames; Save
// writing every table; copying classes between tables and comparing two of them;
// class edits changing every table and undone together; tables added, renamed and
// removed; imports keeping the set's classes; recovery holding every table.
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
    // Copying cells needs free painting: greyed out, saying why, before any dialog.
    auto* copyMenu = window_->findChild<QMenu*>("copyFromTableMenu");
    QVERIFY(copyMenu);
    QVERIFY(!copyMenu->menuAction()->isEnabled());
    QVERIFY(copyMenu->menuAction()->toolTip().contains("CDT mode"));
    QVERIFY(!action("Copy Classes From...")->isEnabled());
    clickTab(1);
    QVERIFY(copyMenu->menuAction()->isEnabled());
    QVERIFY(!copyMenu->menuAction()->toolTip().contains("CDT mode"));
    clickTab(0);
    // Save As offers a .ctab for a set even in CDT mode (a .cdt holds one table).
    QString filter;
    answerNextDialog([&filter](QWidget* dialog) {
      auto* files = qobject_cast<QFileDialog*>(dialog);
      QVERIFY(files);
      filter = files->selectedNameFilter();
      files->reject();
    });
    action("Save As...")->trigger();
    QVERIFY2(filter.contains("*.ctab") && !filter.contains("*.cdt"), qPrintable(filter));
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
    // The toolbar's Undo stays short; the menu and the tooltip name the step.
    QAction* undo = nullptr;
    for (QAction* a : window_->actions())
      if (a->shortcuts().contains(QKeySequence(QKeySequence::Undo))) undo = a;
    QVERIFY(undo);
    auto* bar = window_->findChild<QToolBar*>("fileToolBar");
    auto* button = qobject_cast<QToolButton*>(bar->widgetForAction(undo));
    QVERIFY(button);
    QCOMPARE(button->text(), QString("Undo"));
    QVERIFY2(undo->text().contains("Copy") && undo->toolTip().contains("Copy"),
             qPrintable(undo->text() + " / " + undo->toolTip()));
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
    // The box says which table has the cells that "+N -M" count.
    QString legend;
    answerNextDialog([&legend](QWidget* box) {
      legend = static_cast<QMessageBox*>(box)->informativeText();
      static_cast<QMessageBox*>(box)->accept();
    });
    withTop->trigger();
    QVERIFY2(legend.contains("in table top that table bottom lacks"), qPrintable(legend));
    // The comparison belongs to the table shown (issue 19: it ended silently): another
    // tab has none of its own, and coming back takes it up against top as it is now.
    clickTab(0);
    QVERIFY(!window_->comparison()->active());
    paintStroke();  // top changes while bottom's comparison waits
    const ctab::ColorTable topNow = doc()->table();
    clickTab(1);
    QVERIFY(window_->comparison()->active());
    QCOMPARE(window_->comparison()->name(), QString("table top"));
    QVERIFY(window_->statusBar()->currentMessage().contains("compared with table top"));
    QCOMPARE(window_->comparison()->comparison().changes.size(),
             ctab::compareTables(doc()->table(), topNow).changes.size());
    QVERIFY(topNow != set_.tables[0].table);
    // Ending it on bottom ends it there only.
    window_->comparison()->clear();
    clickTab(0);
    clickTab(1);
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
    answerTableName("bottom");
    key(Qt::Key_T);  // Ctrl+T: Add Table
    QVERIFY(tabs()->isVisible());
    QCOMPARE(doc()->tableNames(), QStringList({"table1", "bottom"}));
    QCOMPARE(doc()->currentTable(), 1);
    QVERIFY(doc()->table() == ctab::ColorTable());
    QVERIFY(doc()->isModified());

    answerTableName("top");
    QTest::mouseDClick(tabs(), Qt::LeftButton, {}, tabs()->tabRect(0).center());
    QCOMPARE(tabs()->tabText(0), QString("top"));

    // Duplicate proposes a name; one the format refuses is explained and the dialog
    // stays open to mend it (issue 19: it started empty, and Enter closed it with an
    // error).
    bool refusedAndOpen = false;
    answerNextDialog([&refusedAndOpen](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("tableNameDialog"));
      auto* name = dialog->findChild<QLineEdit*>("tableName");
      QCOMPARE(name->text(), QString("bottom_copy"));
      name->setText("top");
      QTest::keyClick(name, Qt::Key_Return);
      auto* error = dialog->findChild<QLabel*>("tableNameError");
      refusedAndOpen = dialog->isVisible() && error->isVisible() &&
                       error->text().contains("two tables are called");
      static_cast<QDialog*>(dialog)->reject();
    });
    action("Duplicate Table...")->trigger();
    QVERIFY(refusedAndOpen);
    QCOMPARE(doc()->tableCount(), 2);
    answerTableName(QString());  // the proposal as it is
    action("Duplicate Table...")->trigger();
    QCOMPARE(doc()->tableNames(), QStringList({"top", "bottom", "bottom_copy"}));
    answerNextDialog([](QWidget* box) { static_cast<QMessageBox*>(box)->button(QMessageBox::Ok)->click(); });
    action("Remove Table")->trigger();
    clickTab(1);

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
    // Mapped, it comes in.
    ctab::ForeignClassMap goalAsOrange;
    goalAsOrange.pairs = {{"goal", "orange"}};
    QVERIFY(doc()->importDocument(other, "goal.ctab", goalAsOrange).ok());
    QVERIFY(doc()->table() == expected);
  }

  // Issue 19: another team's file with a class the set lacks ("no class pink") asks
  // which of the set's classes it becomes, or leaves it out, instead of refusing.
  void anImportIntoASetMapsTheClassesItLacks() {
    clickTab(1);
    ctab::TableDocument theirs;
    theirs.classes = ctab::ClassSet::fromList("orange,pink").value();
    fillBlock(theirs.table, 40, 8, 8, 1u << 1);   // pink
    fillBlock(theirs.table, 44, 20, 20, 1u << 0);  // orange
    const QString lut = dir_.filePath("nubots.lut");
    QVERIFY(ctab::saveTable(lut.toStdString(), theirs).ok());
    QStringList offered;
    answerFileDialogThen(lut, [&offered](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("importClassesDialog"));
      auto* pink = dialog->findChild<QComboBox*>("mapping_pink");
      QVERIFY(pink);
      for (int i = 0; i < pink->count(); ++i) offered << pink->itemText(i);
      pink->setCurrentText("red");
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    action("Import...")->trigger();
    QCOMPARE(offered.first(), QString("orange"));
    QCOMPARE(offered.last(), QString("(left out)"));
    ctab::ColorTable expected;
    fillBlock(expected, 40, 8, 8, 1u << 3);  // red, the set's fourth class
    fillBlock(expected, 44, 20, 20, 1u << 0);
    QVERIFY(doc()->table() == expected);
    QVERIFY(doc()->classes() == set_.classes);
    // Left out: only orange comes in.
    key(Qt::Key_Z);
    answerFileDialogThen(lut, [](QWidget* dialog) {
      dialog->findChild<QComboBox*>("mapping_pink")->setCurrentText("(left out)");
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    action("Import...")->trigger();
    ctab::ColorTable orangeOnly;
    fillBlock(orangeOnly, 44, 20, 20, 1u << 0);
    QVERIFY(doc()->table() == orangeOnly);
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
