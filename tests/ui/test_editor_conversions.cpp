// Another team's formats through the editor's Import and Export, as a user meets
// them: the conversion dialog shows the policies a conversion needs and what they
// decide, the choice made there is the one used, and a class of ours the format lacks
// is mapped there (by hand or from a class-map file) instead of ending the export.
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QUndoStack>

#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "studio_test_support.h"

using namespace studio;
using namespace studio::test;

class TestEditorConversions : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  // Opens a table of orange (cell 7) and goal (cell 9), a class NUbots lacks.
  void openGoalTable() {
    ctab::TableDocument doc{
        ctab::ClassSet::fromNames({"orange", "goal"}).value(), ctab::ColorTable(), {}};
    (void)doc.table.setCell(7, 0b01);
    (void)doc.table.setCell(9, 0b10);  // goal: NUbots has no such class
    const QString source = dir_.filePath("goal.ctab");
    QVERIFY(ctab::saveTable(source.toStdString(), doc).ok());
    QVERIFY(window_->openTable(source));
  }

 private slots:
  void init() {
    isolateSettings();
    QSettings().clear();
    QVERIFY(dir_.isValid());
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  // Another team's format through the dialogs: the policies and what they decide are
  // shown before anything is written, Cancel writes nothing, a policy chosen there is
  // the one the file is written with, and the file reads back.
  void exportToAnotherTeamsFormatShowsTheReportFirst() {
    ctab::TableDocument doc{
        ctab::ClassSet::fromNames({"orange", "red", "yellow"}).value(), ctab::ColorTable(), {}};
    (void)doc.table.setCell(1, 0b011);  // orange|red: NUbots' pink_orange
    (void)doc.table.setCell(3, 0b110);  // red|yellow: no NUbots code, a policy decides
    (void)doc.table.setCell(5, 0b100);
    const QString source = dir_.filePath("mixed.ctab");
    QVERIFY(ctab::saveTable(source.toStdString(), doc).ok());
    QVERIFY(window_->openTable(source));
    const QString lut = dir_.filePath("nubots.lut");
    QString shown;
    answerFileDialogThen(lut, [&](QWidget* box) {
      QCOMPARE(box->objectName(), QString("conversionDialog"));
      shown = box->findChild<QLabel*>("conversionReport")->text();
      QVERIFY(box->findChild<QListWidget*>("priorityList"));
      QVERIFY(!box->findChild<QComboBox*>("yMergePolicy"));  // only what NUbots needs
      box->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Cancel)->click();
    });
    pressKey(window_.get(), Qt::Key_E, Qt::ControlModifier);
    QVERIFY2(shown.contains("--priority decided 1 cell"), qPrintable(shown));
    QVERIFY(!QFileInfo::exists(lut));

    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    answerFileDialogThen(lut, [](QWidget* box) {
      // Yellow before red: the red|yellow cell goes to yellow.
      auto* priority = box->findChild<QListWidget*>("priorityList");
      QVERIFY(priority);
      QCOMPARE(priority->item(2)->text(), QString("yellow"));
      priority->model()->moveRow(QModelIndex(), 2, QModelIndex(), 0);
      QCOMPARE(priority->item(0)->text(), QString("yellow"));
      auto* report = box->findChild<QLabel*>("conversionReport");
      report->clear();
      QTRY_VERIFY(report->text().contains("--priority decided 1 cell"));
      box->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    pressKey(window_.get(), Qt::Key_E, Qt::ControlModifier);
    QVERIFY(QFileInfo::exists(lut));
    auto back = ctab::loadTable(lut.toStdString());
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QCOMPARE(QString::fromStdString(back->classes.describe(back->table.cell(1))),
             QString("pink|orange"));
    QCOMPARE(QString::fromStdString(back->classes.describe(back->table.cell(3))),
             QString("yellow"));

    // Imported through the dialog: exact, so no question; one undo step.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    pressKey(window_.get(), Qt::Key_N, Qt::ControlModifier);
    answerFileDialog(lut);
    pressKey(window_.get(), Qt::Key_I, Qt::ControlModifier);
    QVERIFY(window_->document()->table() == back->table);
    QVERIFY(window_->document()->classes() == back->classes);
  }

  // A 128-level table through Import: the merge policy is chosen in the question,
  // the count follows the choice, and the import uses it.
  void importChoosesTheMergePolicy() {
    // NUbots' 2 MiB .lut: of the 8 sub-cells of our cell (Y 100, Cb 120, Cr 200), five
    // orange (6) and three yellow (8).
    QByteArray lut(2097152, 0);
    const int subs[] = {826980, 826981, 827108, 827109, 843364, 843365, 843492, 843493};
    for (int i = 0; i < 8; ++i)
      lut[subs[i]] = char(i < 5 ? 6 : 8);
    const QString path = dir_.filePath("disagree.lut");
    writeBytes(path, lut);
    const std::uint32_t cell = ctab::cellIndex(100, 120, 200);
    const ctab::ColorTable before = window_->document()->table();
    answerFileDialogThen(path, [](QWidget* box) {
      QCOMPARE(box->objectName(), QString("conversionDialog"));
      auto* merge = box->findChild<QComboBox*>("mergePolicy");
      QVERIFY(merge);
      QVERIFY(!box->findChild<QListWidget*>("priorityList"));
      auto* report = box->findChild<QLabel*>("conversionReport");
      QVERIFY(report->text().contains("--merge union decided 1 cell"));
      merge->setCurrentIndex(1);
      QTRY_VERIFY(report->text().contains("--merge majority decided 1 cell"));
      box->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    pressKey(window_.get(), Qt::Key_I, Qt::ControlModifier);
    QVERIFY(window_->document()->table() != before);
    QCOMPARE(QString::fromStdString(
                 window_->document()->classes().describe(window_->document()->table().cell(cell))),
             QString("orange"));
  }

  // A class of ours that another team's format lacks is mapped in the question, not
  // a dead end: left out by default, written as the class chosen.
  void exportMapsAClassTheFormatLacks() {
    openGoalTable();
    const QString lut = dir_.filePath("goal.lut");
    answerFileDialogThen(lut, [](QWidget* box) {
      QCOMPARE(box->objectName(), QString("conversionDialog"));
      auto* goal = box->findChild<QComboBox*>("mapping_goal");
      auto* orange = box->findChild<QComboBox*>("mapping_orange");
      QVERIFY(goal && orange);
      QCOMPARE(orange->currentText(), QString("orange"));
      QCOMPARE(goal->currentText(), QString("(left out)"));
      goal->setCurrentIndex(goal->findText("yellow"));
      auto* ok = box->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
      QTRY_VERIFY(ok->isEnabled());
      // Every class across the boundary is a line of the report (issue 20).
      auto* report = box->findChild<QLabel*>("conversionReport");
      QTRY_VERIFY2(report->text().contains("goal -> NUbots .lut's yellow"),
                   qPrintable(report->text()));
      QVERIFY(report->text().contains("orange -> NUbots .lut's orange"));
      ok->click();
    });
    pressKey(window_.get(), Qt::Key_E, Qt::ControlModifier);
    auto back = ctab::loadTable(lut.toStdString());
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QCOMPARE(QString::fromStdString(back->classes.describe(back->table.cell(7))),
             QString("orange"));
    QCOMPARE(QString::fromStdString(back->classes.describe(back->table.cell(9))),
             QString("yellow"));
  }

  // The same through a class-map file, as ctab convert --class-map reads it.
  void exportTakesAClassMapFile() {
    openGoalTable();
    const QString map = dir_.filePath("nubots.map");
    writeBytes(map, "# our goal is their blue\nblue = goal\n");
    const QString lut = dir_.filePath("mapped.lut");
    answerFileDialogThen(lut, [map](QWidget* box) {
      auto* goal = box->findChild<QComboBox*>("mapping_goal");
      auto* load = box->findChild<QPushButton*>("loadClassMap");
      QVERIFY(goal && load);
      answerNextDialog(
          [map](QWidget* modal) {
            auto* dialog = qobject_cast<QFileDialog*>(modal);
            QVERIFY(dialog);
            acceptFileDialog(dialog, map);
          },
          box);
      load->click();
      QCOMPARE(goal->currentText(), QString("blue"));
      box->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    pressKey(window_.get(), Qt::Key_E, Qt::ControlModifier);
    auto back = ctab::loadTable(lut.toStdString());
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().message.c_str());
    QCOMPARE(QString::fromStdString(back->classes.describe(back->table.cell(9))), QString("blue"));
  }
};

QTEST_MAIN(TestEditorConversions)
#include "test_editor_conversions.moc"
