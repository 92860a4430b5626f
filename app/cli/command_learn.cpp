// ctab learn: a table from labelled frames (after Palma-Amestoy et al.).
#include <memory>

#include <optional>

#include "ctab/lighting_sweep.h"
#include "ctab/table_io.h"
#include "ctab/table_learning.h"

#include "command.h"
#include "frame_input.h"
#include "truth_input.h"

namespace ctab::cli {
namespace {

struct LearnCommandOptions {
  std::string out;
  std::string classes;
  std::vector<std::string> inputs;
  TruthOptions truth;
  FrameOptions frames;
  LearnOptions learn;
  std::string lighting;  ///< --lighting: the range of light to make the table for
  int lightingSteps = 5;
};

int runLearn(const LearnCommandOptions& options) {
  if (!formatFromPath(options.out))
    return fail(options.out + ": unknown table format (expected .ctab, .c64, .raw or .cdt)");
  if (Status s = validate(options.learn); !s) return fail(s.error().message);
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  ClassSet classes = ClassSet::defaults();
  if (!options.classes.empty()) {
    auto given = ClassSet::fromList(options.classes);
    if (!given) return fail("--classes: " + given.error().message);
    classes = given.value();
  }
  auto mapping = loadTruthMapping(options.truth, classes);
  if (!mapping) return fail(mapping.error().message);
  std::optional<LightingRange> range;
  if (!options.lighting.empty()) {
    auto parsed = parseLightingRange(options.lighting);
    if (!parsed) return fail(parsed.error().message);
    if (options.lightingSteps < 2 || options.lightingSteps > 15)
      return fail("--lighting-steps " + std::to_string(options.lightingSteps) + ": must be 2 to 15");
    range = parsed.value();
  }
  std::vector<LabelledFrame> frames;
  ColourStatistics statistics;
  for (const std::string& input : options.inputs) {
    auto labelled = loadLabelledFrame(input, format.value(), options.truth, mapping.value());
    if (!labelled) return fail(labelled.error().message);
    if (Status s = statistics.add(labelled->frame.view, labelled->truth); !s)
      return fail(input + ": " + s.error().message);
    if (range) frames.push_back(std::move(labelled.value()));
  }
  // A range of light: the frames relit to every step of it join the counts, so the
  // table is learned from the colours seen under the whole range; where two classes'
  // colours collide under some light, both hold a share of the cell and it becomes
  // their ambiguous set (docs/LIGHTING.md has the measurement behind this choice).
  std::size_t steps = 1;
  if (range) {
    steps = 0;
    for (const Lighting& lighting : range->steps(options.lightingSteps)) {
      ++steps;
      if (lighting.original()) continue;  // counted above
      for (std::size_t i = 0; i < frames.size(); ++i) {
        auto relit = loadFrameRelit(options.inputs[i], format.value(), frames[i].frame, lighting);
        if (!relit) return fail(relit.error().message);
        if (Status s = statistics.add(relit->view, frames[i].truth); !s)
          return fail(options.inputs[i] + ": " + s.error().message);
      }
    }
  }
  ColorTable learned = statistics.learn(options.learn);
  TableDocument doc;
  doc.classes = classes;
  doc.table = std::move(learned);
  if (range)  // where the table holds; the sweep (ctab eval --sweep) says how well
    doc.metadata["lighting"] = range->describe() + " (" + std::to_string(steps) + " steps)";
  if (const ClassBits unknown = unknownBits(doc))
    return fail(options.truth.dir + ": truth uses class bits " + classes.describe(unknown) +
                " beyond the " + std::to_string(classes.size()) +
                " classes (name them with --classes)");
  doc.metadata["notes"] =
      "learned by ctab learn from " + std::to_string(options.inputs.size()) + " labelled frames";
  stampCreatedIfMissing(doc.metadata);
  auto saved = saveTable(options.out, doc);
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  const TableStats stats = computeStats(doc.table);
  std::printf("%s: learned from %zu frames (%llu pixels)\n", options.out.c_str(),
              options.inputs.size(), static_cast<unsigned long long>(statistics.pixels()));
  for (int c = 0; c < classes.size(); ++c)
    std::printf("  %-12s %8u cells\n", classes.at(c).name.c_str(), stats.exact[c]);
  std::printf("  %-12s %8u cells\n", "ambiguous", stats.ambiguous);
  return kExitOk;
}

}  // namespace

Command addLearnCommand(CLI::App& app) {
  auto options = std::make_shared<LearnCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "learn",
      "Learn a table from labelled frames: a colour seen mostly with one label gets that "
      "class, one seen with several in significant shares their ambiguous set, a rare one none.");
  sub->add_option("--out", options->out, "Table to write (.ctab, .c64, .raw, .cdt)")->required();
  addTruthOptions(*sub, options->truth);
  sub->add_option("--classes", options->classes,
                  "Class names of the truth's bits, lowest first (default: the default classes)");
  sub->add_option("--min-count", options->learn.minCount,
                  "Cells seen fewer times stay none (default 3)");
  sub->add_option("--dominant", options->learn.dominantShare,
                  "Share with which one label takes a cell alone (default 0.75)");
  sub->add_option("--significant", options->learn.significantShare,
                  "Share with which a label joins a cell's ambiguous set (default 0.2)");
  sub->add_option("--fill", options->learn.fill,
                  "Rounds of filling unseen cells from their neighbours (default 1)");
  sub->add_option("--lighting", options->lighting,
                  "Make the table for a range of light (docs/LIGHTING.md): "
                  "exposure=LO:HI[,white-balance=LO:HI]; learned from the frames relit to "
                  "every step of it, colours two classes share under some light becoming "
                  "ambiguous sets");
  sub->add_option("--lighting-steps", options->lightingSteps,
                  "Steps an axis of --lighting's range (default 5)");
  addFrameOptions(*sub, options->frames);
  sub->add_option("INPUT", options->inputs, "Frames: PNG, JPEG, BMP, or raw with --raw")
      ->required();
  return {sub, [options]() { return runLearn(*options); }};
}

}  // namespace ctab::cli
