// The editor's live loop, timed through the real widgets on the offscreen platform
// (issue 7): from a mouse press on the image to the canvas having painted the new
// segmentation. The frame is the benchmark's 640x480 field scene, read as a raw
// 4:4:4 file so that its colours are exactly the table's; the brush has a 5-cell
// colour radius. Each iteration paints and the next erases the same cells, so every
// press changes the table as a user's strokes do.
#include <benchmark/benchmark.h>
#include <cstdio>
#include <fstream>

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "main_window.h"
#include "preview/segmentation_preview.h"
#include "synthetic_scene.h"
#include "tools/brush_state.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"
#include "views/view_transform.h"

namespace {

using namespace studio;

// Counts the paint events a widget receives: "updated pixels" is the next one.
class PaintCounter : public QObject {
 public:
  int paints = 0;
  bool eventFilter(QObject*, QEvent* event) override {
    if (event->type() == QEvent::Paint) ++paints;
    return false;
  }
};

struct LiveEditor {
  QTemporaryDir dir;
  MainWindow window;
  PaintCounter counter;

  LiveEditor(int scale, bool halfAmbiguous) {
    const auto scene = ctab::bench::makeFieldScene(scale, halfAmbiguous);
    const QString table = dir.filePath("scene.ctab");
    const QString frame = dir.filePath("scene.yuv");
    ctab::TableDocument doc;
    doc.classes = scene.classes;
    doc.table = scene.table;
    if (!ctab::saveTable(table.toStdString(), doc).ok()) std::abort();
    std::ofstream(frame.toStdString(), std::ios::binary)
        .write(reinterpret_cast<const char*>(scene.image.pixels.data()),
               static_cast<std::streamsize>(scene.image.pixels.size()));
    window.resize(1280, 800);
    window.show();
    window.setFixedRawFormat(
        RawFrameFormat{ctab::PixelFormat::Ycbcr444, scene.image.width, scene.image.height});
    if (!window.openTable(table)) std::abort();
    window.openFrames({frame});
    if (window.frames()->count() != 1) std::abort();
    window.brush()->setColourRadius(5);
    window.brush()->setImageRadius(3);
    QApplication::processEvents();
    window.preview()->flush();
    window.imageArea()->primary()->installEventFilter(&counter);
  }

  // A press at image pixel (x, y), waited for until the canvas has painted the
  // segmentation it caused, then the release (the end of the one-press stroke).
  void press(QPoint pixel) {
    ImageCanvas* canvas = window.imageArea()->primary();
    const QPoint at = canvas->transform()->toView(QPointF(pixel) + QPointF(0.5, 0.5)).toPoint();
    const std::uint64_t updatesBefore = window.preview()->updates();
    QMouseEvent down(QEvent::MouseButtonPress, at, canvas->mapToGlobal(at), Qt::LeftButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &down);
    while (window.preview()->updates() == updatesBefore)
      QApplication::processEvents();
    const int paintsBefore = counter.paints;
    while (counter.paints == paintsBefore)
      QApplication::processEvents();
    QMouseEvent up(QEvent::MouseButtonRelease, at, canvas->mapToGlobal(at), Qt::LeftButton,
                   Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(canvas, &up);
  }
};

void runStrokes(benchmark::State& state, int scale, bool halfAmbiguous) {
  LiveEditor editor(scale, halfAmbiguous);
  const int w = editor.window.frames()->current()->view().width;
  const int h = editor.window.frames()->current()->view().height;
  // The field's centre: green under the brush, painted orange and erased in turn.
  const QPoint pixel(w / 2 + w / 7, h / 2 + h / 5);
  bool add = true;
  for (auto _ : state) {
    state.PauseTiming();
    editor.window.brush()->setMode(add ? ctab::PaintOp::Add : ctab::PaintOp::Clear);
    add = !add;
    state.ResumeTiming();
    editor.press(pixel);
  }
  state.counters["segment_ms"] =
      editor.window.preview()->statistics().mean(StageStatistics::kRows - 1);
}

void BM_StudioPressToPixels_640x480(benchmark::State& state) {
  runStrokes(state, 1, false);
}
void BM_StudioPressToPixels_640x480_Ambiguous(benchmark::State& state) {
  runStrokes(state, 1, true);
}
void BM_StudioPressToPixels_1280x960(benchmark::State& state) {
  runStrokes(state, 2, false);
}

BENCHMARK(BM_StudioPressToPixels_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StudioPressToPixels_640x480_Ambiguous)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_StudioPressToPixels_1280x960)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  // No display needed: the widgets render into the offscreen platform's buffers.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // the user's settings stay untouched
  QApplication::setOrganizationName("ColortableStudioBench");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
