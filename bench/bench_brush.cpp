// The brush's dab on a 640x480 frame (issue 19): which pixels a 20-pixel dab takes and
// their colours, as the editor computes them under the cursor at every mouse move.
// Baselines in the same run: the Disc dab (every pixel of the disc, the old brush) and
// a uniform frame, where a Connected dab fills its whole disc (its worst case).
#include <benchmark/benchmark.h>

#include "ctab/brush_sampling.h"
#include "synthetic_scene.h"

namespace {

const ctab::YcbcrImage& fieldFrame() {
  static const ctab::YcbcrImage image = ctab::bench::makeFieldScene(1, false).image;
  return image;
}

const ctab::YcbcrImage& uniformFrame() {
  static const ctab::YcbcrImage image = [] {
    ctab::YcbcrImage flat;
    flat.width = 640;
    flat.height = 480;
    flat.pixels.assign(640u * 480u * 3u, 0);
    for (std::size_t i = 0; i < flat.pixels.size(); i += 3) {
      flat.pixels[i] = 90;
      flat.pixels[i + 1] = 110;
      flat.pixels[i + 2] = 100;
    }
    return flat;
  }();
  return image;
}

// One dab and its colours, at points spread over the frame.
void dab(benchmark::State& state, const ctab::YcbcrImage& image, ctab::DabShape shape) {
  const ctab::DabOptions options{static_cast<double>(state.range(0)), ctab::DabOptions{}.tolerance, shape};
  std::size_t pixels = 0, i = 0;
  for (auto _ : state) {
    const double x = 30 + static_cast<double>((i * 97) % 580), y = 30 + static_cast<double>((i * 61) % 420);
    ++i;
    const ctab::PixelMask mask = ctab::selectDab(image.view(), x + 0.5, y + 0.5, options);
    const auto colours = ctab::coloursOf(image.view(), mask);
    benchmark::DoNotOptimize(colours.data());
    pixels += mask.count();
  }
  state.counters["pixels"] = static_cast<double>(pixels) / static_cast<double>(i);
}

void BM_DabConnectedField(benchmark::State& state) {
  dab(state, fieldFrame(), ctab::DabShape::Connected);
}
void BM_DabConnectedUniform(benchmark::State& state) {
  dab(state, uniformFrame(), ctab::DabShape::Connected);
}
void BM_DabDiscField(benchmark::State& state) {
  dab(state, fieldFrame(), ctab::DabShape::Disc);
}

// A mouse move of 20 pixels during a drag: one dab per pixel step.
void BM_StrokeConnectedField(benchmark::State& state) {
  const ctab::DabOptions options{static_cast<double>(state.range(0)), ctab::DabOptions{}.tolerance,
                                 ctab::DabShape::Connected};
  std::size_t i = 0;
  for (auto _ : state) {
    const double x = 30 + static_cast<double>((i * 97) % 560), y = 30 + static_cast<double>((i * 61) % 420);
    ++i;
    const auto mask = ctab::selectStroke(fieldFrame().view(), x, y, x + 20, y, options);
    benchmark::DoNotOptimize(ctab::coloursOf(fieldFrame().view(), mask).data());
  }
}

BENCHMARK(BM_DabConnectedField)->Arg(3)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DabConnectedUniform)->Arg(3)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DabDiscField)->Arg(3)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StrokeConnectedField)->Arg(3)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
