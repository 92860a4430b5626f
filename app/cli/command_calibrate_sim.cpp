// ctab calibrate-sim: strokes to calibrate (issue 22). A deterministic simulated user
// calibrates the labelled frames from an empty table with each strategy; one line per
// strategy `STRATEGY strokes_to_goal=N final_iou=X` (N none when the limit came
// first), a CSV of every step and a plot of IoU against strokes in --out.
#include <filesystem>
#include <memory>

#include "ctab/calibration_sim.h"
#include "ctab/table_io.h"

#include "command.h"
#include "frame_input.h"
#include "truth_input.h"

namespace ctab::cli {
namespace {

namespace fs = std::filesystem;

struct SimCommandOptions {
  std::vector<std::string> inputs;
  TruthOptions truth;
  FrameOptions frames;
  std::string heldout;
  std::string out;
  std::string strategies;
  double goal = -1;
  int maxStrokes = 60;
  SimOptions sim;
};

// The frames and their truth; the storage of their pixels stays in `store`.
Result<std::vector<LabelledView>> loadViews(const std::vector<std::string>& inputs,
                                            const FrameFormat& format, const TruthOptions& truth,
                                            const std::optional<TruthMapping>& mapping,
                                            std::vector<LabelledFrame>& store) {
  std::vector<LabelledView> views;
  store.reserve(store.size() + inputs.size());
  for (const std::string& input : inputs) {
    auto labelled = loadLabelledFrame(input, format, truth, mapping);
    if (!labelled) return labelled.error();
    store.push_back(std::move(labelled.value()));
  }
  for (std::size_t i = store.size() - inputs.size(); i < store.size(); ++i)
    views.push_back({store[i].frame.view, store[i].truth});
  return views;
}

// The image files of a folder, in name order (the held-out frames); with a truth map
// that names labels by suffix, only the images (stems ending in its FROM suffix).
std::vector<std::string> framesIn(const std::string& dir, const std::optional<TruthMapping>& mapping) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    const std::string stem = e.path().stem().string();
    const std::string from = mapping ? mapping->fromSuffix : std::string();
    const bool image = from.empty() || (stem.size() >= from.size() &&
                                        stem.compare(stem.size() - from.size(), from.size(), from) == 0);
    if (e.is_regular_file() && image &&
        (ext == ".png" || ext == ".jpg" || ext == ".bmp" || ext == ".yuyv" || ext == ".yuv"))
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

int runSim(const SimCommandOptions& options) {
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  if (Status s = validate(options.sim.autocal); !s) return fail(s.error().message);
  std::vector<CalibrationStrategy> strategies;
  std::size_t start = 0;
  while (start <= options.strategies.size() && !options.strategies.empty()) {
    const std::size_t comma = options.strategies.find(',', start);
    const std::string name = options.strategies.substr(start, comma - start);
    const auto s = strategyNamed(name);
    if (!s) {
      std::string known;
      for (CalibrationStrategy k : allStrategies()) known += (known.empty() ? "" : ", ") + std::string(strategyName(k));
      return fail("--strategy: unknown strategy '" + name + "' (strategies: " + known + ")");
    }
    strategies.push_back(*s);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (strategies.empty()) strategies = allStrategies();
  const ClassSet classes = ClassSet::defaults();
  auto mapping = loadTruthMapping(options.truth, classes);
  if (!mapping) return fail(mapping.error().message);
  std::vector<LabelledFrame> store;
  auto frames = loadViews(options.inputs, format.value(), options.truth, mapping.value(), store);
  if (!frames) return fail(frames.error().message);
  std::vector<LabelledView> heldout;
  if (!options.heldout.empty()) {
    const std::vector<std::string> files = framesIn(options.heldout, mapping.value());
    if (files.empty()) return fail(options.heldout + ": no frames to hold out");
    // Their truth: DIR/truth as ctab render writes it, or beside them through the map.
    TruthOptions truth = options.truth;
    truth.dir = fs::is_directory(fs::path(options.heldout) / "truth")
                    ? (fs::path(options.heldout) / "truth").string()
                    : options.heldout;
    auto views = loadViews(files, format.value(), truth, mapping.value(), store);
    if (!views) return fail(views.error().message);
    heldout = std::move(views.value());
  }
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (!fs::is_directory(options.out)) return fail(options.out + ": cannot create the folder");

  const LearnedBest learned = learnedBestMeanIou(frames.value());
  const double goal = options.goal > 0 ? options.goal : 0.95 * learned.meanIou;
  std::printf("ctab learn on these frames' truth: mean IoU %.4f (%s); goal %.4f\n",
              learned.meanIou, modeName(learned.mode), goal);
  std::vector<SimRun> runs;
  for (CalibrationStrategy s : strategies) {
    runs.push_back(simulateCalibration(s, frames.value(), heldout, options.sim, goal, options.maxStrokes));
    const SimRun& run = runs.back();
    // The table each strategy ended with, to look at and to score (ctab eval).
    TableDocument doc{classes, run.table, {{"notes", std::string("ctab calibrate-sim, strategy ") + strategyName(s)}}};
    if (auto saved = saveTable((fs::path(options.out) / (std::string(strategyName(s)) + ".ctab")).string(), doc); !saved)
      return fail(saved.error().message);
    std::printf("%s strokes_to_goal=%s final_iou=%.4f\n", strategyName(s),
                run.strokesToGoal ? std::to_string(*run.strokesToGoal).c_str() : "none",
                run.finalIou());
    std::fflush(stdout);
  }
  if (Status s = writeSimCsv((fs::path(options.out) / "calibrate-sim.csv").string(), runs); !s)
    return fail(s.error().message);
  if (Status s = writeSimPlot((fs::path(options.out) / "calibrate-sim.png").string(), runs, goal); !s)
    return fail(s.error().message);
  return kExitOk;
}

}  // namespace

Command addCalibrateSimCommand(CLI::App& app) {
  auto options = std::make_shared<SimCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate-sim",
      "Strokes to calibrate: a deterministic simulated user makes a table from nothing on "
      "labelled frames, each stroke at the innermost pixel of the largest wrongly "
      "classified region, until the mean IoU reaches the goal; for our brush (ambiguous, "
      "plain, modefilter), our first table from clicks (autocal) and other teams' methods "
      "(ssl-vision, runswift, bhuman2009). Prints STRATEGY strokes_to_goal=N final_iou=X.");
  addTruthOptions(*sub, options->truth);
  addFrameOptions(*sub, options->frames);
  sub->add_option("--heldout", options->heldout,
                  "Frames scored but never stroked on (their truth in DIR/truth, or beside them "
                  "through --truth-map)");
  sub->add_option("--radius", options->sim.radius, "R: the dab's image radius in pixels")
      ->capture_default_str();
  sub->add_option("--colour-radius", options->sim.colourRadius, "C: the brush's colour radius in cells")
      ->capture_default_str();
  sub->add_option("--goal", options->goal,
                  "The mean IoU to reach (default: 0.95 of ctab learn's best on these frames)");
  sub->add_option("--max-strokes", options->maxStrokes, "The stroke limit")->capture_default_str();
  sub->add_option("--strategy", options->strategies,
                  "Strategies, comma-separated (default: all): ambiguous, plain, modefilter, "
                  "autocal, ssl-vision, runswift, bhuman2009");
  sub->add_option("--distance", options->sim.autocal.distance, "autocal's reject distance D")
      ->capture_default_str();
  sub->add_option("--margin", options->sim.autocal.margin, "autocal's margin M")->capture_default_str();
  sub->add_option("--y-weight", options->sim.autocal.yWeight, "autocal's weight W on Y")
      ->capture_default_str();
  sub->add_option("--out", options->out, "Folder for calibrate-sim.csv and calibrate-sim.png")
      ->required();
  sub->add_option("INPUT", options->inputs, "Labelled frames: PNG, JPEG, BMP, or raw with --raw")
      ->required();
  return {sub, [options]() { return runSim(*options); }};
}

}  // namespace ctab::cli
