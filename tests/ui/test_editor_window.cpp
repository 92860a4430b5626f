// The editor's window as a user meets it beyond painting: keys that work as soon as
// the window has focus, the F1 list of bindings, tooltips, panning, frames and their
// problems, raw frames asked about once per folder, settings kept between sessions,
// and undoable metadata.
#include <random>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QSettings>
#include <QUndoStack>

#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "panels/class_button.h"
#include "panels/help_overlay.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "views/image_view_area.h"
#include "views/slice_canvas.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

namespace {

// A Nao-sized raw frame (320x240 macro-pixels, 307,200 bytes) of noise.
QByteArray rawNaoFrame(unsigned seed) {
  std::mt19937 rng(seed);
  QByteArray bytes(320 * 240 * 4, '\0');
  for (char& b : bytes)
    b = static_cast<char>(rng() & 0xFF);
  return bytes;
}

}  // namespace

class TestEditorWindow : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  void openWindow() {
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void closeWindow() {
    window_->document()->undoStack()->setClean();
    window_->close();  // saves the settings as a user's close does
    window_.reset();
  }

 private slots:
  void init() {
    isolateSettings();
    QSettings().clear();
    QVERIFY(dir_.isValid());
    openWindow();
  }
  void cleanup() {
    if (window_) closeWindow();
  }

