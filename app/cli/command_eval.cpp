// ctab eval: how well a table segments labelled frames, in every mode. Per class:
// pixel precision, recall and IoU; per mode: pixel accuracy, mean IoU and ball
// detection. The last lines, one per mode, are for scripts:
//   MODE accuracy=A mean_iou=M ball_found=F/N ball_error_px=E
#include <filesystem>
#include <memory>
#include <optional>

#include "ctab/evaluation.h"
#include "ctab/image_io.h"
#include "ctab/lighting_sweep.h"
#include "ctab/table_io.h"

#include "command.h"
#include "frame_input.h"
#include "segment_options.h"
#include "truth_input.h"

namespace ctab::cli {
namespace {

struct EvalOptions {
  std::string table;
  std::vector<std::string> inputs;
  TruthOptions truth;
  FrameOptions frames;
  SegmentFlags flags;
  std::string ball = "orange";
  bool ballGiven = false;
  std::string sweep;  ///< --sweep: the lighting steps
  std::string out;    ///< --out: where the sweep's CSV and plot go
};

const SegmentationMode kModes[] = {SegmentationMode::Ambiguous, SegmentationMode::Plain,
                                   SegmentationMode::ModeFilter};

// Scores one frame in every mode into `evaluations`.
Status scoreFrame(const ImageView& view, const ClassImage& truth, const ColorTable& table,
                  const SegmentFlags& flags, int ballIndex, Evaluation (&evaluations)[3]) {
  Segmentation seg;
  ClassImage predicted;
  for (int m = 0; m < 3; ++m) {
    SegmenterOptions segOptions = toOptions(flags);
    segOptions.mode = kModes[m];
    Segmenter segmenter(segOptions);
    if (Status s = segmenter.segment(view, table, seg); !s) return s;
    renderRuns(seg.runs, seg.width, seg.height, predicted);
    evaluations[m].add(predicted, truth, seg.blobs, ballIndex);
  }
  return {};
}

constexpr const char* kOwnTruth = "@table";

// A frame with the table's own ambiguous-mode result as its truth.
Result<LabelledFrame> ownResult(const std::string& input, const FrameFormat& format,
                                const ColorTable& table, const SegmentFlags& flags) {
  auto frame = loadFrame(input, format);
  if (!frame) return frame.error();
  SegmenterOptions segOptions = toOptions(flags);
  segOptions.mode = SegmentationMode::Ambiguous;
  Segmentation seg;
  if (Status s = Segmenter(segOptions).segment(frame->view, table, seg); !s)
    return fileError(input, s.error().message);
  ClassImage truth;
  renderRuns(seg.runs, seg.width, seg.height, truth);
  return LabelledFrame{std::move(frame.value()), std::move(truth)};
}

// --sweep: every frame relit at every step (as ctab relight writes it) and scored;
// sweep.csv, sweep.png and a line per mode for its worst step.
int runSweep(const EvalOptions& options, const LightingSweep& sweep, const FrameFormat& format,
             const std::vector<LabelledFrame>& frames, const ColorTable& table, int ballIndex) {
  std::vector<SweepScore> scores;
  for (const Lighting& lighting : sweep.steps()) {
    Evaluation evaluations[3];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::string& input = options.inputs[i];
      Result<LoadedImage> relit = LoadedImage{};
      ImageView view = frames[i].frame.view;
      if (!lighting.original()) {
        relit = loadFrameRelit(input, format, frames[i].frame, lighting);
        if (!relit) return fail(relit.error().message);
        view = relit->view;
      }
      if (Status s =
              scoreFrame(view, frames[i].truth, table, options.flags, ballIndex, evaluations);
          !s)
        return fail(input + " (" + lighting.describe() + "): " + s.error().message);
    }
    for (int m = 0; m < 3; ++m)
      scores.push_back({lighting, modeName(kModes[m]), evaluations[m].accuracy(),
                        evaluations[m].meanIou(), evaluations[m].ball.found,
                        evaluations[m].ball.framesWithBall});
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) return fail(options.out + ": cannot create the folder: " + ec.message());
  const std::string csv = (std::filesystem::path(options.out) / "sweep.csv").string();
  const std::string png = (std::filesystem::path(options.out) / "sweep.png").string();
  if (Status s = writeSweepCsv(csv, scores); !s) return fail(s.error().message);
  if (Status s = writeSweepPlot(png, scores); !s) return fail(s.error().message);
  // A table is judged by its worst step, beside its original light.
  for (int m = 0; m < 3; ++m) {
    const SweepScore* worst = nullptr;
    const SweepScore* original = nullptr;
    for (const SweepScore& s : scores) {
      if (s.mode != modeName(kModes[m])) continue;
      if (!worst || s.meanIou < worst->meanIou) worst = &s;
      if (s.lighting.original()) original = &s;
    }
    std::printf(
        "%s sweep: worst mean_iou=%.4f at %s; original mean_iou=%.4f; worst/original=%.3f\n",
        modeName(kModes[m]), worst->meanIou, worst->lighting.describe().c_str(), original->meanIou,
        original->meanIou > 0 ? worst->meanIou / original->meanIou : 0.0);
  }
  std::printf("sweep: %zu steps x %zu frames, %s and %s\n", sweep.steps().size(), frames.size(),
              csv.c_str(), png.c_str());
  return kExitOk;
}

void printEvaluation(const char* mode, const Evaluation& e, const ClassSet& classes) {
  std::printf("%s:\n  %-12s %9s %9s %9s\n", mode, "class", "precision", "recall", "IoU");
  for (int c = 0; c < classes.size(); ++c) {
    const ClassScore& s = e.perClass[static_cast<std::size_t>(c)];
    if (!s.present()) continue;
    std::printf("  %-12s %9.4f %9.4f %9.4f\n", classes.at(c).name.c_str(), s.precision(),
                s.recall(), s.iou());
  }
  std::printf("  pixel accuracy %.4f, mean IoU %.4f\n", e.accuracy(), e.meanIou());
  if (e.ball.framesWithBall || e.ball.falseAlarms)
    std::printf("  ball: found in %d of %d frames, mean centre error %.2f px, %d false alarms\n",
                e.ball.found, e.ball.framesWithBall, e.ball.meanError(), e.ball.falseAlarms);
}

int runEval(const EvalOptions& options) {
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  auto doc = loadTableSpec(options.table);
  if (!doc) return fail(doc.error().message);
  const ClassSet& classes = doc->classes;
  const auto ballIndex = classes.indexOf(options.ball);
  // The default ball class may be missing from a table (field and lines only);
  // a class asked for by name must exist.
  if (!ballIndex && options.ball != "none" && options.ballGiven)
    return fail("--ball: the table has no class '" + options.ball + "'");
  auto mapping = loadTruthMapping(options.truth, classes);
  if (!mapping) return fail(mapping.error().message);

  std::optional<LightingSweep> sweep;
  if (!options.sweep.empty()) {
    auto parsed = parseLightingSweep(options.sweep);
    if (!parsed) return fail(parsed.error().message);
    if (options.out.empty()) return fail("--sweep needs --out DIR for sweep.csv and sweep.png");
    sweep = parsed.value();
  }
  const int ball = ballIndex ? *ballIndex : -1;
  Evaluation evaluations[3];
  std::vector<LabelledFrame> kept;  // for the sweep's steps
  // --truth @table: the table's own result at the original light is the truth, so a
  // sweep says how far the light moves it from itself (a table without labelled frames,
  // as B-Human's with its real frames).
  const bool ownTruth = options.truth.dir == kOwnTruth;
  for (const std::string& input : options.inputs) {
    auto labelled = ownTruth
                        ? ownResult(input, format.value(), doc->table, options.flags)
                        : loadLabelledFrame(input, format.value(), options.truth, mapping.value());
    if (!labelled) return fail(labelled.error().message);
    if (Status s = scoreFrame(labelled->frame.view, labelled->truth, doc->table, options.flags,
                              ball, evaluations);
        !s)
      return fail(input + ": " + s.error().message);
    if (sweep) kept.push_back(std::move(labelled.value()));
  }
  std::printf("%zu frames, table %s\n", options.inputs.size(), options.table.c_str());
  for (int m = 0; m < 3; ++m)
    printEvaluation(modeName(kModes[m]), evaluations[m], classes);
  for (int m = 0; m < 3; ++m) {
    const Evaluation& e = evaluations[m];
    std::printf("%s accuracy=%.4f mean_iou=%.4f ball_found=%d/%d ball_error_px=%.2f\n",
                modeName(kModes[m]), e.accuracy(), e.meanIou(), e.ball.found, e.ball.framesWithBall,
                e.ball.meanError());
  }
  if (sweep) return runSweep(options, *sweep, format.value(), kept, doc->table, ball);
  return kExitOk;
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand(
      "eval",
      "Score a table on labelled frames in every mode: per class pixel precision, recall and "
      "IoU; pixel accuracy, mean IoU and ball detection per mode.");
  sub->add_option("--table", options->table,
                  "Colour table (.ctab, .c64, .raw, .cdt, other teams'); FILE:NAME picks a table "
                  "of a .ctab set")
      ->required();
  addTruthOptions(*sub, options->truth);
  sub->get_option("--truth")->description(
      "Directory of ground truth: STEM.pgm (or .png) per input, class bitsets; or @table: "
      "the table's own ambiguous-mode result at the original light (for --sweep on frames "
      "without labels)");
  addSegmentFlags(*sub, options->flags, false);
  addFrameOptions(*sub, options->frames);
  CLI::Option* ball =
      sub->add_option("--ball", options->ball, "The ball's class (default orange; none: no ball)");
  sub->add_option("--sweep", options->sweep,
                  "Score the frames relit at every step too (docs/LIGHTING.md): "
                  "exposure=LO:HI:STEP[,white-balance=LO:HI:STEP], e.g. "
                  "exposure=0.6:1.4:0.1,white-balance=-1500:1500:500; writes sweep.csv and "
                  "sweep.png into --out and a line per mode for its worst step");
  sub->add_option("--out", options->out, "Folder for the sweep's sweep.csv and sweep.png");
  sub->add_option("INPUT", options->inputs, "Frames: PNG, JPEG, BMP, or raw with --raw")
      ->required();
  return {sub, [options, ball]() {
            options->ballGiven = ball->count() > 0;
            return runEval(*options);
          }};
}

}  // namespace ctab::cli
