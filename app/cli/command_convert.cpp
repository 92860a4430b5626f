// ctab convert IN OUT: between our formats (.ctab, .c64, .raw, .cdt) and other teams'
// (SSL-Vision, NUbots, rUNSWift, UT Austin Villa, NaoTH, UPennalizers, Northern Bites),
// with the lossy steps' policies chosen by flags and reported in one line.
#include <memory>

#include "ctab/file_io.h"
#include "ctab/table_io.h"

#include "command.h"

namespace ctab::cli {
namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  std::string classes;
  std::string format, inFormat, outFormat;
  std::string classMap;
  std::vector<std::string> drop;
  std::string merge = "union";
  std::string yMerge = "majority";
  std::string priority;
  std::string ambiguous = "priority";
  std::string table;
};

// Whether a path's extension alone cannot say its format.
bool ambiguousName(const std::string& path) {
  const auto kind = formatFromPath(path);
  return !kind || *kind == TableFormat::Raw || *kind == TableFormat::C64;
}

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const std::string item =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int runConvert(const ConvertOptions& options) {
  const std::string outFormat = !options.outFormat.empty()
                                    ? options.outFormat
                                    : (ambiguousName(options.output) ? options.format : "");
  const std::string inFormat = !options.inFormat.empty()
                                   ? options.inFormat
                                   : (ambiguousName(options.input) ? options.format : "");
  if (auto out = resolveFormat(options.output, outFormat); !out) return fail(out.error().message);
  ForeignClassMap mapping;
  if (!options.classMap.empty()) {
    auto parsed = loadClassMap(options.classMap);
    if (!parsed) return fail(parsed.error().message);
    mapping = std::move(parsed.value());
  }
  mapping.drop = options.drop;

  auto load = loadOptionsFromClassesFlag(options.classes);
  if (!load) return fail(load.error().message);
  // The load's and the save's reports apart: each prints its own warnings, once; the
  // policy line counts both.
  ConversionReport report, saveReport;
  load->format = inFormat;
  load->import.mapping = mapping;
  load->import.merge = options.merge == "majority" ? MergePolicy::Majority : MergePolicy::Union;
  // A set of tables stays a set from .ctab to .ctab unless --table picks one.
  FileFormat inFormatRead;
  load->formatRead = &inFormatRead;
  auto set = readTableSet(options.input, load.value(), &report);
  if (!set) return fail(set.error().message);
  const bool keepSet = options.table.empty() && set->tables.size() > 1 &&
                       resolveFormat(options.output, outFormat)->kind == TableFormat::Ctab;
  if (keepSet) {
    stampCreatedIfMissing(set->metadata);
    auto saved = saveTableSet(options.output, set.value());
    if (!saved) return fail(saved.error().message);
    return kExitOk;
  }
  auto doc = tableNamed(set.value(), options.table, options.input);
  if (!doc) return fail(doc.error().message);
  if (options.table.empty() && set->tables.size() > 1)
    warn(options.input + " holds " + std::to_string(set->tables.size()) + " tables (" +
         set->names() + "); wrote the first, pick another with --table NAME");
  stampCreatedIfMissing(doc->metadata);

  SaveOptions save;
  save.format = outFormat;
  save.exportOptions.mapping = mapping;
  save.exportOptions.priority = splitList(options.priority);
  save.exportOptions.ambiguous =
      options.ambiguous == "none" ? AmbiguousPolicy::None : AmbiguousPolicy::Priority;
  save.exportOptions.yMerge = options.yMerge == "priority" ? YMergePolicy::Priority
                              : options.yMerge == "any"    ? YMergePolicy::Any
                                                           : YMergePolicy::Majority;
  save.report = &saveReport;
  auto saved = saveTable(options.output, doc.value(), save);
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  for (const auto& d : saveReport.decided) report.count(d.policy, d.cells, d.ties);
  // Every class that crossed a format boundary, one line each: a silent red -> pink
  // (or B-Human's goal blue as NaoTH's robot blue) is a wrong table on the robot.
  for (const ConversionReport* r : {&report, &saveReport})
    for (const std::string& line : r->mappings) std::cerr << "ctab: class " << line << "\n";
  const bool foreign = resolveFormat(options.output, outFormat)->kind == TableFormat::Foreign ||
                       doc->metadata.count("imported-from");
  if (foreign || !report.decided.empty()) {
    const std::string line = report.policyLine();
    std::printf("%s -> %s: %s\n", options.input.c_str(), options.output.c_str(),
                line.empty() ? "exact, no policy decided any cell" : line.c_str());
  }
  return kExitOk;
}

}  // namespace

Command addConvertCommand(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand(
      "convert",
      "Convert a table between formats, chosen by extension: ours (.ctab, .c64, .raw, .cdt) and "
      "other teams' (.xml SSL-Vision, .lut NUbots, .yaml NUbots, .nnmc[.bz2] rUNSWift, .col UT "
      "Austin Villa, .mtb Northern Bites; NaoTH's .c64 when it is 262,144 bytes that are "
      "not B-Human's runs; UPennalizers' .raw with --format upenn). Prints one line of how many "
      "cells each lossy policy decided.");
  sub->add_option("IN", options->input, "Table to read")->required();
  sub->add_option("OUT", options->output, "Table to write (replaced atomically)")->required();
  sub->add_option("--classes", options->classes,
                  "Class names, comma-separated, lowest bit first: names a .raw table's "
                  "classes, or replaces the input's");
  std::string names;
  for (const auto& n : formatNames())
    names += (names.empty() ? "" : ", ") + n;
  sub->add_option("--format", options->format,
                  "Format of IN and/or OUT where the name cannot tell (.raw, .c64): " + names);
  sub->add_option("--in-format", options->inFormat, "Format of IN, whatever its name");
  sub->add_option("--out-format", options->outFormat, "Format of OUT, whatever its name");
  sub->add_option("--class-map", options->classMap,
                  "File of lines 'theirs = ours' mapping another team's classes to ours (both "
                  "ways); the default maps by name");
  sub->add_option("--drop", options->drop,
                  "Leave a class out: theirs on import, ours on export (repeatable)")
      ->allow_extra_args(false);  // one name per --drop: the positionals stay positionals
  sub->add_option("--merge", options->merge,
                  "128^3 import: 8 cells into one by union (disagreement becomes ambiguous) or "
                  "majority (default union)")
      ->check(CLI::IsMember({"union", "majority"}));
  sub->add_option("--y-merge", options->yMerge,
                  "SSL-Vision export: 4 of our Y levels into one by majority (ties: a class "
                  "beats empty levels, then --priority), priority, or any (the most frequent "
                  "class, ties by --priority) (default majority)")
      ->check(CLI::IsMember({"majority", "priority", "any"}));
  sub->add_option("--priority", options->priority,
                  "Our classes, comma-separated, highest first: which member an ambiguous set "
                  "becomes in a single-class format (default: the table's order)");
  sub->add_option("--table", options->table,
                  "The table of a .ctab set to convert (default: all of them into a .ctab, "
                  "else the first)");
  sub->add_option("--ambiguous", options->ambiguous,
                  "Ambiguous sets a format cannot hold: resolved by --priority, or none")
      ->check(CLI::IsMember({"priority", "none"}));
  return {sub, [options]() { return runConvert(*options); }};
}

}  // namespace ctab::cli
