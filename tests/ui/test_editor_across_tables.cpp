// What crosses the tables of a set, driven as a user drives it: copying classes from
// another table and comparing two of them; class edits changing every table and
// undone together; imports keeping the set's classes or mapping those it lacks.
#include "table_set_window_test.h"

using namespace studio;
using namespace studio::test;

class TestEditorAcrossTables : public TableSetWindowTest {
  Q_OBJECT
 private slots:
  void init() { openSet(); }
  void cleanup() { closeSet(); }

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
    fillBlock(theirs.table, 40, 8, 8, 1u << 1);    // pink
    fillBlock(theirs.table, 44, 20, 20, 1u << 0);  // orange
    const QString lut = dir_.filePath("nubots.lut");
    QVERIFY(ctab::saveTable(lut.toStdString(), theirs).ok());
    QStringList offered;
    answerFileDialogThen(lut, [&offered](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("importClassesDialog"));
      auto* pink = dialog->findChild<QComboBox*>("mapping_pink");
      QVERIFY(pink);
      for (int i = 0; i < pink->count(); ++i)
        offered << pink->itemText(i);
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
};

QTEST_MAIN(TestEditorAcrossTables)
#include "test_editor_across_tables.moc"
