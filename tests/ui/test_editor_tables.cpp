// A document of several tables (a .ctab set: one per camera), driven as a user
// drives it: the tables as tabs, each with its own undo history, frames and CDT mode;
// Save writing every table; tables added, renamed and removed; recovery holding every
// table. What crosses tables (copies, comparisons, class edits, imports) is in
// test_editor_across_tables.cpp.
#include "table_set_window_test.h"

using namespace studio;
using namespace studio::test;

class TestEditorTables : public TableSetWindowTest {
  Q_OBJECT
 private slots:
  void init() { openSet(); }
  void cleanup() { closeSet(); }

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
    answerNextDialog(
        [](QWidget* box) { static_cast<QMessageBox*>(box)->button(QMessageBox::Ok)->click(); });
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
