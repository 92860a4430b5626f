// A first table from clicks (issue 22), as the editor rebuilds it after every click:
// 8 classes and 10,000 samples (clustered as the pixels of clicks on objects are).
// Target: at most 30 ms. Baseline in the same run: the brute-force nearest sample over
// the distinct sample cells, restricted to the cells within the reach.
#include <algorithm>
#include <array>
#include <benchmark/benchmark.h>
#include <cmath>
#include <random>

#include "ctab/autocalibration.h"
#include "ctab/brush_sampling.h"
#include "ctab/click_samples.h"

#include "synthetic_scene.h"

namespace {

std::vector<ctab::ColourSample> clickedSamples(int classes, int count) {
  std::mt19937 rng(22);
  std::vector<ctab::ColourSample> samples;
  std::uniform_int_distribution<int> centre(40, 215), spread(-10, 10);
  std::vector<std::array<int, 3>> centres;
  for (int c = 0; c < classes; ++c)
    centres.push_back({centre(rng), centre(rng), centre(rng)});
  for (int i = 0; i < count; ++i) {
    const int c = i % classes;
    auto v = [&](int k) {
      return std::uint8_t(
          std::clamp(centres[std::size_t(c)][std::size_t(k)] + spread(rng), 0, 255));
    };
    samples.push_back({ctab::Ycbcr{v(0), v(1), v(2)}, c});
  }
  return samples;
}

void BM_Autocalibrate(benchmark::State& state) {
  const auto samples = clickedSamples(int(state.range(0)), int(state.range(1)));
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::autocalibrate(samples, {}).data());
}
BENCHMARK(BM_Autocalibrate)
    ->Args({8, 10000})
    ->Args({8, 100})
    ->Args({2, 100})
    ->Unit(benchmark::kMillisecond);

// The worst case: samples of every class spread over the whole colour space, so each
// class's distances cover the whole grid.
void BM_AutocalibrateSpread(benchmark::State& state) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<ctab::ColourSample> samples;
  for (int i = 0; i < 10000; ++i)
    samples.push_back(
        {ctab::Ycbcr{std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), std::uint8_t(byte(rng))},
         i % 8});
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::autocalibrate(samples, {}).data());
}
BENCHMARK(BM_AutocalibrateSpread)->Unit(benchmark::kMillisecond);

// The baseline: the same table by brute force over the distinct sample cells of each
// class, for the clustered 8 x 10,000 (what the fast path replaces).
void BM_AutocalibrateBruteForce(benchmark::State& state) {
  const auto samples = clickedSamples(8, 10000);
  const ctab::AutocalOptions o;
  for (auto _ : state) {
    std::array<std::vector<ctab::CellCoord>, 8> cells;
    for (const auto& s : samples) {
      const auto c = ctab::cellCoord(ctab::cellIndex(s.colour.y, s.colour.cb, s.colour.cr));
      auto& v = cells[std::size_t(s.classBit)];
      bool seen = false;
      for (const auto& x : v)
        seen = seen || (x.y == c.y && x.cb == c.cb && x.cr == c.cr);
      if (!seen) v.push_back(c);
    }
    std::vector<ctab::ClassBits> out(std::size_t(ctab::kTableCells), 0);
    for (std::uint32_t i = 0; i < std::uint32_t(ctab::kTableCells); ++i) {
      const auto cell = ctab::cellCoord(i);
      std::array<double, 8> nearest;
      nearest.fill(1e300);
      for (int k = 0; k < 8; ++k)
        for (const auto& x : cells[std::size_t(k)])
          nearest[std::size_t(k)] =
              std::min(nearest[std::size_t(k)], ctab::cellDistance(cell, x, o.yWeight));
      const double best = *std::min_element(nearest.begin(), nearest.end());
      if (best > o.distance) continue;
      for (int k = 0; k < 8; ++k)
        if (nearest[std::size_t(k)] <= best + o.margin) out[i] |= ctab::ClassBits(1u << k);
    }
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_AutocalibrateBruteForce)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

// The calibrate mode's preview under the cursor (issue 29), run at every mouse move:
// what a click would change, on the table and on the frame's pixels. The calibration
// holds one click (a 3-pixel dab, the clicks' radius) on a pixel of each of the scene's
// classes but green; the hovered click is the first on the field, which turns most of
// the frame green (the case the preview is for). Argument: the scene's scale (1:
// 640x480, 2: 1280x960). Target: the live preview's 16 ms. Baseline in the same run:
// the same answer by building the table again with the click (no fields kept).
struct HoverCase {
  ctab::bench::SyntheticScene scene;
  std::vector<ctab::ColourSample> samples, click;
  explicit HoverCase(int scale) : scene(ctab::bench::makeFieldScene(scale, false)) {
    const ctab::ImageView view = scene.image.view();
    const ctab::DabOptions dab{3, 3, ctab::DabShape::Connected};
    auto dabAt = [&](int x, int y, int classBit) {
      return ctab::colourSamplesOf(view, ctab::selectDab(view, x + 0.5, y + 0.5, dab), classBit);
    };
    const int green = scene.classes.indexOf("green").value_or(0);
    // For each class, the middle one of its pixels (in raster order), inside its object
    // rather than on an edge, where a connected dab takes few pixels.
    for (int c = 0; c < scene.classes.size(); ++c) {
      if (c == green) continue;
      std::vector<std::pair<int, int>> at;
      for (int y = 0; y < view.height; y += 3)
        for (int x = 0; x < view.width; x += 3) {
          std::uint8_t p[3];
          ctab::pixelAt(view, x, y, p);
          if (scene.table.classify(p[0], p[1], p[2]) == ctab::ClassBits(1u << c))
            at.push_back({x, y});
        }
      if (at.empty()) continue;
      const auto [x, y] = at[at.size() / 2];
      const auto taught = dabAt(x, y, c);
      samples.insert(samples.end(), taught.begin(), taught.end());
    }
    // The field below the centre circle: green, as a user's next click would be.
    click = dabAt(view.width / 2 + view.width / 7, view.height / 2 + view.height / 5, green);
  }
};

void BM_HoverPreview(benchmark::State& state) {
  const HoverCase hover(int(state.range(0)));
  const ctab::Autocalibration calibration(hover.samples, {});
  std::size_t cells = 0, pixels = 0;
  for (auto _ : state) {
    const ctab::ClickEffect effect =
        ctab::clickEffect(calibration, nullptr, hover.click, hover.scene.image.view());
    cells = effect.cells.size();
    pixels = effect.pixels.count();
    benchmark::DoNotOptimize(pixels);
  }
  state.counters["cells"] = double(cells);
  state.counters["pixels"] = double(pixels);
  state.counters["samples"] = double(hover.samples.size());
}
BENCHMARK(BM_HoverPreview)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_HoverPreviewByRebuild(benchmark::State& state) {
  const HoverCase hover(int(state.range(0)));
  std::vector<ctab::ColourSample> withClick = hover.samples;
  withClick.insert(withClick.end(), hover.click.begin(), hover.click.end());
  for (auto _ : state)
    benchmark::DoNotOptimize(ctab::autocalibrate(withClick, {}).data());
}
BENCHMARK(BM_HoverPreviewByRebuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
