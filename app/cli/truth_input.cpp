#include "truth_input.h"

#include "ctab/file_io.h"

namespace ctab::cli {

void addTruthOptions(CLI::App& command, TruthOptions& options) {
  command
      .add_option("--truth", options.dir,
                  "Directory of ground truth: STEM.pgm (or .png) per input, class bitsets")
      ->required();
  command.add_option("--truth-map", options.mapFile,
                     "Label mapping for other datasets: lines 'VALUE CLASS' and 'suffix FROM TO'");
}

Result<std::optional<TruthMapping>> loadTruthMapping(const TruthOptions& options,
                                                     const ClassSet& classes) {
  if (options.mapFile.empty()) return std::optional<TruthMapping>{};
  auto bytes = readFileBytes(options.mapFile);
  if (!bytes) return bytes.error();
  auto mapping =
      TruthMapping::parse(std::string(bytes->begin(), bytes->end()), options.mapFile, classes);
  if (!mapping) return mapping.error();
  return std::optional<TruthMapping>{std::move(mapping.value())};
}

}  // namespace ctab::cli
