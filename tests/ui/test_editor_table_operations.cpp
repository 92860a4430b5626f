// Whole-table operations from the Table menu: grow, shrink and clear the brush's
// class, clear all; each equals the core's operation, says how many cells it
// changed, and undoes in one step.
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSet>
#include <QStatusBar>
#include <QUndoStack>

#include "ctab/class_copy.h"
#include "ctab/table_comparison.h"
#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "preview/comparison_preview.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"
#include "views/slice_overview.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

class TestEditorTableOperations : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;

  QAction* action(const QString& text) const {
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == text) return a;
    qFatal("no action %s", qPrintable(text));
  }
  // Triggers a menu action and checks it against the core's operation on a copy.
  void check(const QString& text, const std::function<ctab::ChangeList(ctab::ColorTable&)>& core) {
    const ctab::ColorTable before = window_->document()->table();
    ctab::ColorTable expected = before;
    const std::size_t changed = core(expected).size();
    QVERIFY2(changed > 0, qPrintable(text));
    action(text)->trigger();
    QVERIFY2(window_->document()->table() == expected, qPrintable(text));
    // The status bar says how many cells changed.
    QVERIFY2(window_->statusBar()->currentMessage().contains(QString::number(changed)),
             qPrintable(window_->statusBar()->currentMessage()));
    // One step back restores every cell.
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY2(window_->document()->table() == before, qPrintable(text));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY2(window_->document()->table() == expected, qPrintable(text));
  }

 private slots:
  void init() {
    isolateSettings();
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  void growShrinkAndClearTheBrushsClassAsTheCoreDoes() {
    QTest::keyClick(window_.get(), Qt::Key_6);  // green
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{1 << 5});
    check("Grow Class", [](ctab::ColorTable& t) { return t.grow(5); });
    check("Shrink Class", [](ctab::ColorTable& t) { return t.shrink(5); });
    check("Clear Class", [](ctab::ColorTable& t) { return t.clearEverywhere(1 << 5); });
    QTest::keyClick(window_.get(), Qt::Key_1);  // orange, which has ambiguous cells
    check("Grow Class", [](ctab::ColorTable& t) { return t.grow(0); });
    check("Clear Class", [](ctab::ColorTable& t) { return t.clearEverywhere(1); });
  }

  void clearAllMakesEveryCellNoneAndUndoes() {
    check("Clear All", [](ctab::ColorTable& t) {
      ctab::ChangeList c = ctab::diff(t, ctab::ColorTable());
      t.apply(c);
      return c;
    });
    action("Clear All")->trigger();
    QCOMPARE(ctab::computeStats(window_->document()->table()).none,
             std::uint32_t(ctab::kTableCells));
    // Clearing an empty table is no step in the history.
    const int steps = window_->document()->undoStack()->count();
    action("Clear All")->trigger();
    QCOMPARE(window_->document()->undoStack()->count(), steps);
  }

  void copyClassesFromAnotherTableByName() {
    // Another camera's table: the default with orange grown twice and green cleared.
    QTemporaryDir dir;
    auto other = ctab::loadTable(sourcePath("resources/default.ctab").toStdString());
    QVERIFY(other.ok());
    (void)other->table.grow(0);
    (void)other->table.grow(0);
    (void)other->table.clearEverywhere(1 << 5);
    const QString otherPath = dir.filePath("bottom.ctab");
    QVERIFY(ctab::saveTable(otherPath.toStdString(), other.value()).ok());
    const ctab::TableDocument before = window_->document()->content();
    auto expected =
        ctab::copyClasses(before, other.value(), {"orange"}, ctab::ClassCopyMode::Replace);
    QVERIFY(expected.ok());
    ctab::ColorTable want = before.table;
    want.apply(expected.value());
    // The file dialog, then the class dialog: orange only, replacing.
    answerNextDialog([otherPath](QWidget* modal) {
      auto* files = qobject_cast<QFileDialog*>(modal);
      QVERIFY(files);
      answerNextDialog(
          [](QWidget* d) {
            for (QCheckBox* box : d->findChildren<QCheckBox*>())
              box->setChecked(box->objectName() == "copy_orange");
            d->findChild<QRadioButton*>("copyReplace")->setChecked(true);
            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
          },
          files);
      acceptFileDialog(files, otherPath);
    });
    action("Copy Classes From...")->trigger();
    QVERIFY(window_->document()->table() == want);
    QVERIFY(window_->statusBar()->currentMessage().contains(QString::number(expected->size())));
    // Green was not chosen: this table's green is untouched.
    for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); i += 97)
      QCOMPARE(window_->document()->table().cell(i) & (1 << 5), before.table.cell(i) & (1 << 5));
    window_->activateWindow();  // as the window manager does when the dialogs close
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(window_->document()->table() == before.table);
  }

  void compareWithAnotherTableAsCtabDiffDoes() {
    QTemporaryDir dir;
    auto other = ctab::loadTable(sourcePath("resources/default.ctab").toStdString());
    QVERIFY(other.ok());
    (void)other->table.grow(0);
    (void)other->table.clearEverywhere(1 << 5);
    const QString otherPath = dir.filePath("other.ctab"), minePath = dir.filePath("mine.ctab");
    QVERIFY(ctab::saveTable(otherPath.toStdString(), other.value()).ok());
    QVERIFY(ctab::saveTable(minePath.toStdString(), window_->document()->content()).ok());
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    QString summary;
    answerNextDialog([otherPath, &summary](QWidget* modal) {
      auto* files = qobject_cast<QFileDialog*>(modal);
      QVERIFY(files);
      answerNextDialog(
          [&summary](QWidget* box) {
            summary = qobject_cast<QMessageBox*>(box)->text();
            box->close();
          },
          files);
      acceptFileDialog(files, otherPath);
    });
    action("Compare With...")->trigger();
    // The same report as ctab diff gives for the two files.
    QProcess diff;
    diff.start(QStringLiteral(CTAB_BINARY), {"diff", minePath, otherPath});
    QVERIFY(diff.waitForFinished(30000));
    QCOMPARE(diff.exitCode(), 1);
    QCOMPARE(summary, QString::fromUtf8(diff.readAllStandardOutput()));
    // The differing cells outlined in the slice, the changing pixels marked.
    const auto comparison = ctab::compareTables(window_->document()->table(), other->table);
    const auto& cells = window_->comparison()->differingCells();
    std::size_t outlined = 0;
    for (std::uint8_t c : cells)
      outlined += c;
    QCOMPARE(outlined, comparison.changes.size());
    const ctab::ClassImage mask = ctab::differingPixels(window_->frames()->current()->view(),
                                                        window_->document()->table(), other->table);
    const QImage marks = window_->imageArea()->primary()->marks();
    QCOMPARE(marks.size(), QSize(mask.width, mask.height));
    int marked = 0;
    for (int y = 0; y < mask.height; ++y)
      for (int x = 0; x < mask.width; ++x) {
        QCOMPARE(qAlpha(marks.pixel(x, y)) > 0, mask.at(x, y) != 0);
        marked += mask.at(x, y);
      }
    QVERIFY(marked > 100);  // the field's green differs
    // It follows edits, and ends.
    action("Clear All")->trigger();
    QVERIFY(window_->comparison()->summary() != summary);
    action("End Comparison")->trigger();
    QVERIFY(window_->imageArea()->primary()->marks().isNull());
  }

  void theOverviewShowsEveryLevelAndOpensOneOnAClick() {
    auto* dock = window_->findChild<QDockWidget*>("overviewDock");
    QVERIFY(dock);
    dock->raise();
    settle(*window_);
    SliceOverview* overview = window_->overview();
    QVERIFY(overview->isVisible());
    // Each tile is its level's cells in their class colours (Cr upwards).
    const ctab::ColorTable& table = window_->document()->table();
    for (int level : {10, 30, 45})
      for (int cb = 0; cb < 64; cb += 9)
        for (int cr = 0; cr < 64; cr += 7) {
          const ctab::ClassBits cell = table.cell(ctab::CellCoord{level, cb, cr});
          const QRgb shown = overview->tile(level).pixel(cb, 63 - cr);
          QCOMPARE(qAlpha(shown) > 0, cell != 0);
        }
    // A click on level 40 opens it in the colour-space view.
    QTest::mouseClick(overview, Qt::LeftButton, Qt::NoModifier, overview->tileRect(40).center());
    settle(*window_);
    QCOMPARE(window_->slicePanel()->level(), 40);
    QVERIFY(window_->slicePanel()->isVisible());
    // It follows edits.
    action("Clear All")->trigger();
    for (int cb = 0; cb < 64; cb += 5)
      QCOMPARE(qAlpha(overview->tile(30).pixel(cb, 20)), 0);
  }

  void theTableMenuListsTheOperations() {
    QMenu* table = nullptr;
    for (QAction* m : window_->menuBar()->actions())
      if (QString(m->text()).remove('&') == "Table") table = m->menu();
    QVERIFY(table);
    QStringList names;
    for (QAction* a : table->actions())
      if (!a->isSeparator()) names << QString(a->text()).remove('&');
    QCOMPARE(names,
             QStringList({"Classes...", "CDT Mode", "Calibrate From Clicks", "Accept Calibration",
                          "Leave Calibrate Mode", "Merge Calibration Into Table",
                          "Learn From Labelled Frames...", "Grow Class", "Shrink Class", "Clear Class",
                          "Clear All", "Copy Classes From...", "Copy Classes From Table",
                          "Compare With...", "Compare With Table", "End Comparison", "Add Table...",
                          "Duplicate Table...", "Rename Table...", "Remove Table", "Next Table",
                          "Previous Table"}));
    for (QAction* a : table->actions())
      if (!a->isSeparator()) QVERIFY(!a->toolTip().isEmpty());
    // In every menu each mnemonic opens one item: a letter used twice only cycles.
    for (QAction* m : window_->menuBar()->actions()) {
      QSet<QChar> mnemonics;
      for (QAction* a : m->menu()->actions()) {
        const int amp = a->text().indexOf('&');
        if (a->isSeparator() || amp < 0) continue;
        const QChar letter = a->text().at(amp + 1).toLower();
        QVERIFY2(!mnemonics.contains(letter), qPrintable(m->text() + ": " + a->text()));
        mnemonics.insert(letter);
      }
    }
  }
};

QTEST_MAIN(TestEditorTableOperations)
#include "test_editor_table_operations.moc"
