// The editor driven as a user drives it: paint on a frame, see the preview follow,
// undo and redo, save and reopen, and be asked before losing work.
#include <cstdlib>
#include <random>

#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QUndoStack>

#include "ctab/brush_sampling.h"
#include "ctab/image_io.h"
#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "render/class_overlay.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "tools/image_brush_tool.h"
#include "views/image_view_area.h"
#include "views/slice_canvas.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

class TestEditorPainting : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  QString tablePath_;
  ImageCanvas* canvas() const { return window_->imageArea()->primary(); }

  // The ball of scene_001: the pixels its ground truth labels orange.
  std::vector<QPoint> ballPixels() const {
    auto truth =
        ctab::loadLabelImage(sourcePath("sample_images/truth/scene_001.pgm").toStdString());
    std::vector<QPoint> ball;
    for (int y = 0; y < truth->height; ++y)
      for (int x = 0; x < truth->width; ++x)
        if (truth->at(x, y) == 1) ball.emplace_back(x, y);
    return ball;
  }
  QPoint ballCentre() const {
    const auto ball = ballPixels();
    long sx = 0, sy = 0;
    for (const QPoint& p : ball)
      sx += p.x(), sy += p.y();
    return QPoint(int(sx / long(ball.size())), int(sy / long(ball.size())));
  }
  // A stroke across the ball, in view coordinates.
  std::vector<QPoint> ballStroke() const {
    const QPoint c = ballCentre();
    return {viewPoint(canvas(), c.x() - 3, c.y()), viewPoint(canvas(), c.x(), c.y() - 2),
            viewPoint(canvas(), c.x() + 3, c.y() + 1)};
  }
  ctab::ColorTable coreTable() const { return window_->document()->table(); }
  // The toolbar's overlay opacity, 0 to 1.
  double overlayOpacity() const {
    return window_->findChild<QSlider*>("overlayOpacity")->value() / 100.0;
  }

 private slots:
  void init() {
    isolateSettings();
    QVERIFY(dir_.isValid());
    tablePath_ = dir_.filePath("table.ctab");
    // The default table without orange: the test paints the ball itself.
    auto doc = ctab::loadTable(sourcePath("resources/default.ctab").toStdString());
    QVERIFY(doc.ok());
    doc->table.clearEverywhere(1);
    QVERIFY(ctab::saveTable(tablePath_.toStdString(), doc.value()).ok());
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(tablePath_));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    QCOMPARE(window_->frames()->count(), 1);
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();  // no prompt on teardown
    window_.reset();
  }

  void firstDragPaintsTheFirstClass() {
    // A new user's first drag paints: brush active, add mode, first class chosen.
    QCOMPARE(window_->brush()->mode(), ctab::PaintOp::Add);
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{1});
    const ctab::ColorTable before = coreTable();
    drag(canvas(), ballStroke());
    settle(*window_);
    QVERIFY(coreTable() != before);
    QCOMPARE(window_->document()->undoStack()->count(), 1);  // one stroke, one undo
  }

  // Issue 19: with the defaults, a dab at the ball's edge takes the ball's pixels,
  // not the field beside it; the pixels it will take are outlined before the press,
  // and the slice is given their colours to draw the colour radius around.
  void aDabAtTheBallsEdgeTakesTheBallAndShowsWhatItTakes() {
    auto truth =
        ctab::loadLabelImage(sourcePath("sample_images/truth/scene_001.pgm").toStdString());
    QVERIFY(truth.ok());
    std::optional<QPoint> edge;  // a ball pixel with the field two pixels to its left
    for (int y = 2; y < truth->height - 2 && !edge; ++y)
      for (int x = 2; x < truth->width - 2 && !edge; ++x)
        if (truth->at(x, y) == 1 && truth->at(x - 2, y) == 32 && truth->at(x + 2, y) == 1)
          edge = QPoint(x, y);
    QVERIFY(edge);
    const ctab::ImageView view = window_->frames()->current()->view();
    const QPoint at = viewPoint(canvas(), edge->x(), edge->y());
    const QPointF imagePos = canvas()->transform()->toImage(QPointF(at));
    moveWithButton(canvas(), at, Qt::NoButton);  // a hover, as mouse tracking sends it
    const ctab::PixelMask expected =
        ctab::selectDab(view, imagePos.x(), imagePos.y(), window_->brush()->dabOptions());
    QCOMPARE(window_->brush()->dabOptions().shape, ctab::DabShape::Connected);
    QVERIFY(window_->imageTool()->selection() == expected);
    QVERIFY(expected.count() > 3);
    const auto colours = ctab::coloursOf(view, expected);
    QCOMPARE(window_->slicePanel()->canvas()->reach().size(), colours.size());
    // The outline is on screen: the canvas's pixels along the dab's edge changed.
    const QImage withOutline = canvas()->grab().toImage();
    canvas()->setFocus();
    QTest::keyClick(window_.get(), Qt::Key_W);  // every pixel of the disc
    QCOMPARE(window_->brush()->dabOptions().shape, ctab::DabShape::Disc);
    const ctab::PixelMask disc = window_->imageTool()->selection();
    QVERIFY(disc.count() > expected.count());
    QVERIFY(canvas()->grab().toImage() != withOutline);
    QTest::keyClick(window_.get(), Qt::Key_W);

    // A click paints exactly the outlined pixels' colours, and none of the field's.
    ctab::ColorTable painted = coreTable();
    painted.paint(colours, window_->brush()->colourRadius(), ctab::PaintOp::Add, 1);
    QTest::mouseClick(canvas(), Qt::LeftButton, {}, at);
    settle(*window_);
    QVERIFY(coreTable() == painted);
    auto fieldColoursTurnedOrange = [&] {
      int n = 0;
      for (int y = 0; y < truth->height; ++y)
        for (int x = 0; x < truth->width; ++x) {
          // The field proper: the renderer blurs the ball's rim, whose pixels the truth
          // calls field but whose colours are the ball's.
          bool nearBall = false;
          for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
              const int nx = std::clamp(x + dx, 0, truth->width - 1);
              const int ny = std::clamp(y + dy, 0, truth->height - 1);
              nearBall = nearBall || truth->at(nx, ny) == 1;
            }
          if (truth->at(x, y) != 32 || nearBall) continue;
          std::uint8_t p[3];
          ctab::pixelAt(view, x, y, p);
          n += (coreTable().classify(p[0], p[1], p[2]) & 1) != 0;
        }
      return n;
    };
    QCOMPARE(fieldColoursTurnedOrange(), 0);
    // The old dab (the whole disc) turns field colours orange|green.
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(window_.get(), Qt::Key_W);
    QTest::mouseClick(canvas(), Qt::LeftButton, {}, at);
    settle(*window_);
    QVERIFY(fieldColoursTurnedOrange() > 0);
  }

  void paintingTheBallOrangeMakesItOrange() {
    const QPoint c = ballCentre();
    drag(canvas(), ballStroke());
    settle(*window_);
    // Every colour under the stroke's brush now holds orange.
    const Frame* frame = window_->frames()->current();
    const auto colours = ctab::coloursAlongStroke(frame->view(), c.x() - 3 + 0.5, c.y() + 0.5,
                                                  c.x() + 0.5, c.y() - 2 + 0.5, 0);
    QVERIFY(!colours.empty());
    for (const ctab::Ycbcr& col : colours)
      QVERIFY(coreTable().classify(col.y, col.cb, col.cr) & 1);
    // And the resolved view shows orange there, in the overlay the canvas draws.
    QCOMPARE(window_->preview()->resolvedClasses().at(c.x(), c.y()), ctab::ClassBits{1});
    const ctab::Rgb orange = window_->document()->classes().at(0).color;
    const QColor shown = canvas()->overlay().pixelColor(c);
    QVERIFY2(std::abs(shown.red() - orange.r) <= 1 && std::abs(shown.green() - orange.g) <= 1 &&
                 std::abs(shown.blue() - orange.b) <= 1,
             qPrintable(shown.name()));
    QCOMPARE(shown.alpha(), qRound(overlayOpacity() * 255));
  }

  void theOpacitySliderSetsTheOverlaysOpacity() {
    drag(canvas(), ballStroke());
    settle(*window_);
    const QPoint c = ballCentre();
    auto* slider = window_->findChild<QSlider*>("overlayOpacity");
    QVERIFY(slider);
    for (int percent : {100, 40, 0}) {
      slider->setValue(percent);
      settle(*window_);
      QCOMPARE(canvas()->overlay().pixelColor(c).alpha(), qRound(percent * 2.55));
    }
    // Transparent where no class is: the frame shows through whatever the slider says.
    slider->setValue(100);
    settle(*window_);
    const QPoint corner(0, 0);
    if (window_->preview()->resolvedClasses().at(0, 0) == 0)
      QCOMPARE(canvas()->overlay().pixelColor(corner).alpha(), 0);
  }

  void redOverOrangeMakesAmbiguousCellsAndTheCoreResolvesThem() {
    drag(canvas(), ballStroke());
    const ctab::ColorTable orange = coreTable();
    QTest::keyClick(window_.get(), Qt::Key_4);  // red
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits{1u << 3});
    drag(canvas(), ballStroke());
    settle(*window_);
    const ctab::ColorTable both = coreTable();
    int ambiguous = 0;
    for (std::uint32_t i = 0; i < ctab::kTableCells; ++i)
      if (orange.cell(i) & 1 && both.cell(i) & (1u << 3)) {
        QCOMPARE(both.cell(i) & 0x09, 0x09);  // red|orange, nothing lost
        ++ambiguous;
      }
    QVERIFY(ambiguous > 0);
    // The preview is exactly what the core's segmenter makes of the new table.
    ctab::Segmenter segmenter;
    ctab::Segmentation expected;
    QVERIFY(segmenter.segment(window_->frames()->current()->view(), both, expected).ok());
    ctab::ClassImage expectedResolved;
    ctab::renderRuns(expected.runs, expected.width, expected.height, expectedResolved);
    QVERIFY(window_->preview()->resolvedClasses() == expectedResolved);
    QVERIFY(window_->preview()->segmentation().rawClasses == expected.rawClasses);
    QCOMPARE(window_->preview()->segmentation().blobs.size(), expected.blobs.size());
    QCOMPARE(canvas()->overlay(),
             classOverlay(expectedResolved, window_->document()->classes(), 2, overlayOpacity()));
  }

  void thirtyRandomStrokesUndoAndRedoExactly() {
    std::mt19937 rng(7);
    const ctab::ColorTable original = coreTable();
    const Qt::Key modes[] = {Qt::Key_A, Qt::Key_R, Qt::Key_D, Qt::Key_E};
    const Qt::Key classes[] = {Qt::Key_1, Qt::Key_2, Qt::Key_3, Qt::Key_4,
                               Qt::Key_5, Qt::Key_6, Qt::Key_7};
    const int w = window_->frames()->current()->view().width,
              h = window_->frames()->current()->view().height;
    for (int s = 0; s < 30; ++s) {
      QTest::keyClick(window_.get(), modes[rng() % 4]);
      QTest::keyClick(window_.get(), classes[rng() % 7]);
      for (int k = int(rng() % 3); k > 0; --k)
        QTest::keyClick(window_.get(), rng() % 2 ? Qt::Key_BracketRight : Qt::Key_BracketLeft);
      if (rng() % 2) QTest::keyClick(window_.get(), Qt::Key_BraceRight);
      std::vector<QPoint> path;
      for (int p = 0; p < 4; ++p)
        path.push_back(viewPoint(canvas(), rng() % w, rng() % h));
      drag(canvas(), path);
    }
    const ctab::ColorTable painted = coreTable();
    QVERIFY(painted != original);
    QUndoStack* stack = window_->document()->undoStack();
    const int steps = stack->count();
    QVERIFY(steps > 0 && steps <= 30);
    for (int i = 0; i < steps; ++i)
      QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(coreTable() == original);
    for (int i = 0; i < steps; ++i)
      QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(coreTable() == painted);
  }

  void fourStrokesSaveUndoSaveGivesTheOriginalBack() {
    const ctab::ColorTable original = coreTable();
    QVERIFY(!window_->windowTitle().contains('*'));
    const QPoint c = ballCentre();
    for (int i = 0; i < 4; ++i)
      drag(canvas(), {viewPoint(canvas(), c.x() - 8 + 4 * i, c.y() - 6),
                      viewPoint(canvas(), c.x() - 8 + 4 * i, c.y() + 6)});
    QVERIFY(window_->windowTitle().contains('*'));
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!window_->windowTitle().contains('*'));
    auto saved = ctab::loadTable(tablePath_.toStdString());
    QVERIFY(saved.ok());
    QVERIFY(saved->table != original);
    QVERIFY(saved->table == coreTable());
    for (int i = 0; i < 4; ++i)
      QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(window_->windowTitle().contains('*'));
    QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
    auto again = ctab::loadTable(tablePath_.toStdString());
    QVERIFY(again.ok());
    QVERIFY(again->table == original);
  }

  void closingWithUnsavedWorkAsksAndCancelKeepsTheWindow() {
    drag(canvas(), ballStroke());
    QString asked;
    answerNextDialog([&](QWidget* modal) {
      asked = modal->objectName();
      static_cast<QMessageBox*>(modal)->button(QMessageBox::Cancel)->click();
    });
    window_->close();
    QCOMPARE(asked, QString("unsavedBox"));
    QVERIFY(window_->isVisible());
    answerNextDialog([](QWidget* modal) {
      static_cast<QMessageBox*>(modal)->button(QMessageBox::Discard)->click();
    });
    QVERIFY(window_->close());
    QVERIFY(!window_->isVisible());
  }

  void droppingACorruptTableShowsTheErrorAndKeepsTheDocument() {
    drag(canvas(), ballStroke());
    const ctab::ColorTable painted = coreTable();
    const QString corrupt = dir_.filePath("corrupt.ctab");
    QFile f(corrupt);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("CTAB not really a table");
    f.close();
    QString message;
    // First the unsaved-work question (discard), then the error itself.
    answerNextDialog([&](QWidget* modal) {
      static_cast<QMessageBox*>(modal)->button(QMessageBox::Discard)->click();
      answerNextDialog([&](QWidget* error) {
        message = static_cast<QMessageBox*>(error)->text();
        static_cast<QMessageBox*>(error)->accept();
      });
    });
    dropFiles(window_.get(), {corrupt});
    QVERIFY2(message.startsWith(corrupt + ": "), qPrintable(message));
    QVERIFY(!message.contains('\n'));
    QVERIFY(coreTable() == painted);
    QCOMPARE(window_->document()->path(), QFileInfo(tablePath_).absoluteFilePath());
  }

  void wheelZoomKeepsThePixelUnderTheCursorAndFitAndActualSize() {
    ViewTransform* t = canvas()->transform();
    const QPoint at = viewPoint(canvas(), 100, 60);
    const QPointF before = t->toImage(at);
    const double scale = t->scale();
    wheel(canvas(), at, 240);
    QVERIFY(t->scale() > scale * 1.5);
    QVERIFY((t->toImage(at) - before).manhattanLength() < 1e-9);
    wheel(canvas(), at, -120);
    QVERIFY((t->toImage(at) - before).manhattanLength() < 1e-9);
    QTest::keyClick(window_.get(), Qt::Key_1, Qt::ControlModifier);
    QCOMPARE(t->scale(), 1.0 / canvas()->devicePixelRatioF());
    QTest::keyClick(window_.get(), Qt::Key_0, Qt::ControlModifier);
    const QRectF shown = t->imageToView().mapRect(QRectF(0, 0, 320, 240));
    QVERIFY(shown.width() <= canvas()->width() + 1e-6 &&
            shown.height() <= canvas()->height() + 1e-6);
    QVERIFY(qAbs(shown.width() - canvas()->width()) < 1 ||
            qAbs(shown.height() - canvas()->height()) < 1);
    QCOMPARE(shown.width() / shown.height(), 320.0 / 240.0);  // aspect kept
  }

  void eyedropperMovesTheSliceAndSlicePaintingChangesExactlyTheBrushCells() {
    QTest::keyClick(window_.get(), Qt::Key_6);  // green
    QTest::mouseClick(canvas(), Qt::LeftButton, Qt::AltModifier, viewPoint(canvas(), 10, 200));
    std::uint8_t p[3];
    ctab::pixelAt(window_->frames()->current()->view(), 10, 200, p);
    QCOMPARE(window_->slicePanel()->level(), p[0] >> 2);
    QCOMPARE(window_->brush()->classes(), coreTable().classify(p[0], p[1], p[2]));
    QVERIFY(window_->slicePanel()
                ->findChild<QLabel*>("sliceLevelLabel")
                ->text()
                .contains(QString::number(p[0] >> 2)));
    // Paint white in the slice with a colour radius of 2 over cells that have no white.
    QTest::keyClick(window_.get(), Qt::Key_7);
    QTest::keyClick(window_.get(), Qt::Key_A);
    window_->brush()->setColourRadius(2);
    window_->slicePanel()->setLevel(5);
    SliceCanvas* slice = window_->slicePanel()->canvas();
    const ctab::ColorTable before = coreTable();
    const QPoint from = slice->cellRect(10, 40).center().toPoint(),
                 to = slice->cellRect(14, 40).center().toPoint();
    drag(slice, {from, to});
    const ctab::ChangeList changed = ctab::diff(before, coreTable());
    std::vector<std::uint32_t> expected = ctab::sliceCellsAlong(5, 10, 40, 14, 40, 2);
    std::vector<std::uint32_t> got;
    for (const auto& ch : changed)
      got.push_back(ch.index);
    expected.erase(std::remove_if(expected.begin(), expected.end(),
                                  [&](std::uint32_t i) { return before.cell(i) & 64; }),
                   expected.end());
    QCOMPARE(got, expected);
    QCOMPARE(got.size(), std::size_t(5 * 9));

    // Shift+drag paints the cells of a rectangle, as on the frame (issue 19), one undo.
    const ctab::ColorTable beforeRect = coreTable();
    const int steps = window_->document()->undoStack()->count();
    drag(slice,
         {slice->cellRect(30, 20).center().toPoint(), slice->cellRect(33, 22).center().toPoint(),
          slice->cellRect(36, 25).center().toPoint()},
         Qt::ShiftModifier);
    std::vector<std::uint32_t> rect;
    for (const auto& ch : ctab::diff(beforeRect, coreTable()))
      rect.push_back(ch.index);
    QCOMPARE(rect, ctab::sliceCellsInRect(5, 30, 20, 36, 25));
    QCOMPARE(rect.size(), std::size_t(7 * 6));
    QCOMPARE(window_->document()->undoStack()->count(), steps + 1);
  }
};

QTEST_MAIN(TestEditorPainting)
#include "test_editor_painting.moc"