  void keysWorkAsSoonAsTheWindowHasFocus() {
    // No click first: the keys a user presses right after the window opens.
    window_->openFrames(
        {sourcePath("sample_images/scene_001.png"), sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    const int image = window_->brush()->imageRadius(), colour = window_->brush()->colourRadius();
    pressKey(window_.get(), Qt::Key_3);
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{1 << 2});
    pressKey(window_.get(), Qt::Key_BracketRight);
    QCOMPARE(window_->brush()->imageRadius(), image + 1);
    // The character Shift+] types (test_editor_shortcuts presses the real keys on X11).
    pressKey(window_.get(), Qt::Key_BraceRight);
    QCOMPARE(window_->brush()->colourRadius(), colour + 1);
    pressKey(window_.get(), Qt::Key_E);
    QCOMPARE(window_->brush()->mode(), ctab::PaintOp::Clear);
    pressKey(window_.get(), Qt::Key_F3);
    QCOMPARE(window_->imageArea()->overlay(), Overlay::Raw);
    pressKey(window_.get(), Qt::Key_PageDown);
    QCOMPARE(window_->frames()->currentIndex(), 1);
    pressKey(window_.get(), Qt::Key_PageUp);
    QCOMPARE(window_->frames()->currentIndex(), 0);
  }

  // Issue 19: Ctrl+O starts in the table's folder, not the working folder; frames
  // added with Ctrl+Shift+O are shown, not appended out of sight.
  void fileDialogsStartAtTheTableAndAddedFramesAreShown() {
    QDir(dir_.path()).mkpath("venue");
    const QString table = dir_.filePath("venue/robot.ctab");
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), table));
    QVERIFY(window_->openTable(table));
    QString started;
    answerNextDialog([&started](QWidget* modal) {
      auto* files = qobject_cast<QFileDialog*>(modal);
      QVERIFY(files);
      started = files->directory().absolutePath();
      files->reject();
    });
    pressKey(window_.get(), Qt::Key_O, Qt::ControlModifier);
    QCOMPARE(started, QFileInfo(table).absolutePath());
    window_->activateWindow();  // as the window manager does when the dialog closes
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    answerFileDialog(sourcePath("sample_images/scene_003.png"));
    pressKey(window_.get(), Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(window_->frames()->count(), 2);
    QCOMPARE(window_->frames()->currentIndex(), 1);
    QVERIFY(window_->frames()->current()->path.endsWith("scene_003.png"));
  }

  void f1ListsEveryKeyAndMouseBinding() {
    pressKey(window_.get(), Qt::Key_F1);
    QVERIFY(window_->helpOverlay()->isVisible());
    const QString text = window_->helpOverlay()->bindings().join('\n');
    // Every action with a shortcut appears with it, so the list cannot drift.
    int withKeys = 0;
    for (const QAction* action : window_->actions()) {
      if (action->shortcut().isEmpty()) continue;
      ++withKeys;
      QVERIFY2(text.contains(action->shortcut().toString(QKeySequence::NativeText)),
               qPrintable(action->text()));
    }
    QVERIFY(withKeys >= 30);
    for (const char* gesture : {"Shift+Drag", "Alt+Click", "Ctrl+Click", "Wheel", "Space+Drag"})
      QVERIFY2(text.contains(gesture), gesture);
    // The overlay covers the window and closes with F1 or Escape.
    QCOMPARE(window_->helpOverlay()->geometry(), window_->rect());
    QTest::keyClick(window_->helpOverlay(), Qt::Key_Escape);
    QVERIFY(!window_->helpOverlay()->isVisible());
  }

  // Issue 19: at the smallest window the layout allows, the list is cut off nowhere:
  // it wraps into the columns that fit and scrolls to its last line.
  void theHelpOverlayScrollsToItsLastLineInASmallWindow() {
    window_->resize(window_->minimumSizeHint());
    QApplication::processEvents();
    pressKey(window_.get(), Qt::Key_F1);
    HelpOverlay* help = window_->helpOverlay();
    QVERIFY(help->isVisible());
    QApplication::processEvents();
    QScrollArea* scroll = help->scrollArea();
    QWidget* list = scroll->widget();
    QVERIFY(list->width() <= scroll->viewport()->width());  // nothing cut at the side
    QVERIFY(scroll->horizontalScrollBar()->maximum() == 0);
    const bool fits = list->height() <= scroll->viewport()->height();
    QVERIFY(fits || scroll->verticalScrollBar()->maximum() > 0);
    scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
    QApplication::processEvents();
    // The list's bottom edge is inside the viewport once scrolled to the end.
    const QPoint bottom = list->mapTo(scroll->viewport(), QPoint(0, list->height()));
    QVERIFY(bottom.y() <= scroll->viewport()->height());
    QTest::keyClick(help, Qt::Key_Escape);
  }

  // Issue 19: the first start opens at most of the screen, not at the layout's hint.
  void theFirstWindowTakesMostOfTheScreen() {
    closeWindow();
    QSettings().clear();
    MainWindow fresh;
    const QRect room = QGuiApplication::primaryScreen()->availableGeometry();
    if (room.width() < 1200 || room.height() < 800)
      QSKIP("needs a screen larger than the window's minimum (offscreen's is 800x600)");
    QVERIFY2(fresh.width() >= room.width() * 0.85 && fresh.height() >= room.height() * 0.85,
             qPrintable(QString("%1x%2 on %3x%4")
                            .arg(fresh.width())
                            .arg(fresh.height())
                            .arg(room.width())
                            .arg(room.height())));
    QVERIFY2(room.contains(fresh.geometry()),
             qPrintable(QString("%1,%2 %3x%4 in %5,%6 %7x%8")
                            .arg(fresh.x())
                            .arg(fresh.y())
                            .arg(fresh.width())
                            .arg(fresh.height())
                            .arg(room.x())
                            .arg(room.y())
                            .arg(room.width())
                            .arg(room.height())));
    openWindow();
  }

  // Issue 19: names are cut at their end, never their start; the tooltip has them whole.
  void narrowClassButtonsKeepTheStartOfTheirNames() {
    window_->resize(700, 600);
    QApplication::processEvents();
    auto* orange = qobject_cast<ClassButton*>(window_->findChild<QToolButton*>("classButton1"));
    QVERIFY(orange);
    QVERIFY(orange->isVisible());
    const QString shown = orange->shownText();
    QVERIFY2(shown.startsWith("1 o"), qPrintable(shown));
    QVERIFY(orange->toolTip().contains("orange"));
    window_->resize(1600, 1000);
    QApplication::processEvents();
    QCOMPARE(orange->shownText(), QString("1 orange"));
  }

  void everyShortcutIsInItsTooltip() {
    for (const QAction* action : window_->actions()) {
      if (action->shortcut().isEmpty()) continue;
      QVERIFY2(action->toolTip().contains(action->shortcut().toString(QKeySequence::NativeText)),
               qPrintable(action->text() + ": " + action->toolTip()));
    }
  }

  void spaceDragAndMiddleDragPanWithoutPainting() {
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    ImageCanvas* canvas = window_->imageArea()->primary();
    const ctab::ColorTable before = window_->document()->table();
    const QPointF offset = canvas->transform()->offset();
    QTest::keyPress(canvas, Qt::Key_Space);
    drag(canvas, {QPoint(300, 300), QPoint(330, 310), QPoint(350, 320)});
    QTest::keyRelease(canvas, Qt::Key_Space);
    QCOMPARE(canvas->transform()->offset(), offset + QPointF(50, 20));
    QTest::mousePress(canvas, Qt::MiddleButton, Qt::NoModifier, QPoint(350, 320));
    moveWithButton(canvas, QPoint(340, 300), Qt::MiddleButton);
    QTest::mouseRelease(canvas, Qt::MiddleButton, Qt::NoModifier, QPoint(340, 300));
    QCOMPARE(canvas->transform()->offset(), offset + QPointF(40, 0));
    QVERIFY(window_->document()->table() == before);
    QCOMPARE(window_->document()->undoStack()->count(), 0);
  }

  void unreadableFramesAreListedAndTheRestOpen() {
    // No problems, no Problems tab (issue 19: an empty one came up in front at the next
    // start, hiding the frame strip).
    auto* problemsDock = window_->findChild<QDockWidget*>("problemsDock");
    auto* framesDock = window_->findChild<QDockWidget*>("framesDock");
    QVERIFY(problemsDock && framesDock);
    QVERIFY(!problemsDock->isVisible());
    QVERIFY(framesDock->isVisible() && !framesDock->visibleRegion().isEmpty());
    QDir folder(dir_.filePath("frames"));
    QVERIFY(folder.mkpath("."));
    QVERIFY(QFile::copy(sourcePath("sample_images/scene_001.png"), folder.filePath("a.png")));
    writeBytes(folder.filePath("b.png"), "not a png at all");
    QVERIFY(QFile::copy(sourcePath("sample_images/scene_002.png"), folder.filePath("c.png")));
    window_->openFrames({folder.path()});
    settle(*window_);
    QCOMPARE(window_->frames()->count(), 2);
    QCOMPARE(int(window_->frames()->problems().size()), 1);
    auto* problems = window_->findChild<QListWidget*>("problemsList");
    QVERIFY(problems);
    QCOMPARE(problems->count(), 1);
    QVERIFY(problems->item(0)->text().contains("b.png"));
    // The reason is the core's one line, not a bare "failed".
    QVERIFY(problems->item(0)->text().length() > QString("b.png").length() + 10);
    QVERIFY(problemsDock->isVisible() && !problemsDock->visibleRegion().isEmpty());
    // The next start, with the layout saved while the problems showed: none now, no tab.
    closeWindow();
    openWindow();
    problemsDock = window_->findChild<QDockWidget*>("problemsDock");
    framesDock = window_->findChild<QDockWidget*>("framesDock");
    QVERIFY(!problemsDock->isVisible());
    QVERIFY(!framesDock->visibleRegion().isEmpty());
  }

  void rawFramesAreAskedAboutOncePerFolder() {
    QDir folder(dir_.filePath("raw"));
    QVERIFY(folder.mkpath("."));
    writeBytes(folder.filePath("f1.yuyv"), rawNaoFrame(1));
    writeBytes(folder.filePath("f2.yuyv"), rawNaoFrame(2));
    int asked = 0;
    answerNextDialog([&](QWidget* dialog) {
      ++asked;
      // The guess from the file size is the Nao's layout: accept it.
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    window_->openFrames({folder.path()});
    settle(*window_);
    QCOMPARE(asked, 1);
    QCOMPARE(window_->frames()->count(), 2);
    QCOMPARE(window_->frames()->at(0).view().width, 320);
    QCOMPARE(window_->frames()->at(0).view().format, ctab::PixelFormat::YuyvMacroPixel);
    // A later session opens the same folder without asking.
    closeWindow();
    openWindow();
    bool dialogShown = false;
    QPointer<QTimer> watcher = answerNextDialog([&](QWidget* dialog) {
      dialogShown = true;
      dialog->close();
    });
    window_->openFrames({folder.path()});
    settle(*window_);
    delete watcher.data();
    QVERIFY(!dialogShown);
    QCOMPARE(window_->frames()->count(), 2);
  }

  void brushSizesAndRecentFilesSurviveARestart() {
    const QString table = dir_.filePath("recent.ctab");
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), table));
    QVERIFY(window_->openTable(table));
    window_->brush()->setImageRadius(9);
    window_->brush()->setColourRadius(4);
    closeWindow();
    openWindow();
    QCOMPARE(window_->brush()->imageRadius(), 9);
    QCOMPARE(window_->brush()->colourRadius(), 4);
    auto* recent = window_->findChild<QMenu*>("recentMenu");
    QVERIFY(recent);
    QVERIFY(!recent->actions().isEmpty());
    QCOMPARE(recent->actions().first()->toolTip(), QFileInfo(table).absoluteFilePath());
    // Choosing it opens the table.
    recent->actions().first()->trigger();
    QCOMPARE(window_->document()->path(), QFileInfo(table).absoluteFilePath());
  }

  // The colour space has room to paint single cells in (at least 4 px a cell) at every
  // size the window takes (issue 19: 1.5 px a cell once the stage times were shown),
  // with the stage times in front or not; they are a tab of their own, remembered.
  void theColourSpaceHasRoomToPaintCells() {
    QTest::qWait(50);  // the first layout's dock sizes are set after the first show
    QApplication::processEvents();
    auto* canvas = window_->slicePanel()->canvas();
    auto* stagesDock = window_->findChild<QDockWidget*>("stageTimesDock");
    auto* statisticsDock = window_->findChild<QDockWidget*>("statisticsDock");
    QVERIFY(stagesDock && statisticsDock);
    auto roomy = [canvas] {
      return std::min(canvas->width(), canvas->height()) - 22 >= 64 * 4;  // minus the axes
    };
    for (const QSize size : {QSize(1002, 666), QSize(1280, 800), QSize(1600, 1000), QSize(1400, 500)}) {
      window_->resize(size);
      for (QDockWidget* front : {stagesDock, statisticsDock}) {
        front->raise();
        QTest::qWait(20);
        QApplication::processEvents();
        QVERIFY2(roomy(), qPrintable(QString("%1x%2 at %3x%4 with %5")
                                         .arg(canvas->width())
                                         .arg(canvas->height())
                                         .arg(size.width())
                                         .arg(size.height())
                                         .arg(front->objectName())));
      }
    }
    stagesDock->raise();
    auto* stages = window_->findChild<QWidget*>("stageTable");
    QTRY_VERIFY(stages->isVisible() && stages->height() > 0);
    closeWindow();
    openWindow();
    stages = window_->findChild<QWidget*>("stageTable");
    QVERIFY(stages->isVisible());  // the tab in front is remembered
  }

  void theStatusBarExplainsThePixelUnderTheCursor() {
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    // The expected explanation from the core itself, on its own segmentation.
    const ctab::ImageView view = window_->frames()->current()->view();
    ctab::Segmenter segmenter;
    ctab::Segmentation seg;
    QVERIFY(segmenter.segment(view, window_->document()->table(), seg).ok());
    std::optional<QPoint> voted;
    for (int y = 0; y < view.height && !voted; y += 3)
      for (int x = 0; x < view.width && !voted; x += 3)
        if (segmenter.explain(seg, x, y).votedRegion) voted = QPoint(x, y);
    QVERIFY2(voted, "the default table leaves ambiguous regions on scene_001");
    const ctab::PixelExplanation e = segmenter.explain(seg, voted->x(), voted->y());
    ImageCanvas* canvas = window_->imageArea()->primary();
    // A hover as mouse tracking delivers it (QTest::mouseMove warps the real pointer
    // on X11, which arrives later).
    moveWithButton(canvas, viewPoint(canvas, voted->x(), voted->y()), Qt::NoButton);
    const QString text = window_->hoverLabel()->text();
    std::uint8_t p[3];
    ctab::pixelAt(view, voted->x(), voted->y(), p);
    const ctab::ClassSet& classes = window_->document()->classes();
    QVERIFY2(text.contains(QString("x %1  y %2").arg(voted->x()).arg(voted->y())),
             qPrintable(text));
    QVERIFY2(text.contains(QString("Y %1 Cb %2 Cr %3").arg(p[0]).arg(p[1]).arg(p[2])),
             qPrintable(text));
    QVERIFY2(text.contains(QString::fromStdString(classes.describe(e.raw))), qPrintable(text));
    for (int c = 0; c < ctab::kMaxClasses; ++c)
      if (e.raw & (1u << c)) {
        const QString vote =
            QString("%1 %2")
                .arg(QString::fromStdString(classes.describe(ctab::ClassBits(1u << c))))
                .arg(e.votes[std::size_t(c)]);
        QVERIFY2(text.contains(vote), qPrintable(text + " lacks " + vote));
      }
    const QString outcome =
        e.resolved ? QString::fromStdString(classes.describe(e.resolved)) : QString("deleted");
    QVERIFY2(text.endsWith("\u2192 " + outcome), qPrintable(text));

    // The readout follows what is under the cursor without a move (issue 19: it was
    // stale after an undo or a frame change): an edit, its undo, another frame.
    const QString cellText = "cell " + QString::fromStdString(classes.describe(e.raw));
    QVERIFY(text.contains(cellText));
    window_->document()->clearAll();
    settle(*window_);
    QVERIFY2(window_->hoverLabel()->text().contains("cell none"),
             qPrintable(window_->hoverLabel()->text()));
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    settle(*window_);
    QCOMPARE(window_->hoverLabel()->text(), text);
    window_->openFrames({sourcePath("sample_images/scene_002.png")});
    window_->frames()->setCurrentIndex(1);
    settle(*window_);
    ctab::pixelAt(window_->frames()->current()->view(), voted->x(), voted->y(), p);
    QVERIFY2(window_->hoverLabel()->text().contains(
                 QString("Y %1 Cb %2 Cr %3").arg(p[0]).arg(p[1]).arg(p[2])),
             qPrintable(window_->hoverLabel()->text()));
  }

  void exportAndImportThroughTheFileDialogs() {
    // A table in B-Human's classes (.c64 maps classes by name), orange|yellow included.
    ctab::TableDocument doc{ctab::ClassSet::bhuman(), ctab::ColorTable(), {}};
    for (std::uint32_t i = 0; i < 5; ++i)
      (void)doc.table.setCell(1000 * i, static_cast<ctab::ClassBits>(1u << i));
    (void)doc.table.setCell(7, 0b11);
    const QString source = dir_.filePath("bhuman.ctab");
    QVERIFY(ctab::saveTable(source.toStdString(), doc).ok());
    QVERIFY(window_->openTable(source));
    const ctab::ColorTable painted = window_->document()->table();
    const QString exported = dir_.filePath("exported.c64");
    QString report;
    answerFileDialog(exported, &report);
    pressKey(window_.get(), Qt::Key_E, Qt::ControlModifier);
    // B-Human's 2009 robot gives the ambiguous cell no meaning: the export says so.
    QVERIFY2(report.contains(exported) && report.contains("ambiguous"), qPrintable(report));
    auto written = ctab::loadTable(exported.toStdString());
    QVERIFY2(written.ok(), written.ok() ? "" : written.error().message.c_str());
    QVERIFY(written->table == painted);
    // Into a new table: one undoable command.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    pressKey(window_.get(), Qt::Key_N, Qt::ControlModifier);
    QCOMPARE(ctab::computeStats(window_->document()->table()).none,
             std::uint32_t(ctab::kTableCells));
    answerFileDialog(exported);
    pressKey(window_.get(), Qt::Key_I, Qt::ControlModifier);
    QVERIFY(window_->document()->table() == painted);
    QVERIFY(window_->windowTitle().contains('*'));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    pressKey(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(ctab::computeStats(window_->document()->table()).none,
             std::uint32_t(ctab::kTableCells));
  }

  void metadataEditsAreUndoable() {
    answerNextDialog([](QWidget* dialog) {
      auto* venue = dialog->findChild<QLineEdit*>("metadata_venue");
      QVERIFY(venue);
      venue->setText("RoboCup 2027, field C");
      dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
    QAction* metadata = nullptr;
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&').startsWith("Metadata")) metadata = a;
    QVERIFY(metadata);
    metadata->trigger();
    QCOMPARE(QString::fromStdString(window_->document()->metadata().at("venue")),
             QString("RoboCup 2027, field C"));
    QVERIFY(window_->windowTitle().contains('*'));
    // The window manager gives the window back its focus when the dialog closes.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    pressKey(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(window_->document()->metadata().count("venue") == 0 ||
            window_->document()->metadata().at("venue").empty());
    QVERIFY(!window_->windowTitle().contains('*'));
  }
};

QTEST_MAIN(TestEditorWindow)
#include "test_editor_window.moc"
