// ctab convert IN OUT: between our formats (.ctab, .c64, .raw, .cdt) and other teams'
// (SSL-Vision, NUbots, rUNSWift, UT Austin Villa, NaoTH, UPennalizers, Northern Bites),
// with the lossy steps' policies chosen by flags and reported in one line.
#include <memory>
#include <set>

#include "ctab/file_io.h"
#include "ctab/formats/c64_format.h"
#include "ctab/formats/foreign_table.h"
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
  /// The policy options given on the command line (not left at their defaults).
  std::set<std::string> given;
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

std::string classNames(const ClassSet& classes) {
  std::string names;
  for (const BaseClass& c : classes.all()) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

std::string formatClassNames(const ForeignSpec& spec) {
  std::string names;
  for (const ForeignClass& c : spec.classes) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

// A class name a flag gives must name a class: a typo would silently do nothing.
// --priority names ours; --drop ours, or on import the input format's own.
Status checkClassNames(const ConvertOptions& options, const ClassSet& classes,
                       const FileFormat& in) {
  const ForeignSpec* theirs = in.kind == TableFormat::Foreign ? &in.foreign->spec
                              : in.kind == TableFormat::C64   ? &bhumanSpec()
                                                              : nullptr;
  for (const std::string& name : options.drop)
    if (!classes.indexOf(name) && !(theirs && formatNamesClass(*theirs, name)))
      return Error{"--drop " + name + ": no such class (the table's classes: " +
                   classNames(classes) +
                   (theirs ? "; " + theirs->title + "'s: " + formatClassNames(*theirs) : "") + ")"};
  for (const std::string& name : splitList(options.priority))
    if (!classes.indexOf(name))
      return Error{"--priority " + name + ": no such class (the table's classes: " +
                   classNames(classes) + ")"};
  return {};
}

// A class map's line must name a class of the other team's format on its left (the
// input's on import, the output's on export) and, on export, one of ours on its right.
Status checkClassMap(const ConvertOptions& options, const ForeignClassMap& mapping,
                     const ClassSet& classes, const FileFormat& in, const FileFormat& out) {
  const auto specOf = [](const FileFormat& f) -> const ForeignSpec* {
    return f.kind == TableFormat::Foreign ? &f.foreign->spec
           : f.kind == TableFormat::C64   ? &bhumanSpec()
                                          : nullptr;
  };
  const ForeignSpec* exported = specOf(out);
  const ForeignSpec* theirs = exported ? exported : specOf(in);
  for (const auto& [their, our] : mapping.pairs) {
    if (theirs && !formatNamesClass(*theirs, their))
      return Error{options.classMap + ": '" + their + " = " + our + "': " + theirs->title +
                   " has no class " + their + " (its classes: " + formatClassNames(*theirs) + ")"};
    if (exported && !classes.indexOf(our))
      return Error{options.classMap + ": '" + their + " = " + our + "': the table has no class " +
                   our + " (its classes: " + classNames(classes) + ")"};
  }
  return {};
}

// Which given options the chosen formats never consult, each said in a warning.
void warnOfOptionsWithoutEffect(const ConvertOptions& options, const FileFormat& in,
                                const FileFormat& out) {
  const auto foreignOrC64 = [](const FileFormat& f) {
    return f.kind == TableFormat::Foreign || f.kind == TableFormat::C64;
  };
  const char* kind = out.kind == TableFormat::Ctab  ? ".ctab"
                     : out.kind == TableFormat::Raw ? ".raw"
                     : out.kind == TableFormat::Cdt ? ".cdt"
                                                    : nullptr;
  const std::string keeps = kind ? std::string(": ") + kind + " keeps every class and ambiguous set" : "";
  const auto given = [&](const char* name) { return options.given.count(name) > 0; };
  if (given("--priority") && !foreignOrC64(out))
    warn("--priority has no effect on " + options.output + keeps);
  if (given("--ambiguous") && !foreignOrC64(out))
    warn("--ambiguous has no effect on " + options.output + keeps);
  if (given("--drop") && !foreignOrC64(out) && !foreignOrC64(in))
    warn("--drop has no effect: neither " + options.input + " nor " + options.output +
         " is another team's format or B-Human's .c64");
  const bool sslOut = out.kind == TableFormat::Foreign && out.foreign->spec.bitsY < 6;
  if (given("--y-merge") && !sslOut)
    warn("--y-merge has no effect on " + options.output +
         ": only an export to a grid of fewer Y levels (SSL-Vision's) merges ours");
  const bool fineIn = in.kind == TableFormat::Foreign &&
                      (in.foreign->spec.bitsY > 6 || in.foreign->spec.bitsCb > 6 ||
                       in.foreign->spec.bitsCr > 6);
  if (given("--merge") && !fineIn)
    warn("--merge has no effect on " + options.input +
         ": only a finer grid than ours (128^3) is merged on import");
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
  if (const Status named = checkClassNames(options, set->classes, inFormatRead); !named)
    return fail(named.error().message);
  if (const Status mapped = checkClassMap(options, mapping, set->classes, inFormatRead,
                                          resolveFormat(options.output, outFormat).value());
      !mapped)
    return fail(mapped.error().message);
  warnOfOptionsWithoutEffect(options, inFormatRead, resolveFormat(options.output, outFormat).value());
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
  save.exportOptions.ambiguous = options.ambiguous == "none"     ? AmbiguousPolicy::None
                                 : options.given.count("--ambiguous") ? AmbiguousPolicy::Priority
                                                                      : AmbiguousPolicy::Unasked;
  save.exportOptions.yMerge = options.yMerge == "priority" ? YMergePolicy::Priority
                              : options.yMerge == "any"    ? YMergePolicy::Any
                                                           : YMergePolicy::Majority;
  save.report = &saveReport;
  auto saved = saveTable(options.output, doc.value(), save);
  if (!saved) return fail(saved.error().message);
  for (const std::string& warning : saved.value())
    warn(warning);
  for (const auto& d : saveReport.decided) report.count(d.policy, d.cells, d.ties);
  report.merged.insert(report.merged.end(), saveReport.merged.begin(), saveReport.merged.end());
  // Every class that crossed a format boundary, one line each: a silent red -> pink
  // (or B-Human's goal blue as NaoTH's robot blue) is a wrong table on the robot.
  for (const ConversionReport* r : {&report, &saveReport})
    for (const std::string& line : r->mappings) std::cerr << "ctab: class " << line << "\n";
  const bool foreign = resolveFormat(options.output, outFormat)->kind == TableFormat::Foreign ||
                       doc->metadata.count("imported-from");
  if (foreign || !report.decided.empty()) {
    // Classes merged into one of the format's are a loss no policy counts: said too.
    std::string line = report.policyLine();
    std::string merged;
    for (const std::string& m : report.merged) merged += (merged.empty() ? "" : "; ") + m;
    if (line.empty())
      line = merged.empty() ? "exact, no policy decided any cell"
                            : "no policy decided any cell, but classes merged: " + merged;
    else if (!merged.empty())
      line += ", classes merged: " + merged;
    std::printf("%s -> %s: %s\n", options.input.c_str(), options.output.c_str(), line.c_str());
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
      "Austin Villa, .mtb Northern Bites; NaoTH's .c64 when its bytes are NaoTH's "
      "and not B-Human's runs; UPennalizers' .raw with --format upenn). Prints one line of how many "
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
                  "Ambiguous sets a format cannot hold (or its robot cannot read, as B-Human's "
                  ".c64): priority resolves each to its member first in --priority, else in the "
                  "table's order; none leaves the cell empty (default: priority, but a .c64 "
                  "keeps the sets unless --priority is given)")
      ->check(CLI::IsMember({"priority", "none"}));
  return {sub, [options, sub]() {
            for (const char* name : {"--drop", "--priority", "--ambiguous", "--y-merge", "--merge"})
              if (sub->count(name) > 0) options->given.insert(name);
            return runConvert(*options);
          }};
}

}  // namespace ctab::cli
