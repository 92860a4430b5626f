// The editor's live loop, timed through the real widgets on the offscreen platform
// (issue 7): from a mouse press on the image to the canvas having painted the new
// segmentation. And a live source (issue 23): an MJPEG video of the scene played at
// 30 frames a second with every view on (split original | resolved, blobs, the
// statistics and the colour space's frame marks), timed from each frame decoded on
// the capture thread to the canvas having painted it. The frame is the benchmark's 640x480 field
// scene, read as a raw 4:4:4 file so that its colours are exactly the table's; the brush has a
// 5-cell colour radius. Each iteration paints and the next erases the same cells, so every press
// changes the table as a user's strokes do.
#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "ctab/table_io.h"

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "flows/live_source_flow.h"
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
    // The paint that shows a segmentation is the first after it, in whichever
    // processEvents call it comes.
    QObject::connect(window.preview(), &SegmentationPreview::updated, &counter,
                     [this] { paintsAtUpdate = counter.paints; });
  }
  int paintsAtUpdate = 0;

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
    while (counter.paints == paintsAtUpdate)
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
  state.counters["paints_per_press"] = double(editor.counter.paints) / double(state.iterations());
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

// Runs the canvas's paint inside the filter, so that the time taken after it is the
// time the pixels were there, and notes each new live frame painted.
class LivePaintClock : public QObject {
 public:
  explicit LivePaintClock(LiveSourceFlow* live) : live_(live) {}
  std::vector<double> latenciesMs;
  std::uint64_t lastSequence = ~std::uint64_t{0};
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Paint) return false;
    static_cast<QObject*>(watched)->event(event);
    const ctab::FramePtr& shown = live_->shownFrame();
    if (shown && shown->sequence != lastSequence) {
      lastSequence = shown->sequence;
      const auto now = std::chrono::steady_clock::now();
      latenciesMs.push_back(
          std::chrono::duration<double, std::milli>(now - shown->decodedAt).count());
    }
    return true;
  }

 private:
  LiveSourceFlow* live_;
};

struct LiveSourceEditor {
  QTemporaryDir dir;
  MainWindow window;

  explicit LiveSourceEditor(int scale) {
    const auto scene = ctab::bench::makeFieldScene(scale, false);
    const QString table = dir.filePath("scene.ctab");
    ctab::TableDocument doc;
    doc.classes = scene.classes;
    doc.table = scene.table;
    if (!ctab::saveTable(table.toStdString(), doc).ok()) std::abort();
    // Two seconds of the scene as MJPEG, each frame shifted a little, as a panning
    // camera's would be.
    const std::vector<std::uint8_t> rgb = ctab::toRgb(scene.image.view());
    cv::Mat frame(scene.image.height, scene.image.width, CV_8UC3,
                  const_cast<std::uint8_t*>(rgb.data()));
    cv::cvtColor(frame, frame, cv::COLOR_RGB2BGR);
    const QString video = dir.filePath("scene.avi");
    cv::VideoWriter writer(video.toStdString(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, frame.size());
    if (!writer.isOpened()) std::abort();
    for (int i = 0; i < 60; ++i) {
      cv::Mat shifted;
      const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, i % 20, 0, 1, 0);
      cv::warpAffine(frame, shifted, shift, frame.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
      writer.write(shifted);
    }
    writer.release();
    window.resize(1280, 800);
    window.show();
    if (!window.openTable(table)) std::abort();
    window.editorActions()->viewSplit->setChecked(true);
    window.editorActions()->viewBlobs->setChecked(true);
    window.live()->setLooping(true);
    window.openSource(video);
    while (!window.live()->shownFrame())
      QApplication::processEvents(QEventLoop::AllEvents, 5);
  }
};

// One iteration per frame shown: its time is that frame's decode-to-pixels latency.
void runLiveSource(benchmark::State& state, int scale) {
  LiveSourceEditor editor(scale);
  LiveSourceFlow* live = editor.window.live();
  LivePaintClock clock(live);
  QWidget* resolved = editor.window.imageArea()->secondary();
  resolved->installEventFilter(&clock);
  for (int warm = 0; warm < 200; ++warm)  // a second of play before the clock starts
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  clock.latenciesMs.clear();
  const std::uint64_t capturedBefore = live->captured(), droppedBefore = live->dropped();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const std::size_t before = clock.latenciesMs.size();
    while (clock.latenciesMs.size() == before)
      QApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    state.SetIterationTime(clock.latenciesMs.back() / 1000.0);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> sorted = clock.latenciesMs;
  std::sort(sorted.begin(), sorted.end());
  state.counters["display_fps"] = double(clock.latenciesMs.size()) / seconds;
  state.counters["capture_fps"] = double(live->captured() - capturedBefore) / seconds;
  state.counters["dropped"] = double(live->dropped() - droppedBefore);
  state.counters["latency_median_ms"] = sorted[sorted.size() / 2];
  state.counters["latency_p95_ms"] = sorted[sorted.size() * 95 / 100];
  state.counters["segment_ms"] =
      editor.window.preview()->statistics().mean(StageStatistics::kRows - 1);
  resolved->removeEventFilter(&clock);
}

void BM_LiveSourceDecodedToPixels_640x480_30fps(benchmark::State& state) {
  runLiveSource(state, 1);
}
void BM_LiveSourceDecodedToPixels_1280x960_30fps(benchmark::State& state) {
  runLiveSource(state, 2);
}

BENCHMARK(BM_LiveSourceDecodedToPixels_640x480_30fps)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(150);
BENCHMARK(BM_LiveSourceDecodedToPixels_1280x960_30fps)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(150);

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
