// Segmentation speed: classify-only, every mode, the CMVision design and OpenCV's
// connected components, on the synthetic field scene (640x480, also half ambiguous
// and 1280x960), on the speckle scene (ambiguity as single pixels and short runs) and
// on B-Human's 160 real Nao frames when ../shared is present (also with the table's
// classes grown by one and two cells, ambiguous where they meet).
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "ctab/image_io.h"
#include "ctab/segmentation.h"
#include "ctab/table_io.h"

#include "cmvision_baseline.h"
#include "segmentation/row_kernels.h"
#include "synthetic_scene.h"

namespace {

using namespace ctab;

struct Frames {
  ColorTable table;
  std::vector<LoadedImage> images;
};

const bench::SyntheticScene& scene(int scale, bool halfAmbiguous) {
  static std::map<std::pair<int, bool>, bench::SyntheticScene> cache;
  auto key = std::make_pair(scale, halfAmbiguous);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, bench::makeFieldScene(scale, halfAmbiguous)).first;
  return it->second;
}

// Eight speckle frames (seeds 1-8, one table) taken in turn: on a single repeated
// frame the branch predictor learns the frame's outcomes within a thousand rounds
// and the labelling sweep runs twice as fast as on any new frame.
constexpr int kSpeckleFrames = 8;

const std::vector<bench::SyntheticScene>& speckleScenes() {
  static const std::vector<bench::SyntheticScene> scenes = [] {
    std::vector<bench::SyntheticScene> v;
    for (int seed = 1; seed <= kSpeckleFrames; ++seed) {
      v.push_back(bench::makeSpeckleScene(static_cast<std::uint32_t>(seed)));
      // One table for all (a new table each frame would rebuild the classifier's
      // reordered copy every frame); the seed moves only pixels.
      if (!diff(v.front().table, v.back().table).empty()) std::abort();
    }
    return v;
  }();
  return scenes;
}

std::size_t ambiguousRuns(const RunList& runs) {
  return static_cast<std::size_t>(std::count_if(runs.runs.begin(), runs.runs.end(),
                                                [](const Run& r) { return isAmbiguous(r.cls); }));
}

const Frames& naoFrames() {
  static const Frames frames = [] {
    Frames f;
    const std::filesystem::path dir =
        std::filesystem::path(CTAB_SHARED_DIR) / "data/bhuman2009-nao";
    auto table = loadTable((dir / "coltable.c64").string());
    if (!table.ok()) return f;
    f.table = table->table;
    std::vector<std::filesystem::path> paths;
    for (const auto& e : std::filesystem::directory_iterator(dir / "frames"))
      paths.push_back(e.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      auto img = loadRawImage(p.string(), PixelFormat::YuyvMacroPixel, 320, 240);
      if (img.ok()) f.images.push_back(std::move(img.value()));
    }
    return f;
  }();
  return frames;
}

void reportStages(benchmark::State& state, const StageTimings& sum, std::int64_t frames) {
  const auto names = StageTimings::names();
  const auto values = sum.values();
  for (int i = 0; i < StageTimings::kStages; ++i)
    state.counters[std::string(names[static_cast<std::size_t>(i)]) + "_ms"] =
        values[static_cast<std::size_t>(i)] / static_cast<double>(frames);
}

// The Nao frames, or nullptr (and the benchmark marked skipped) without ../shared.
const Frames* naoFramesOrSkip(benchmark::State& state) {
  const Frames& f = naoFrames();
  if (!f.images.empty()) return &f;
  state.SkipWithError("../shared/data/bhuman2009-nao absent");
  return nullptr;
}

SegmentationMode modeOf(std::int64_t i) {
  return static_cast<SegmentationMode>(i);
}

