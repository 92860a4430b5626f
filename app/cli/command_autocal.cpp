// ctab autocal --samples FILE.json|T.ctab --out T.ctab: a first table from clicks
// (issue 22), by nearest sample in colour space with a reject distance, a margin for
// ambiguous sets and a weight on Y; prints each class's teach quality. A .ctab's
// saved clicks (the editor's calibrate mode) replay as the editor accepts them.
#include <memory>

#include "ctab/autocalibration.h"
#include "ctab/click_samples.h"
#include "ctab/file_io.h"
#include "ctab/lighting_sweep.h"
#include "ctab/table_io.h"

#include "command.h"
#include "frame_input.h"

namespace ctab::cli {
namespace {

struct AutocalCommandOptions {
  std::string samples;
  std::string out;
  std::string classes;
  std::string table;  // of a .ctab set given as --samples
  bool merge = false;
  AutocalOptions autocal;
  FrameOptions frames;
  std::string lighting;  ///< --lighting: the range of light to make the table for
  int lightingSteps = 5;
};

// --lighting: the samples under every step of the range (their colours relit), so
// that the table holds over it; the metadata says the range. Unasked: the samples.
Result<std::vector<ColourSample>> underLighting(const AutocalCommandOptions& options,
                                                const std::vector<ColourSample>& samples,
                                                TableDocument& doc) {
  if (options.lighting.empty()) return samples;
  auto range = parseLightingRange(options.lighting);
  if (!range) return range.error();
  if (options.lightingSteps < 2 || options.lightingSteps > 15)
    return Error{"--lighting-steps " + std::to_string(options.lightingSteps) + ": must be 2 to 15"};
  const auto steps = range->steps(options.lightingSteps);
  doc.metadata["lighting"] = range->describe() + " (" + std::to_string(steps.size()) + " steps)";
  return samplesUnderLighting(samples, steps);
}

void printQualities(const std::vector<ColourSample>& samples, const TableDocument& doc) {
  for (const TeachQuality& q : teachQualities(samples, doc.table))
    std::printf(
        "  %-12s teach quality %3d  (%d pixels%s)\n",
        doc.classes.describe(ClassBits(1u << q.classBit)).c_str(), q.quality, q.samples,
        q.collidesWith >= 0
            ? (", collides with " + doc.classes.describe(ClassBits(1u << q.collidesWith))).c_str()
            : "");
}

// The editor's clicks saved in a .ctab carry their pixels' colours, so the frames need
// not be at hand: the table is exactly what the editor's Accept (or Merge) makes.
int replayCtabClicks(const AutocalCommandOptions& options) {
  if (!options.classes.empty())
    return fail("--classes: " + options.samples + " brings its own classes");
  LoadOptions load;
  load.table = options.table;
  auto source = loadTable(options.samples, load);
  if (!source) return fail(source.error().message);
  if (source->clicks.empty())
    return fail(options.samples +
                ": holds no calibration clicks (the editor's calibrate mode saves them)");
  const std::vector<ColourSample> samples = samplesOfClicks(source->clicks);
  TableDocument doc = source.value();
  auto taught = underLighting(options, samples, doc);
  if (!taught) return fail(taught.error().message);
  doc.table = autocalibrate(taught.value(), options.autocal);
  if (options.merge) doc.table = mergeCalibration(doc.table, source->table);
  doc.metadata["notes"] = "autocalibrated by ctab autocal from the " +
                          std::to_string(source->clicks.size()) + " clicks of " + options.samples;
  stampCreatedIfMissing(doc.metadata);
  auto saved = saveTable(options.out, doc);
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  std::printf("%s: %zu clicks, %zu pixels, %u cells classified%s\n", options.out.c_str(),
              source->clicks.size(), samples.size(), kTableCells - computeStats(doc.table).none,
              options.merge ? " (merged into the table's cells)" : "");
  printQualities(samples, doc);
  return kExitOk;
}

int runAutocal(const AutocalCommandOptions& options) {
  if (!formatFromPath(options.out))
    return fail(options.out + ": unknown table format (expected .ctab, .c64, .raw or .cdt)");
  if (Status s = validate(options.autocal); !s) return fail(s.error().message);
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  if (formatFromPath(options.samples) == TableFormat::Ctab) return replayCtabClicks(options);
  if (options.merge || !options.table.empty())
    return fail(std::string(options.merge ? "--merge" : "--table") +
                " needs a .ctab as --samples (the table whose clicks are replayed)");
  ClassSet classes = ClassSet::defaults();
  if (!options.classes.empty()) {
    auto given = ClassSet::fromList(options.classes);
    if (!given) return fail("--classes: " + given.error().message);
    classes = given.value();
  }
  auto text = readFileBytes(options.samples, kMaxTextFileBytes);
  if (!text) return fail(text.error().message);
  auto clicks = parseClickSamples(std::string(text->begin(), text->end()), options.samples);
  if (!clicks) return fail(clicks.error().message);
  const FrameFormat frameFormat = format.value();
  auto samples =
      samplesFromClicks(clicks.value(), classes, options.samples,
                        [&](const std::string& path) { return loadFrame(path, frameFormat); });
  if (!samples) return fail(samples.error().message);
  TableDocument doc;
  doc.classes = classes;
  auto taught = underLighting(options, samples.value(), doc);
  if (!taught) return fail(taught.error().message);
  doc.table = autocalibrate(taught.value(), options.autocal);
  doc.metadata["notes"] = "autocalibrated by ctab autocal from " + std::to_string(clicks->size()) +
                          " clicks (" + std::to_string(samples->size()) + " pixels)";
  stampCreatedIfMissing(doc.metadata);
  auto saved = saveTable(options.out, doc);
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  std::printf("%s: %zu clicks, %zu pixels, %u cells classified\n", options.out.c_str(),
              clicks->size(), samples->size(), kTableCells - computeStats(doc.table).none);
  printQualities(samples.value(), doc);
  return kExitOk;
}

}  // namespace

Command addAutocalCommand(CLI::App& app) {
  auto options = std::make_shared<AutocalCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "autocal",
      "A first table from clicks: a JSON list of {\"image\", \"x\", \"y\", \"class\", \"radius\"} "
      "(images relative to the JSON file; x and y are image coordinates, floats, pixel (i, j) "
      "spanning [i, i+1) x [j, j+1); class \"none\" teaches colours to stay unclassified), or "
      "a .ctab whose saved clicks (the editor's calibrate mode) are replayed from the colours "
      "they hold, giving the table the editor's Accept gives. Each cell within --distance of a "
      "clicked colour gets the class of the nearest, classes within --margin of it an "
      "ambiguous set, farther cells none. Prints each class's teach quality (0-100).");
  sub->add_option("--samples", options->samples,
                  "The clicks: a JSON list, or a .ctab with saved clicks")
      ->required();
  sub->add_option(
      "--table", options->table,
      "Of a .ctab set given as --samples: the table whose clicks to replay (default: its first)");
  sub->add_flag("--merge", options->merge,
                "With a .ctab as --samples: keep its table's cells where the clicks leave a cell "
                "empty (the editor's Merge Calibration Into Table)");
  sub->add_option("--out", options->out, "The table to write")->required();
  sub->add_option("--distance", options->autocal.distance,
                  "Reject distance D in cells: farther cells stay none")
      ->capture_default_str();
  sub->add_option("--margin", options->autocal.margin,
                  "Margin M in cells: classes this close to the nearest join an ambiguous set")
      ->capture_default_str();
  sub->add_option("--y-weight", options->autocal.yWeight,
                  "Weight W of Y in the distance: a cell of Y counts W cells of Cb or Cr")
      ->capture_default_str();
  sub->add_option("--classes", options->classes,
                  "Class names, comma-separated, lowest bit first (default: the default classes; "
                  "a .ctab brings its own)");
  sub->add_option("--lighting", options->lighting,
                  "Make the table for a range of light (docs/LIGHTING.md): "
                  "exposure=LO:HI[,white-balance=LO:HI]; every clicked colour is taught as "
                  "it looks under each step of the range");
  sub->add_option("--lighting-steps", options->lightingSteps,
                  "Steps an axis of --lighting's range (default 5)");
  addFrameOptions(*sub, options->frames);
  return {sub, [options]() { return runAutocal(*options); }};
}

}  // namespace ctab::cli
