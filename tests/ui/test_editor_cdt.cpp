// CDT mode driven through the window: the conversion says how many cells change
// before it happens; painting, erasing and dragging a rectangle's edge keep the table
// equal to the rectangles' rasterization; undo restores both exactly; .cdt files open
// in CDT mode; and the BabyTigers growth: picture B's ball painted into the
// rectangles made from picture A's is detected, and A's stays detected.
#include <QAction>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>

#include "ctab/scene_renderer.h"
#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "tools/cdt_edge_tool.h"
#include "views/image_view_area.h"
#include "views/slice_canvas.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

class TestEditorCdt : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;
  QTemporaryDir dir_;

  EditorDocument* doc() const { return window_->document(); }
  ImageCanvas* canvas() const { return window_->imageArea()->primary(); }
  SliceCanvas* slice() const { return window_->slicePanel()->canvas(); }
  QAction* action(const QString& text) const {
    for (QAction* a : window_->actions())
      if (QString(a->text()).remove('&') == text) return a;
    qFatal("no action %s", qPrintable(text));
  }
  void key(int k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    window_->activateWindow();
    QTRY_VERIFY(QApplication::activeWindow() == window_.get());
    QTest::keyClick(window_.get(), Qt::Key(k), m);
  }
  void toggleCdtMode() { key(Qt::Key_D, Qt::ControlModifier | Qt::ShiftModifier); }
  // The invariant of CDT mode.
  bool tableIsRasterization() const {
    return doc()->cdt() && doc()->table() == doc()->cdt()->rasterize();
  }
  // The view position of 8-bit colour (cb, cr) in the slice.
  QPointF slicePoint(double cb, double cr) const {
    const QRectF origin = slice()->cellRect(0, 0);  // bottom-left cell
    const double cell = origin.width();
    return QPointF(origin.left() + cb / 4.0 * cell, origin.bottom() - cr / 4.0 * cell);
  }
  // Strokes along the rows of a ball's interior (its truth eroded by one pixel, so
  // that no field colour gets in), with the smallest brush.
  void paintBall(const ctab::ClassImage& truth) {
    window_->brush()->setImageRadius(0);
    auto inside = [&](int x, int y) {
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= truth.width || v >= truth.height || truth.at(u, v) != 1)
            return false;
        }
      return true;
    };
    for (int y = 0; y < truth.height; ++y) {
      int first = -1, last = -1;
      for (int x = 0; x < truth.width; ++x)
        if (inside(x, y)) {
          if (first < 0) first = x;
          last = x;
        }
      if (first >= 0) drag(canvas(), {viewPoint(canvas(), first, y), viewPoint(canvas(), last, y)});
      QVERIFY(tableIsRasterization());
    }
  }
  // The ball pixels of the current frame that the table gives orange.
  std::vector<bool> detected(const ctab::ClassImage& truth) const {
    const ctab::ImageView view = window_->frames()->current()->view();
    std::vector<bool> out;
    for (int y = 0; y < truth.height; ++y)
      for (int x = 0; x < truth.width; ++x) {
        if (truth.at(x, y) != 1) continue;
        std::uint8_t p[3];
        ctab::pixelAt(view, x, y, p);
        out.push_back(doc()->table().classify(p[0], p[1], p[2]) & 1);
      }
    return out;
  }
  static double fraction(const std::vector<bool>& v) {
    return double(std::count(v.begin(), v.end(), true)) / double(v.size());
  }

 private slots:
  void init() {
    isolateSettings();
    QVERIFY(dir_.isValid());
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void cleanup() {
    doc()->undoStack()->setClean();
    window_.reset();
  }

  void theConversionSaysHowManyCellsChangeFirst() {
    // The default table plus two orange cells far apart at one level: no rectangle
    // holds them without more.
    auto loaded = ctab::loadTable(sourcePath("resources/default.ctab").toStdString());
    QVERIFY(loaded.ok());
    (void)loaded->table.setCell(ctab::cellIndex(ctab::CellCoord{30, 10, 50}), 1);
    (void)loaded->table.setCell(ctab::cellIndex(ctab::CellCoord{30, 40, 20}), 1);
    doc()->reset(loaded.value());
    const ctab::ColorTable before = doc()->table();
    const auto expected = ctab::ColorDetectionTable::fromTable(before, doc()->classes());
    const std::size_t changes = ctab::diff(before, expected.rasterize()).size();
    QVERIFY(changes > 0);
    // Cancel first: nothing happens.
    QPointer<QTimer> cancel = answerNextDialog(
        [](QWidget* w) { static_cast<QMessageBox*>(w)->button(QMessageBox::Cancel)->click(); });
    toggleCdtMode();
    QVERIFY(!doc()->isCdtMode());
    QVERIFY(!action("CDT Mode")->isChecked());
    QString text;
    QPointer<QTimer> convert = answerNextDialog([&](QWidget* w) {
      QCOMPARE(w->objectName(), QString("cdtConvertBox"));
      text = static_cast<QMessageBox*>(w)->text();
      static_cast<QMessageBox*>(w)->button(QMessageBox::Ok)->click();
    });
    toggleCdtMode();
    QVERIFY2(text.contains(QLocale().toString(int(changes))), qPrintable(text));
    QVERIFY(doc()->isCdtMode());
    QVERIFY(*doc()->cdt() == expected);
    QVERIFY(tableIsRasterization());
    QVERIFY(window_->windowTitle().contains("[CDT]"));
    QVERIFY(!action("Grow Class")->isEnabled());
    // Only more: every cell keeps its classes.
    for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); ++i)
      if ((before.cell(i) & ~doc()->table().cell(i)) != 0) QFAIL("a cell lost a class");
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!doc()->isCdtMode());
    QVERIFY(doc()->table() == before);
    QVERIFY(action("Grow Class")->isEnabled());
  }

  void paintingAndErasingKeepTheTableTheRectanglesRasterization() {
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    toggleCdtMode();  // an empty table converts without a question
    QVERIFY(doc()->isCdtMode());
    const ctab::ColorTable empty = doc()->table();
    auto truth =
        ctab::loadLabelImage(sourcePath("sample_images/truth/scene_001.pgm").toStdString());
    QVERIFY(truth.ok());
    paintBall(truth.value());
    // The interior's colours, grown into rectangles, take most of the ball (its rim
    // is blurred with the field).
    QVERIFY2(fraction(detected(truth.value())) > 0.6,
             qPrintable(QString::number(fraction(detected(truth.value())))));
    const ctab::ColorTable painted = doc()->table();
    const ctab::ColorDetectionTable paintedCdt = *doc()->cdt();
    // Erase over a few ball pixels: those pixels are unclassified afterwards.
    key(Qt::Key_E);
    const ctab::ImageView view = window_->frames()->current()->view();
    int bx = -1, by = -1;
    for (int y = 0; y < truth->height && bx < 0; ++y)
      for (int x = 0; x < truth->width; ++x)
        if (truth->at(x, y) == 1 && truth->at(x + 1, y) == 1 && truth->at(x + 2, y) == 1) {
          bx = x + 1, by = y + 1;
          break;
        }
    drag(canvas(), {viewPoint(canvas(), bx, by)});
    QVERIFY(tableIsRasterization());
    std::uint8_t p[3];
    ctab::pixelAt(view, bx, by, p);
    QCOMPARE(doc()->table().classify(p[0], p[1], p[2]) & 1, 0);
    // The cut is the core's: deleteCell of that pixel's cell.
    ctab::ColorDetectionTable expected = paintedCdt;
    expected.deleteCell(0, ctab::cellIndex(p[0], p[1], p[2]));
    QVERIFY(*doc()->cdt() == expected);
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->table() == painted);
    QVERIFY(*doc()->cdt() == paintedCdt);
    // Every stroke back: the empty table, still in CDT mode.
    while (doc()->undoStack()->index() > 1)
      key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->table() == empty);
    QVERIFY(tableIsRasterization());
  }

  void draggingAnEdgeMovesOneSideAsOneUndoStep() {
    toggleCdtMode();
    window_->slicePanel()->setLevel(40);  // CDT level 20
    key(Qt::Key_1);
    key(Qt::Key_A);
    window_->brush()->setColourRadius(0);
    // Paint a block of cells, Cb cells 20-29, Cr cells 30-35: one rectangle.
    drag(slice(), {slice()->cellRect(20, 30).center().toPoint(),
                   slice()->cellRect(29, 35).center().toPoint()});
    QVERIFY(tableIsRasterization());
    const auto start = doc()->cdt()->rect(0, 20);
    QVERIFY(start.has_value());
    QCOMPARE(int(start->cbMax), 29 * 4);  // grown just enough to meet the last cell
    const int steps = doc()->undoStack()->index();
    // Hovering the right edge shows the resize cursor; dragging it moves cbMax only.
    const QPoint edge = slicePoint(start->cbMax + 1, (start->crMin + start->crMax) / 2.0).toPoint();
    // A hover as mouse tracking delivers it: QTest::mouseMove warps the real pointer on
    // X11, whose motion event may arrive after the check.
    moveWithButton(slice(), edge, Qt::NoButton);
    QCOMPARE(slice()->cursor().shape(), Qt::SizeHorCursor);
    const QPoint farther =
        slicePoint(start->cbMax + 1 + 40, (start->crMin + start->crMax) / 2.0).toPoint();
    drag(slice(), {edge, (edge + farther) / 2, farther});
    const auto moved = doc()->cdt()->rect(0, 20);
    QVERIFY(moved.has_value());
    QVERIFY2(std::abs(int(moved->cbMax) - (start->cbMax + 40)) <= 2,
             qPrintable(QString::number(moved->cbMax)));
    QCOMPARE(moved->cbMin, start->cbMin);
    QCOMPARE(moved->crMin, start->crMin);
    QCOMPARE(moved->crMax, start->crMax);
    QVERIFY(tableIsRasterization());
    QCOMPARE(doc()->undoStack()->index(), steps + 1);  // the whole drag, one step
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(doc()->cdt()->rect(0, 20) == start);
    QVERIFY(tableIsRasterization());
  }

  void cdtFilesOpenInCdtModeAndSaveTheirRectangles() {
    toggleCdtMode();
    window_->slicePanel()->setLevel(12);
    key(Qt::Key_2);
    drag(slice(), {slice()->cellRect(5, 50).center().toPoint(),
                   slice()->cellRect(9, 55).center().toPoint()});
    const ctab::ColorDetectionTable made = *doc()->cdt();
    const QString path = dir_.filePath("yellow.cdt");
    QVERIFY(doc()->saveAs(path).ok());
    auto onDisk = ctab::loadCdt(path.toStdString());
    QVERIFY(onDisk.ok());
    QVERIFY(onDisk->cdt == made);
    window_->openTable(sourcePath("resources/default.ctab"));
    QVERIFY(!doc()->isCdtMode());
    QVERIFY(window_->openTable(path));
    QVERIFY(doc()->isCdtMode());
    QVERIFY(*doc()->cdt() == made);
    QVERIFY(tableIsRasterization());
    QVERIFY(action("CDT Mode")->isChecked());
    // Back to free painting: the cells stay, and Save asks for a .ctab.
    const ctab::ColorTable cells = doc()->table();
    toggleCdtMode();
    QVERIFY(!doc()->isCdtMode());
    QVERIFY(doc()->table() == cells);
    QVERIFY(!doc()->saveAs(path).ok());  // a free table is no .cdt
  }

  void pictureBsBallGrowsTheRectanglesOfPictureAs() {
    // Picture A, and picture B: another scene under dimmer, warmer light.
    ctab::SceneParams params;
    params.seed = 3;
    const ctab::RenderedScene a = ctab::renderScene(params);
    params.seed = 4;
    ctab::RenderedScene b = ctab::renderScene(params);
    for (std::size_t i = 0; i < b.image.pixels.size(); i += 3) {
      b.image.pixels[i] = std::uint8_t(b.image.pixels[i] * 0.7 + 8);
      b.image.pixels[i + 1] = std::uint8_t(std::max(0, b.image.pixels[i + 1] - 8));
      b.image.pixels[i + 2] = std::uint8_t(std::min(255, b.image.pixels[i + 2] + 6));
    }
    const QString pathA = dir_.filePath("a.png"), pathB = dir_.filePath("b.png");
    QVERIFY(ctab::writeImagePng(pathA.toStdString(), a.image.view()).ok());
    QVERIFY(ctab::writeImagePng(pathB.toStdString(), b.image.view()).ok());
    window_->openFrames({pathA, pathB});
    settle(*window_);
    toggleCdtMode();
    key(Qt::Key_1);
    key(Qt::Key_A);

    paintBall(a.truth);
    const std::vector<bool> aAfterA = detected(a.truth);
    key(Qt::Key_PageDown);
    settle(*window_);
    const std::vector<bool> bAfterA = detected(b.truth);
    qInfo("ball pixels detected: A after A %.3f, B after A %.3f", fraction(aAfterA),
          fraction(bAfterA));
    QVERIFY2(fraction(aAfterA) > 0.6, qPrintable(QString::number(fraction(aAfterA))));
    QVERIFY2(fraction(bAfterA) < 0.3, qPrintable(QString::number(fraction(bAfterA))));

    paintBall(b.truth);
    const std::vector<bool> bAfterB = detected(b.truth);
    QVERIFY2(fraction(bAfterB) > 0.6, qPrintable(QString::number(fraction(bAfterB))));
    key(Qt::Key_PageUp);
    settle(*window_);
    const std::vector<bool> aAfterB = detected(a.truth);
    qInfo("ball pixels detected: B after B %.3f, A after B %.3f", fraction(bAfterB),
          fraction(aAfterB));
    // The rectangles only grew: every pixel of A detected before still is.
    for (std::size_t i = 0; i < aAfterA.size(); ++i)
      if (aAfterA[i] && !aAfterB[i]) QFAIL("a ball pixel of picture A was lost");
    QVERIFY(tableIsRasterization());
  }
};

QTEST_MAIN(TestEditorCdt)
#include "test_editor_cdt.moc"