// Segments one synthetic scene per iteration; reports the stages, blobs and runs.
void segmentScene(benchmark::State& state, const bench::SyntheticScene& s,
                  const SegmenterOptions& options) {
  Segmenter segmenter(options);
  Segmentation seg;
  StageTimings sum;
  for (auto _ : state) {
    (void)segmenter.segment(s.image.view(), s.table, seg);
    sum += seg.timings;
    benchmark::DoNotOptimize(seg.blobs.data());
  }
  reportStages(state, sum, state.iterations());
  state.counters["blobs"] = static_cast<double>(seg.blobs.size());
  state.counters["runs"] = static_cast<double>(seg.rawRuns.runs.size());
  state.counters["ambiguous_runs"] = static_cast<double>(ambiguousRuns(seg.rawRuns));
}

// Arguments: mode, scale, half ambiguous, kernels (0 best, 1 portable).
void BM_Segment_Scene(benchmark::State& state) {
  SegmenterOptions options;
  options.mode = modeOf(state.range(0));
  options.kernels = state.range(3) ? KernelChoice::Portable : KernelChoice::Best;
  segmentScene(state, scene(static_cast<int>(state.range(1)), state.range(2) != 0), options);
  state.SetLabel(std::string(modeName(options.mode)) + " " + kernelName(options.kernels));
}

void sceneArgs(benchmark::internal::Benchmark* b) {
  for (int mode = 0; mode < 3; ++mode)
    b->Args({mode, 1, 0, 0});
  for (int mode = 0; mode < 3; ++mode)
    b->Args({mode, 1, 1, 0});
  for (int mode = 0; mode < 2; ++mode)
    b->Args({mode, 1, 0, 1});
  for (int mode = 0; mode < 2; ++mode)
    b->Args({mode, 2, 0, 0});
  b->ArgNames({"mode", "scale", "half_ambiguous", "portable"});
}
BENCHMARK(BM_Segment_Scene)->Apply(sceneArgs)->Unit(benchmark::kMicrosecond);

// The speckle scene: argument mode.
void BM_Segment_Speckle(benchmark::State& state) {
  SegmenterOptions options;
  options.mode = modeOf(state.range(0));
  const auto& scenes = speckleScenes();
  const ColorTable& table = scenes.front().table;  // the frames share it
  Segmenter segmenter(options);
  Segmentation seg;
  StageTimings sum;
  std::size_t runs = 0, ambiguous = 0, blobs = 0, i = 0;
  for (auto _ : state) {
    const bench::SyntheticScene& s = scenes[i++ % scenes.size()];
    (void)segmenter.segment(s.image.view(), table, seg);
    sum += seg.timings;
    benchmark::DoNotOptimize(seg.blobs.data());
  }
  // Per frame, averaged over the eight (counted outside the timed loop).
  for (const auto& s : scenes) {
    (void)segmenter.segment(s.image.view(), table, seg);
    runs += seg.rawRuns.runs.size();
    ambiguous += ambiguousRuns(seg.rawRuns);
    blobs += seg.blobs.size();
  }
  reportStages(state, sum, state.iterations());
  state.counters["runs"] = static_cast<double>(runs) / scenes.size();
  state.counters["ambiguous_runs"] = static_cast<double>(ambiguous) / scenes.size();
  state.counters["blobs"] = static_cast<double>(blobs) / scenes.size();
  state.SetLabel(modeName(options.mode));
}
BENCHMARK(BM_Segment_Speckle)->DenseRange(0, 2)->ArgName("mode")->Unit(benchmark::kMicrosecond);

void BM_ClassifyOnly_Speckle(benchmark::State& state) {
  const auto& scenes = speckleScenes();
  ClassImage out;
  PixelClassifier classifier;
  std::size_t i = 0;
  for (auto _ : state) {
    const bench::SyntheticScene& s = scenes[i++ % scenes.size()];
    classifier.classify(s.image.view(), scenes.front().table, out);
    benchmark::DoNotOptimize(out.pixels.data());
  }
}
BENCHMARK(BM_ClassifyOnly_Speckle)->Unit(benchmark::kMicrosecond);

