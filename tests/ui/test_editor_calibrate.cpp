// The calibrate mode and learning from labelled frames (issue 22), driven as a user
// drives them: clicks become samples and markers, the table follows live from the
// core, a marker is removed, Accept is one undo step that gives the table back
// exactly, leaving the mode changes nothing, the clicks are saved and reopened.
#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>

#include "ctab/autocalibration.h"
#include "ctab/calibration_sim.h"
#include "ctab/click_samples.h"
#include "ctab/image_io.h"
#include "ctab/table_io.h"

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "document/frame_library.h"
#include "flows/calibration_flow.h"
#include "panels/class_palette.h"
#include "panels/samples_panel.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "tools/calibrate_tool.h"
#include "views/slice_canvas.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

class TestEditorCalibrate : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  ImageCanvas* canvas() const { return window_->imageArea()->primary(); }
  EditorDocument* doc() const { return window_->document(); }
  void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::keyClick(window_.get(), k, m);
  }
  void clickAt(int x, int y, Qt::KeyboardModifiers m = Qt::NoModifier,
               Qt::MouseButton b = Qt::LeftButton) {
    QTest::mouseClick(canvas(), b, m, viewPoint(canvas(), x, y));
    settle(*window_);
  }
  std::vector<ctab::ColourSample> samples() const { return ctab::samplesOfClicks(doc()->clicks()); }
  // The current frame's classes under a table, pixel by pixel.
  ctab::ClassImage classesOfFrame(const ctab::ColorTable& table) const {
    const ctab::ImageView view = window_->frames()->current()->view();
    ctab::ClassImage image(view.width, view.height);
    for (int y = 0; y < view.height; ++y)
      for (int x = 0; x < view.width; ++x) {
        std::uint8_t p[3];
        ctab::pixelAt(view, x, y, p);
        image.at(x, y) = table.classify(p[0], p[1], p[2]);
      }
    return image;
  }

 private slots:
  void init() {
    window_ = freshMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    canvas()->setFocus();
  }
  void cleanup() {
    doc()->reset();
    window_.reset();
  }

  void clicksTeachTheTableLiveAndAcceptIsOneUndo() {
    const ctab::ColorTable before = doc()->content().table;
    key(Qt::Key_C);
    QVERIFY(window_->calibration()->active());
    key(Qt::Key_1);  // orange: the ball
    clickAt(66, 139);
    QCOMPARE(doc()->clicks().size(), std::size_t(1));
    QCOMPARE(doc()->clicks()[0].classBit, 0);
    QVERIFY(!doc()->clicks()[0].colours.empty());
    key(Qt::Key_6);  // green: the field
    clickAt(100, 200);
    clickAt(250, 215, Qt::ShiftModifier);  // the field as none, then removed again
    QCOMPARE(doc()->clicks().back().classBit, ctab::kNoClass);
    clickAt(250, 215, Qt::NoModifier, Qt::RightButton);
    QCOMPARE(doc()->clicks().size(), std::size_t(2));
    // The views show what the core builds from the clicks; the table's own cells wait.
    const ctab::ColorTable expected = ctab::autocalibrate(samples(), ctab::AutocalOptions{});
    QVERIFY(doc()->table() == expected);
    QVERIFY(doc()->content().table == before);
    const ctab::ClassBits atBall = window_->preview()->resolvedClasses().at(66, 139);
    QCOMPARE(atBall, ctab::ClassBits(1));
    // The palette gives each taught class its teach quality.
    auto* green = window_->findChild<QToolButton*>("classButton6");
    QVERIFY2(green->text().contains(QRegularExpression("6 green  \\d+%")),
             qPrintable(green->text()));
    QVERIFY(green->toolTip().contains("Teach quality"));
    // Accept: one step; undo gives the table back exactly, redo the calibration.
    const int steps = doc()->undoStack()->count();
    key(Qt::Key_Return, Qt::ControlModifier);
    QVERIFY(window_->calibration()->active());  // the mode stays: C or Esc leaves it
    QVERIFY(doc()->content().table == expected);
    QCOMPARE(doc()->undoStack()->count(), steps + 1);
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->content().table == before);
    QVERIFY(doc()->table() == expected);  // still calibrating: the clicks' table is shown
    key(Qt::Key_Escape);
    QVERIFY(doc()->table() == before);
    QCOMPARE(doc()->clicks().size(), std::size_t(2));  // the clicks stay for tomorrow
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(doc()->table() == expected);
  }

  void aMergeKeepsTheTablesCellsWhereTheClicksLeaveNone() {
    const ctab::ColorTable before = doc()->content().table;
    QAction* merge = nullptr;
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == "Merge Calibration Into Table") merge = a;
    QVERIFY(merge);
    merge->setChecked(true);
    key(Qt::Key_C);
    key(Qt::Key_4);  // red over the field: the clicked cells change, the rest stay
    clickAt(100, 200);
    const ctab::ColorTable expected =
        ctab::mergeCalibration(ctab::autocalibrate(samples(), ctab::AutocalOptions{}), before);
    QVERIFY(doc()->table() == expected);
    QVERIFY(expected != before);
    key(Qt::Key_Return, Qt::ControlModifier);
    QVERIFY(doc()->content().table == expected);
    const ctab::TableStats kept = ctab::computeStats(expected);
    QVERIFY(kept.none <
            ctab::computeStats(ctab::autocalibrate(samples(), ctab::AutocalOptions{})).none);
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->content().table == before);
    merge->setChecked(false);
  }

  void leavingTheModeChangesNothing() {
    const ctab::ColorTable before = doc()->content().table;
    key(Qt::Key_C);
    key(Qt::Key_4);
    clickAt(100, 200);
    QVERIFY(doc()->table() != before);  // shown while calibrating
    key(Qt::Key_C);                     // left without accepting
    QVERIFY(!window_->calibration()->active());
    QVERIFY(doc()->table() == before);
    QVERIFY(doc()->content().table == before);
    // The brush paints again once the mode is left.
    auto* orange = window_->findChild<QToolButton*>("classButton1");
    QVERIFY(!orange->text().contains("  "));
  }

  void theClicksAreSavedAndReopened() {
    key(Qt::Key_C);
    key(Qt::Key_1);
    clickAt(66, 139);
    key(Qt::Key_6);
    clickAt(100, 200);
    const auto clicks = doc()->clicks();
    const ctab::ColorTable candidate = doc()->table();
    key(Qt::Key_C);
    const QString path = dir_.filePath("calibrated.ctab");
    QVERIFY(doc()->saveAs(path).ok());
    QVERIFY(window_->openTable(path));
    QVERIFY(doc()->clicks() == clicks);
    // A table loaded by ctab carries them too.
    auto loaded = ctab::loadTable(path.toStdString());
    QVERIFY(loaded.ok());
    QVERIFY(loaded->clicks == clicks);
    key(Qt::Key_C);  // the calibration goes on where it was
    QVERIFY(doc()->table() == candidate);
    // The clicks panel lists them and removes one.
    auto* list = window_->findChild<QListWidget*>("samplesList");
    QCOMPARE(list->count(), 2);
    QVERIFY(list->item(0)->text().startsWith("green"));  // newest first
    QVERIFY(list->item(1)->text().startsWith("orange"));
    list->setCurrentRow(1);
    window_->findChild<QPushButton*>("removeSample")->click();
    QCOMPARE(doc()->clicks().size(), std::size_t(1));
    QCOMPARE(doc()->clicks()[0].classBit, 5);
    key(Qt::Key_C);
  }

  // Issue 29, item 1: Accept keeps the mode (a click after it teaches, it does not
  // paint), the canvas says what a click teaches, and C or Esc leaves.
  void acceptKeepsTheModeAndTheCanvasSaysWhatAClickTeaches() {
    key(Qt::Key_C);
    key(Qt::Key_6);  // green
    QCOMPARE(canvas()->cursor().shape(), Qt::PointingHandCursor);
    QVERIFY2(window_->calibrateTool()->banner().startsWith("Calibrating: click teaches green"),
             qPrintable(window_->calibrateTool()->banner()));
    clickAt(100, 200);
    key(Qt::Key_Return, Qt::ControlModifier);
    QVERIFY(window_->calibration()->active());
    QVERIFY(window_->statusBar()->currentMessage().contains("still calibrating"));
    const ctab::ColorTable accepted = doc()->content().table;
    const int steps = doc()->undoStack()->count();
    key(Qt::Key_1);  // orange: the ball, as a click, not a brush stroke
    clickAt(66, 139);
    QCOMPARE(doc()->clicks().size(), std::size_t(2));
    QVERIFY(doc()->content().table == accepted);       // no cell painted
    QCOMPARE(doc()->undoStack()->count(), steps + 1);  // the click, not a stroke
    QVERIFY(window_->calibrateTool()->banner().contains("teaches orange"));
    key(Qt::Key_Escape);
    QVERIFY(!window_->calibration()->active());
    QCOMPARE(canvas()->cursor().shape(), Qt::CrossCursor);
    QVERIFY(doc()->content().table == accepted);
  }

  // Item 2: while hovering, the pixels whose class the click would change are known
  // before it (and tinted); after it, the status line says how many and what share.
  void hoverShowsWhatAClickWouldChangeAndTheStatusSaysIt() {
    key(Qt::Key_C);
    key(Qt::Key_1);
    clickAt(66, 139);
    key(Qt::Key_6);
    const ctab::ClassImage before = classesOfFrame(doc()->table());
    // A hover as mouse tracking delivers it (QTest::mouseMove warps X11's pointer, late).
    moveWithButton(canvas(), viewPoint(canvas(), 100, 200), Qt::NoButton);
    const ctab::ClickEffect hovered = window_->calibrateTool()->hoverEffect();
    QVERIFY(!hovered.pixels.empty());
    clickAt(100, 200);
    const ctab::ClassImage after = classesOfFrame(doc()->table());
    ctab::PixelMask changed(0, 0, after.width, after.height);
    for (int y = 0; y < after.height; ++y)
      for (int x = 0; x < after.width; ++x)
        if (before.at(x, y) != after.at(x, y)) changed.insert(x, y);
    QVERIFY(hovered.pixels == changed);
    const QString said = window_->statusBar()->currentMessage();
    QVERIFY2(said.startsWith(QString("Click taught green: %1 cells, ").arg(hovered.cells.size())),
             qPrintable(said));
    QVERIFY2(said.contains(" of the frame changed"), qPrintable(said));
    // Item 7: the same click again changes no cell, and says so.
    clickAt(100, 200);
    QCOMPARE(window_->statusBar()->currentMessage(),
             QString("No cell changed: the clicked colours already hold green"));
    key(Qt::Key_C);
  }

  // Item 6: a click's radius is its own; the brush keeps its size.
  void clicksHaveARadiusOfTheirOwn() {
    auto* radius = window_->findChild<QSpinBox*>("imageRadius");
    window_->brush()->setImageRadius(15);
    key(Qt::Key_C);
    QCOMPARE(radius->value(), 3);
    window_->brush()->setImageRadius(8);
    QVERIFY(window_->calibrateTool()->banner().contains("(8 px)"));
    key(Qt::Key_6);
    clickAt(100, 200);
    QCOMPARE(doc()->clicks().back().radius, 8.0);
    key(Qt::Key_C);
    QCOMPARE(radius->value(), 15);
    key(Qt::Key_C);
    QCOMPARE(radius->value(), 8);
    key(Qt::Key_C);
  }

  // Item 3: the saved clicks replay from the shell to the table the editor accepted,
  // bit for bit, Shift+clicks (none) and merging included.
  void theCliReplaysTheSavedClicksToTheAcceptedTable() {
    for (bool merge : {false, true}) {
      window_->editorActions()->mergeCalibration->setChecked(merge);
      key(Qt::Key_C);
      key(Qt::Key_1);
      clickAt(66, 139);
      key(Qt::Key_6);
      clickAt(100, 200);
      clickAt(250, 215, Qt::ShiftModifier);
      key(Qt::Key_Return, Qt::ControlModifier);
      const QString saved = dir_.filePath(merge ? "merged.ctab" : "clicked.ctab");
      QVERIFY(doc()->saveAs(saved).ok());
      const QString replayed = dir_.filePath("replayed.ctab");
      QProcess ctab;
      QStringList args{"autocal", "--samples", saved, "--out", replayed};
      if (merge) {
        // The merge is into the table as it was before Accept: the one before this step.
        key(Qt::Key_Z, Qt::ControlModifier);
        const QString base = dir_.filePath("base.ctab");
        QVERIFY(doc()->saveAs(base).ok());
        key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        args = QStringList{"autocal", "--samples", base, "--out", replayed, "--merge"};
      }
      ctab.start(CTAB_BINARY, args);
      QVERIFY(ctab.waitForFinished(60000));
      QCOMPARE(ctab.exitCode(), 0);
      auto cli = ctab::loadTable(replayed.toStdString());
      QVERIFY(cli.ok());
      QVERIFY(cli->table == doc()->content().table);
      key(Qt::Key_Escape);
      doc()->reset();
      QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
      window_->openFrames({sourcePath("sample_images/scene_001.png")});
      settle(*window_);
    }
    window_->editorActions()->mergeCalibration->setChecked(false);
  }

  // Item 7 for the brush: a dab onto cells that already hold the class says so.
  void aDabThatChangesNoCellSaysSo() {
    key(Qt::Key_1);
    drag(canvas(), {viewPoint(canvas(), 100, 200), viewPoint(canvas(), 101, 200)});
    settle(*window_);
    drag(canvas(), {viewPoint(canvas(), 100, 200), viewPoint(canvas(), 101, 200)});
    settle(*window_);
    QCOMPARE(window_->statusBar()->currentMessage(),
             QString("No cell changed: they already hold orange"));
    // And in the colour-space slice: a stroke, then the same again, then a rectangle
    // of cells that the eraser finds empty.
    window_->statusBar()->clearMessage();
    SliceCanvas* slice = window_->slicePanel()->canvas();
    window_->slicePanel()->setLevel(5);
    const QPoint from = slice->cellRect(10, 40).center().toPoint(),
                 to = slice->cellRect(12, 40).center().toPoint();
    drag(slice, {from, to});
    settle(*window_);
    QCOMPARE(window_->statusBar()->currentMessage(), QString());  // it changed cells
    drag(slice, {from, to});
    settle(*window_);
    QCOMPARE(window_->statusBar()->currentMessage(),
             QString("No cell changed: they already hold orange"));
    key(Qt::Key_E);  // the eraser
    window_->statusBar()->clearMessage();
    drag(slice,
         {slice->cellRect(50, 2).center().toPoint(), slice->cellRect(52, 3).center().toPoint()},
         Qt::ShiftModifier);
    settle(*window_);
    QCOMPARE(window_->statusBar()->currentMessage(),
             QString("No cell changed: they are already none"));
  }

  // Item 4: a calibration goes on on another laptop: frames found where the table
  // says (relative), else by name among the open frames; missing ones are listed.
  void clicksFindTheirFramesWhenTheFolderMoves() {
    const QString a = dir_.filePath("laptop-a"), b = dir_.filePath("laptop-b");
    QDir().mkpath(a);
    QDir().mkpath(b);
    for (const char* name : {"scene_001.png", "scene_002.png"}) {
      QFile::copy(sourcePath(QString("sample_images/") + name), a + "/" + name);
      QFile::copy(sourcePath(QString("sample_images/") + name), b + "/" + name);
    }
    window_->openFrames({a + "/scene_001.png", a + "/scene_002.png"});
    settle(*window_);
    key(Qt::Key_C);
    key(Qt::Key_6);
    window_->frames()->setCurrentIndex(window_->frames()->count() - 2);  // a's scene_001
    clickAt(100, 200);
    window_->frames()->setCurrentIndex(window_->frames()->count() - 1);  // a's scene_002
    clickAt(100, 200);
    key(Qt::Key_Escape);
    QVERIFY(doc()->saveAs(a + "/t.ctab").ok());
    // Only b's copy of scene_001 is open with the table: found by its name; scene_002's
    // click is kept and listed as a problem.
    QVERIFY(window_->openTable(a + "/t.ctab"));
    window_->frames()->clear();
    window_->openFrames({b + "/scene_001.png"});
    settle(*window_);
    QCOMPARE(doc()->clicks().size(), std::size_t(2));
    QCOMPARE(window_->frames()->indexOfClickFrame(doc()->clicks()[0].frame), 0);
    QCOMPARE(window_->frames()->indexOfClickFrame(doc()->clicks()[1].frame), -1);
    auto* problems = window_->findChild<QListWidget*>("problemsList");
    QStringList lines;
    for (int i = 0; i < problems->count(); ++i)
      lines << problems->item(i)->text();
    QVERIFY2(lines.join("\n").contains(QDir::cleanPath(a + "/scene_002.png") +
                                       ": 1 calibration click on a frame that is not open"),
             qPrintable(lines.join("\n")));
    // The right-click finds the moved frame's marker.
    key(Qt::Key_C);
    clickAt(100, 200, Qt::NoModifier, Qt::RightButton);
    QCOMPARE(doc()->clicks().size(), std::size_t(1));
    key(Qt::Key_C);
  }

  // Item 5: the Clicks dock lists the newest first, filters by class, names the frame
  // on screen, and a double-click shows a click's frame.
  void theClicksDockListsNewestFirstWithAFilter() {
    window_->openFrames({sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    key(Qt::Key_C);
    key(Qt::Key_6);
    window_->frames()->setCurrentIndex(0);
    clickAt(100, 200);
    key(Qt::Key_1);
    window_->frames()->setCurrentIndex(1);
    clickAt(66, 139);
    auto* list = window_->findChild<QListWidget*>("samplesList");
    QCOMPARE(list->count(), 2);
    QVERIFY(list->item(0)->text().startsWith("orange"));  // the newest
    QVERIFY(list->item(1)->text().startsWith("green"));
    auto* shown = window_->findChild<QLabel*>("samplesShownFrame");
    QCOMPARE(shown->text(), QString("On screen: scene_002.png"));
    auto* filter = window_->findChild<QComboBox*>("samplesFilter");
    filter->setCurrentIndex(filter->findText("green"));
    QCOMPARE(list->count(), 1);
    QVERIFY(list->item(0)->text().startsWith("green"));
    window_->findChild<QDockWidget*>("samplesDock")->raise();
    QApplication::processEvents();
    const QPoint line = list->visualItemRect(list->item(0)).center();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, line);   // a double
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, line);  // click's two
    QCOMPARE(window_->frames()->currentIndex(), 0);
    QCOMPARE(shown->text(), QString("On screen: scene_001.png"));
    filter->setCurrentIndex(0);
    key(Qt::Key_C);
  }

  void aTableLearnedFromLabelledFramesIsShownScoredThenTaken() {
    window_->openFrames({sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    const ctab::ColorTable before = doc()->content().table;
    QString report, meanRow;
    answerNextDialog([&](QWidget* dialog) {
      QCOMPARE(dialog->objectName(), QString("learnDialog"));
      dialog->findChild<QLineEdit*>("truthFolder")->setText(sourcePath("sample_images/truth"));
      dialog->findChild<QPushButton*>("learnButton")->click();
      report = dialog->findChild<QLabel*>("learnReport")->text();
      auto* scores = dialog->findChild<QTableWidget*>("learnScores");
      meanRow = scores->item(scores->rowCount() - 1, 0)->text();
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == "Learn From Labelled Frames...") a->trigger();
    QVERIFY2(report.contains("Learned from 2 frame"), qPrintable(report));
    // The core's learned table from the same frames, and its score as shown.
    std::vector<ctab::LoadedImage> images;
    std::vector<ctab::LabelledView> frames;
    for (const char* name : {"scene_001", "scene_002"}) {
      images.push_back(
          ctab::loadImageFile(sourcePath("sample_images/%1.png").arg(name).toStdString()).value());
      frames.push_back(
          {images.back().view,
           ctab::loadLabelImage(sourcePath("sample_images/truth/%1.pgm").arg(name).toStdString())
               .value()});
    }
    const ctab::ColorTable learned = ctab::learnTable(frames);
    QVERIFY(doc()->content().table == learned);
    QCOMPARE(
        meanRow,
        QString::number(
            ctab::scoreTable(learned, ctab::SegmentationMode::Ambiguous, frames).meanIou, 'f', 3));
    const int index = doc()->undoStack()->index();
    window_->activateWindow();  // what a window manager does when the dialog closes
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc()->undoStack()->index(), index - 1);
    QVERIFY(doc()->content().table == before);
  }
};

QTEST_MAIN(TestEditorCalibrate)
#include "test_editor_calibrate.moc"
