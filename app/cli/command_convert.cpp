// ctab convert IN OUT [--classes a,b,c]: between .ctab, .c64, .raw and .cdt.
#include <memory>

#include "ctab/table_io.h"

#include "command.h"

namespace ctab::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string classes;
};

int runConvert(const ConvertOptions& options) {
  if (!formatFromPath(options.output))
    return fail(options.output + ": unknown table format (expected .ctab, .c64, .raw or .cdt)");
  auto load = loadOptionsFromClassesFlag(options.classes);
  if (!load) return fail(load.error().message);
  auto doc = loadTable(options.input, load.value());
  if (!doc) return fail(doc.error().message);
  stampCreatedIfMissing(doc->metadata);
  auto saved = saveTable(options.output, doc.value());
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  return kExitOk;
}

}  // namespace

Command addConvertCommand(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a table between .ctab, .c64, .raw and .cdt (chosen by extension).");
  sub->add_option("IN", options->input, "Table to read")->required();
  sub->add_option("OUT", options->output, "Table to write (replaced atomically)")->required();
  sub->add_option("--classes", options->classes,
                  "Class names, comma-separated, lowest bit first: names a .raw table's "
                  "classes, or replaces the input's");
  return {sub, [options]() { return runConvert(*options); }};
}

}  // namespace ctab::cli