void BM_CMVisionDesign_Speckle(benchmark::State& state) {
  const auto& scenes = speckleScenes();
  bench::CmvisionBaseline cmv;
  std::size_t i = 0;
  for (auto _ : state) {
    const bench::SyntheticScene& s = scenes[i++ % scenes.size()];
    cmv.process(s.image.view(), scenes.front().table);
    benchmark::DoNotOptimize(cmv.regions().data());
  }
  state.counters["regions"] = static_cast<double>(cmv.regions().size());
}
BENCHMARK(BM_CMVisionDesign_Speckle)->Unit(benchmark::kMicrosecond);

// What the editor pays after every stroke before it segments again: one cell changed,
// so the classifier lays out its reordered copy of the table anew.
void BM_PrepareAfterTableChange(benchmark::State& state) {
  ColorTable table = scene(1, false).table;
  PixelClassifier classifier;
  std::uint32_t cell = 0;
  for (auto _ : state) {
    state.PauseTiming();
    table.setCell(cell, static_cast<ClassBits>(table.cell(cell) ^ 1));
    cell = (cell + 4099) % kTableCells;
    state.ResumeTiming();
    benchmark::DoNotOptimize(classifier.prepare(table));
  }
  state.SetLabel(kernelName(KernelChoice::Best));
}
BENCHMARK(BM_PrepareAfterTableChange)->Unit(benchmark::kMicrosecond);

