// The class editor driven through its dialog: remove and reorder on a table with
// ambiguous cells against a slow per-cell reference that works on class names, undo
// exact; names refused with a reason; at most eight; palette, keys and brush follow.
#include <random>
#include <set>

#include <QAction>
#include <QColorDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>

#include "ctab/table_io.h"

#include "class_names.h"
#include "dialogs/class_editor_dialog.h"
#include "document/editor_document.h"
#include "panels/class_palette.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"

using namespace studio;
using namespace studio::test;

using ctab::test::classNamesOf;

class TestEditorClasses : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;
  ctab::TableDocument original_;

  EditorDocument* doc() const { return window_->document(); }
  ClassEditorDialog* editor() const {
    return window_->findChild<ClassEditorDialog*>("classEditor");
  }
  QPushButton* button(const char* name) const { return editor()->findChild<QPushButton*>(name); }
  QAction* action(const QString& text) const {
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == text) return a;
    qFatal("no action %s", qPrintable(text));
  }

  // Every cell holds the classes (by name) it held at the start, less `removed`.
  void expectNamesKept(const std::string& removed) {
    const ctab::ClassSet& now = doc()->classes();
    for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); ++i) {
      std::set<std::string> expected = classNamesOf(original_.table.cell(i), original_.classes);
      expected.erase(removed);
      if (classNamesOf(doc()->table().cell(i), now) != expected)
        QFAIL(qPrintable(QString("cell %1 holds %2")
                             .arg(i)
                             .arg(QString::fromStdString(now.describe(doc()->table().cell(i))))));
    }
  }
  void expectOriginal() {
    QVERIFY(doc()->classes() == original_.classes);
    QVERIFY(doc()->table() == original_.table);
  }
  void undo() {
    window_->activateWindow();
    QTRY_VERIFY(QApplication::activeWindow() == window_.get());
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  }

 private slots:
  void init() {
    isolateSettings();
    // The default table plus random ambiguous sets of every size.
    auto loaded = ctab::loadTable(sourcePath("resources/default.ctab").toStdString());
    QVERIFY(loaded.ok());
    original_ = loaded.value();
    std::mt19937 rng(21);
    for (int n = 0; n < 4000; ++n)
      (void)original_.table.setCell(rng() % ctab::kTableCells, ctab::ClassBits(rng() & 0x7f));
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    doc()->reset(original_);
    QTest::keyClick(window_.get(), Qt::Key_L, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(editor() && editor()->isVisible());
    QCOMPARE(editor()->table()->rowCount(), 7);
  }
  void cleanup() {
    doc()->undoStack()->setClean();
    window_.reset();
  }

  void removingAClassClearsItsBitAndUndoRestoresEveryCell() {
    editor()->selectBit(3);  // red, a member of many ambiguous sets
    QPointer<QTimer> answer = answerNextDialog([](QWidget* box) {
      QVERIFY(box->objectName() == "removeClassBox");
      QVERIFY(static_cast<QMessageBox*>(box)->text().contains("red"));
      static_cast<QMessageBox*>(box)->button(QMessageBox::Yes)->click();
    });
    QTest::mouseClick(button("removeClass"), Qt::LeftButton);
    QCOMPARE(doc()->classes().size(), 6);
    QVERIFY(!doc()->classes().indexOf("red"));
    QCOMPARE(editor()->table()->rowCount(), 6);
    expectNamesKept("red");
    QCOMPARE(doc()->undoStack()->count(), 1);
    undo();
    expectOriginal();
  }

  void reorderingPermutesEveryCellsBits() {
    editor()->selectBit(0);  // orange down two places, then white up one
    QTest::mouseClick(button("moveClassDown"), Qt::LeftButton);
    QTest::mouseClick(button("moveClassDown"), Qt::LeftButton);
    editor()->selectBit(6);
    QTest::mouseClick(button("moveClassUp"), Qt::LeftButton);
    QCOMPARE(QString::fromStdString(doc()->classes().describe(doc()->classes().validBits())),
             QString("yellow|skyblue|orange|red|blue|white|green"));
    expectNamesKept("");
    QCOMPARE(doc()->undoStack()->count(), 3);
    undo();
    undo();
    undo();
    expectOriginal();
  }

  void theBrushKeysAndPaletteFollowTheirClass() {
    QTest::keyClick(window_.get(), Qt::Key_1);  // orange
    editor()->selectBit(0);
    QTest::mouseClick(button("moveClassDown"), Qt::LeftButton);  // orange is now key 2
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{2});
    QCOMPARE(QString(action("Class 2: orange")->text()).remove('&'), QString("Class 2: orange"));
    auto* palette = window_->findChild<ClassPalette*>();
    QCOMPARE(palette->button(1)->text(), QString("2 orange"));
    // Removing a class takes its key away.
    editor()->selectBit(6);
    QPointer<QTimer> answer = answerNextDialog(
        [](QWidget* box) { static_cast<QMessageBox*>(box)->button(QMessageBox::Yes)->click(); });
    QTest::mouseClick(button("removeClass"), Qt::LeftButton);
    QVERIFY(!action("Class 7")->isEnabled());
    undo();
    QVERIFY(action("Class 7: white")->isEnabled());
    undo();
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{1});  // back to bit 0 with orange
  }

  void namesAreValidatedInPlace() {
    QTableWidget* table = editor()->table();
    editor()->selectBit(0);
    editor()->activateWindow();
    QTRY_VERIFY(QApplication::activeWindow() == editor());
    auto rename = [&](const QString& text) {
      table->setCurrentCell(0, 1);
      table->setFocus();
      QTest::keyClick(table, Qt::Key_F2);
      auto* line = qobject_cast<QLineEdit*>(QApplication::focusWidget());
      QVERIFY(line);
      line->selectAll();
      QTest::keyClicks(line, text);
      QTest::keyClick(line, Qt::Key_Return);
      QTRY_VERIFY(!qobject_cast<QLineEdit*>(QApplication::focusWidget()));  // committed
      QVERIFY(editor()->isVisible());  // Return renames, it does not close the editor
    };
    auto* problem = editor()->findChild<QLabel*>("classProblem");
    for (const QString& bad :
         {QString("red"), QString("red|orange"), QString("a,b"), QString("two words")}) {
      rename(bad);
      QVERIFY2(!problem->text().isEmpty(), qPrintable(bad));
      QCOMPARE(doc()->classes().at(0).name, std::string("orange"));
      QCOMPARE(table->item(0, 1)->text(), QString("orange"));
      QCOMPARE(doc()->undoStack()->count(), 0);
    }
    rename("ball");
    QVERIFY(problem->text().isEmpty());
    QCOMPARE(doc()->classes().at(0).name, std::string("ball"));
    QVERIFY(doc()->table() == original_.table);
    QVERIFY(action("Class 1: ball")->isEnabled());
    undo();
    expectOriginal();
  }

  void atMostEightClassesAndANewOneIsEmpty() {
    QPointer<QTimer> answer = answerNextDialog([](QWidget* w) {
      auto* dialog = qobject_cast<QInputDialog*>(w);
      QVERIFY(dialog);
      dialog->setTextValue("pink");
      dialog->accept();
    });
    QTest::mouseClick(button("addClass"), Qt::LeftButton);
    QCOMPARE(doc()->classes().size(), 8);
    QCOMPARE(doc()->classes().at(7).name, std::string("pink"));
    QVERIFY(doc()->table() == original_.table);
    QVERIFY(!button("addClass")->isEnabled());
    QVERIFY(action("Class 8: pink")->isEnabled());
    editor()->addNamed("purple");  // a ninth, past the disabled button
    QCOMPARE(doc()->classes().size(), 8);
    QVERIFY(editor()->findChild<QLabel*>("classProblem")->text().contains("at most 8"));
    undo();
    expectOriginal();
  }

  void recolouringChangesTheDisplayColourOnly() {
    editor()->selectBit(5);
    QPointer<QTimer> answer = answerNextDialog([](QWidget* w) {
      auto* dialog = qobject_cast<QColorDialog*>(w);
      QVERIFY(dialog);
      dialog->setCurrentColor(QColor(10, 200, 30));
      dialog->accept();
    });
    QTest::mouseClick(button("recolourClass"), Qt::LeftButton);
    QCOMPARE(doc()->classes().at(5).color, (ctab::Rgb{10, 200, 30}));
    QVERIFY(doc()->table() == original_.table);
    undo();
    expectOriginal();
  }
};

QTEST_MAIN(TestEditorClasses)
#include "test_editor_classes.moc"
