// ctab bench: per-stage median times per frame for every mode, beside a classify-only
// pass measured in the same run. The last lines, one per mode, are a contract:
//   MODE total_ms=X classify_ms=Y ratio=Z
#include <algorithm>
#include <chrono>
#include <memory>

#include "ctab/table_io.h"

#include "command.h"
#include "frame_input.h"
#include "segment_options.h"

namespace ctab::cli {
namespace {

struct BenchOptions {
  std::string table;
  std::vector<std::string> inputs;
  SegmentFlags flags;
  FrameOptions frames;
  int rounds = 15;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int runBench(const BenchOptions& options) {
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  auto doc = loadTableSpec(options.table);
  if (!doc) return fail(doc.error().message);
  std::vector<LoadedImage> frames;
  for (const std::string& input : options.inputs) {
    auto frame = loadFrame(input, format.value());
    if (!frame) return fail(frame.error().message);
    frames.push_back(std::move(frame.value()));
  }
  const ColorTable& table = doc->table;
  const double perFrame = 1.0 / static_cast<double>(frames.size());
  using Clock = std::chrono::steady_clock;

  // Classify-only: the table lookup into a class image, nothing else.
  std::vector<double> classifyRounds;
  ClassImage classes;
  PixelClassifier classifier;  // its reordered table is built in round 0
  for (int round = 0; round <= options.rounds; ++round) {
    const auto start = Clock::now();
    for (const LoadedImage& f : frames)
      classifier.classify(f.view, table, classes);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (round > 0) classifyRounds.push_back(ms * perFrame);  // round 0 warms the caches
  }
  const double classifyMs = median(classifyRounds);

  std::printf("%zu frames of %dx%d, %d rounds, one thread, kernels %s\n", frames.size(),
              frames[0].view.width, frames[0].view.height, options.rounds,
              kernelName(KernelChoice::Best));
  std::printf("median ms per frame:\n%-11s", "mode");
  for (const char* name : StageTimings::names())
    std::printf(" %9s", name);
  std::printf(" %9s\n", "total");
  const SegmentationMode modes[] = {SegmentationMode::Ambiguous, SegmentationMode::Plain,
                                    SegmentationMode::ModeFilter};
  std::vector<double> totals;
  for (SegmentationMode mode : modes) {
    SegmenterOptions segOptions = toOptions(options.flags);
    segOptions.mode = mode;
    Segmenter segmenter(segOptions);
    Segmentation seg;
    std::vector<std::vector<double>> stages(StageTimings::kStages);
    std::vector<double> total;
    for (int round = 0; round <= options.rounds; ++round) {
      StageTimings sum;
      const auto start = Clock::now();
      for (const LoadedImage& f : frames) {
        (void)segmenter.segment(f.view, table, seg);  // frames were checked on loading
        sum += seg.timings;
      }
      const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      if (round == 0) continue;
      total.push_back(ms * perFrame);
      const auto summed = sum.values();
      for (int s = 0; s < StageTimings::kStages; ++s)
        stages[static_cast<std::size_t>(s)].push_back(summed[static_cast<std::size_t>(s)] *
                                                      perFrame);
    }
    std::printf("%-11s", modeName(mode));
    for (const auto& s : stages)
      std::printf(" %9.4f", median(s));
    totals.push_back(median(total));
    std::printf(" %9.4f\n", totals.back());
  }
  std::printf("%-11s %9.4f\n", "classify-only", classifyMs);
  for (std::size_t m = 0; m < std::size(modes); ++m)
    std::printf("%s total_ms=%.6f classify_ms=%.6f ratio=%.3f\n", modeName(modes[m]), totals[m],
                classifyMs, totals[m] / classifyMs);
  return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench",
      "Time every segmentation mode per stage on the inputs (median ms per frame, one "
      "thread), beside a classify-only pass of the same run.");
  sub->add_option("--table", options->table,
                  "Colour table (.ctab, .c64, .raw, .cdt, other teams'); FILE:NAME picks a table "
                  "of a .ctab set")
      ->required();
  addSegmentFlags(*sub, options->flags, false);
  addFrameOptions(*sub, options->frames);
  sub->add_option("--rounds", options->rounds, "Timed rounds over all inputs (default 15)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("INPUT", options->inputs, "Frames: PNG, JPEG, BMP, or raw with --raw")
      ->required();
  return {sub, [options]() { return runBench(*options); }};
}

}  // namespace ctab::cli
