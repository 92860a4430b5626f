// Rolling-shutter compensation speed (issue 8's targets, one thread): correcting
// 1,000 points with either model, building the remap of a 640x480 frame and
// applying it. The motion: a camera tilted 20 degrees panning at 300 deg/s and
// nodding at 100 deg/s, so that both models do all their work.
#include <benchmark/benchmark.h>
#include <random>

#include "ctab/compensation.h"
#include "ctab/correction_warp.h"

#include "synthetic_scene.h"

namespace {

using namespace ctab;

constexpr double kDeg = 3.14159265358979323846 / 180;

RollingShutterMotion benchMotion() {
  MotionSpec spec;
  spec.camera = {500, 319.5, 239.5, 640, 480};
  spec.rCur = rotationFromPanTiltRoll(0.2, 20 * kDeg, 0);
  spec.rPrev = rotationFromPanTiltRoll(0.2 - 10 * kDeg, (20 - 100.0 / 30) * kDeg, 0);
  return RollingShutterMotion::create(spec).value();
}

std::vector<Point2> benchPoints() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(0, 639), y(0, 479);
  std::vector<Point2> points(1000);
  for (Point2& p : points)
    p = {x(rng), y(rng)};
  return points;
}

void BM_CorrectPoints(benchmark::State& state, CompensationModel model) {
  const auto motion = benchMotion();
  const auto input = benchPoints();
  std::vector<Point2> points;
  for (auto _ : state) {
    points = input;
    if (!motion.correctAll(points, model)) state.SkipWithError("a point failed");
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(input.size()));
}

void BM_UncorrectPoints(benchmark::State& state, CompensationModel model) {
  const auto motion = benchMotion();
  std::vector<Point2> input = benchPoints();
  std::vector<Point2> points;
  for (auto _ : state) {
    points = input;
    if (!motion.uncorrectAll(points, model)) state.SkipWithError("a point failed");
    benchmark::DoNotOptimize(points.data());
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(input.size()));
}

void BM_BuildRemap640x480(benchmark::State& state, CompensationModel model) {
  const auto motion = benchMotion();
  for (auto _ : state) {
    auto warp = CorrectionWarp::build(motion, model);
    benchmark::DoNotOptimize(warp);
  }
}

void BM_ApplyRemap640x480(benchmark::State& state) {
  const auto motion = benchMotion();
  const auto warp = CorrectionWarp::build(motion, CompensationModel::Exact).value();
  const auto scene = bench::makeFieldScene(1, false);
  YcbcrImage corrected;
  for (auto _ : state) {
    if (!warp.apply(scene.image.view(), corrected)) state.SkipWithError("apply failed");
    benchmark::DoNotOptimize(corrected.pixels.data());
  }
}

BENCHMARK_CAPTURE(BM_CorrectPoints, paper, CompensationModel::Paper)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CorrectPoints, exact, CompensationModel::Exact)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_UncorrectPoints, paper, CompensationModel::Paper)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_UncorrectPoints, exact, CompensationModel::Exact)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BuildRemap640x480, paper, CompensationModel::Paper)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildRemap640x480, exact, CompensationModel::Exact)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApplyRemap640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
