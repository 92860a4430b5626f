// ctab eval: how well a table segments labelled frames, in every mode. Per class:
// pixel precision, recall and IoU; per mode: pixel accuracy, mean IoU and ball
// detection. The last lines, one per mode, are for scripts:
//   MODE accuracy=A mean_iou=M ball_found=F/N ball_error_px=E
#include <memory>

#include "ctab/evaluation.h"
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
};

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

  const SegmentationMode modes[] = {SegmentationMode::Ambiguous, SegmentationMode::Plain,
                                    SegmentationMode::ModeFilter};
  Evaluation evaluations[3];
  Segmentation seg;
  ClassImage predicted;
  for (const std::string& input : options.inputs) {
    auto labelled = loadLabelledFrame(input, format.value(), options.truth, mapping.value());
    if (!labelled) return fail(labelled.error().message);
    const ImageView& view = labelled->frame.view;
    for (int m = 0; m < 3; ++m) {
      SegmenterOptions segOptions = toOptions(options.flags);
      segOptions.mode = modes[m];
      Segmenter segmenter(segOptions);
      if (Status s = segmenter.segment(view, doc->table, seg); !s)
        return fail(input + ": " + s.error().message);
      renderRuns(seg.runs, seg.width, seg.height, predicted);
      evaluations[m].add(predicted, labelled->truth, seg.blobs, ballIndex ? *ballIndex : -1);
    }
  }
  std::printf("%zu frames, table %s\n", options.inputs.size(), options.table.c_str());
  for (int m = 0; m < 3; ++m)
    printEvaluation(modeName(modes[m]), evaluations[m], classes);
  for (int m = 0; m < 3; ++m) {
    const Evaluation& e = evaluations[m];
    std::printf("%s accuracy=%.4f mean_iou=%.4f ball_found=%d/%d ball_error_px=%.2f\n",
                modeName(modes[m]), e.accuracy(), e.meanIou(), e.ball.found, e.ball.framesWithBall,
                e.ball.meanError());
  }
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
  addSegmentFlags(*sub, options->flags, false);
  addFrameOptions(*sub, options->frames);
  CLI::Option* ball =
      sub->add_option("--ball", options->ball, "The ball's class (default orange; none: no ball)");
  sub->add_option("INPUT", options->inputs, "Frames: PNG, JPEG, BMP, or raw with --raw")
      ->required();
  return {sub, [options, ball]() {
            options->ballGiven = ball->count() > 0;
            return runEval(*options);
          }};
}

}  // namespace ctab::cli