// Arguments: scale, half ambiguous, kernels.
void BM_ClassifyOnly_Scene(benchmark::State& state) {
  const auto& s = scene(static_cast<int>(state.range(0)), state.range(1) != 0);
  const KernelChoice kernels = state.range(2) ? KernelChoice::Portable : KernelChoice::Best;
  ClassImage out;
  PixelClassifier classifier(kernels);
  for (auto _ : state) {
    classifier.classify(s.image.view(), s.table, out);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.SetLabel(kernelName(kernels));
}
BENCHMARK(BM_ClassifyOnly_Scene)
    ->Args({1, 0, 0})
    ->Args({1, 0, 1})
    ->Args({1, 1, 0})
    ->Args({2, 0, 0})
    ->ArgNames({"scale", "half_ambiguous", "portable"})
    ->Unit(benchmark::kMicrosecond);

// Each supported kernel set's classification of the scene, to compare the paths.
void BM_ClassifyKernels_Scene(benchmark::State& state) {
  const auto sets = detail::supportedKernels();
  if (static_cast<std::size_t>(state.range(0)) >= sets.size()) {
    state.SkipWithError("kernel set not supported on this CPU");
    return;
  }
  const detail::RowKernels& k = *sets[static_cast<std::size_t>(state.range(0))];
  const auto& s = scene(1, false);
  const ImageView view = s.image.view();
  ClassImage out(view.width, view.height);
  std::vector<ClassBits> reordered;
  detail::reorderForPext(s.table, reordered);
  const ClassBits* lut = k.pextOrderTable ? reordered.data() : s.table.data();
  for (auto _ : state) {
    for (int y = 0; y < view.height; ++y)
      k.classifyYCbCr444(view.row(y), lut, &out.pixels[static_cast<std::size_t>(y) * view.width],
                         view.width);
    benchmark::DoNotOptimize(out.pixels.data());
  }
  state.SetLabel(k.name);
}
BENCHMARK(BM_ClassifyKernels_Scene)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_CMVisionDesign_Scene(benchmark::State& state) {
  const auto& s = scene(static_cast<int>(state.range(0)), false);
  bench::CmvisionBaseline cmv;
  for (auto _ : state) {
    cmv.process(s.image.view(), s.table);
    benchmark::DoNotOptimize(cmv.regions().data());
  }
  state.counters["regions"] = static_cast<double>(cmv.regions().size());
}
BENCHMARK(BM_CMVisionDesign_Scene)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// OpenCV: the classified image, then connectedComponentsWithStats once per class.
void BM_OpenCVComponents_Scene(benchmark::State& state) {
  const auto& s = scene(static_cast<int>(state.range(0)), false);
  ClassImage classes;
  cv::Mat mask, labels, stats, centroids;
  int components = 0;
  PixelClassifier classifier;
  for (auto _ : state) {
    classifier.classify(s.image.view(), s.table, classes);
    const cv::Mat img(classes.height, classes.width, CV_8UC1, classes.pixels.data());
    components = 0;
    for (int c = 0; c < s.classes.size(); ++c) {
      cv::compare(img, cv::Scalar(1 << c), mask, cv::CMP_EQ);
      components += cv::connectedComponentsWithStats(mask, labels, stats, centroids, 4, CV_32S) - 1;
    }
    benchmark::DoNotOptimize(components);
  }
  state.counters["blobs"] = components;
}
BENCHMARK(BM_OpenCVComponents_Scene)->Arg(1)->Unit(benchmark::kMicrosecond);

// B-Human's real frames, one per iteration in turn: argument mode, kernels.
void BM_Segment_Nao(benchmark::State& state) {
  const Frames* frames = naoFramesOrSkip(state);
  if (!frames) return;
  const Frames& f = *frames;
  SegmenterOptions options;
  options.mode = modeOf(state.range(0));
  options.kernels = state.range(1) ? KernelChoice::Portable : KernelChoice::Best;
  Segmenter segmenter(options);
  Segmentation seg;
  StageTimings sum;
  std::size_t i = 0;
  for (auto _ : state) {
    (void)segmenter.segment(f.images[i].view, f.table, seg);
    sum += seg.timings;
    i = (i + 1) % f.images.size();
  }
  reportStages(state, sum, state.iterations());
  state.SetLabel(std::string(modeName(options.mode)) + " " + kernelName(options.kernels));
}
BENCHMARK(BM_Segment_Nao)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({0, 1})
    ->ArgNames({"mode", "portable"})
    ->Unit(benchmark::kMicrosecond);

// The Nao frames with B-Human's table's classes grown into each other (ambiguous
// where they meet): arguments mode, cells.
void BM_Segment_NaoGrown(benchmark::State& state) {
  const Frames* frames = naoFramesOrSkip(state);
  if (!frames) return;
  const Frames& f = *frames;
  static std::map<int, ColorTable> grown;
  const int cells = static_cast<int>(state.range(1));
  if (!grown.count(cells)) grown.emplace(cells, bench::dilateClasses(f.table, cells));
  const ColorTable& table = grown.at(cells);
  SegmenterOptions options;
  options.mode = modeOf(state.range(0));
  Segmenter segmenter(options);
  Segmentation seg;
  // Runs per frame, counted once outside the timed loop.
  std::size_t runs = 0, ambiguous = 0;
  for (const LoadedImage& image : f.images) {
    (void)segmenter.segment(image.view, table, seg);
    runs += seg.rawRuns.runs.size();
    ambiguous += ambiguousRuns(seg.rawRuns);
  }
  StageTimings sum;
  std::size_t i = 0;
  for (auto _ : state) {
    (void)segmenter.segment(f.images[i].view, table, seg);
    sum += seg.timings;
    i = (i + 1) % f.images.size();
  }
  reportStages(state, sum, state.iterations());
  const double frameCount = static_cast<double>(f.images.size());
  state.counters["runs"] = static_cast<double>(runs) / frameCount;
  state.counters["ambiguous_runs"] = static_cast<double>(ambiguous) / frameCount;
  state.SetLabel(modeName(options.mode));
}
BENCHMARK(BM_Segment_NaoGrown)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({0, 2})
    ->ArgNames({"mode", "cells"})
    ->Unit(benchmark::kMicrosecond);

void BM_ClassifyOnly_Nao(benchmark::State& state) {
  const Frames* frames = naoFramesOrSkip(state);
  if (!frames) return;
  const Frames& f = *frames;
  ClassImage out;
  PixelClassifier classifier;
  std::size_t i = 0;
  for (auto _ : state) {
    classifier.classify(f.images[i].view, f.table, out);
    benchmark::DoNotOptimize(out.pixels.data());
    i = (i + 1) % f.images.size();
  }
}
BENCHMARK(BM_ClassifyOnly_Nao)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
