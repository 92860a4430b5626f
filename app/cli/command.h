// A subcommand of the ctab tool: its options are registered on the CLI11 parser;
// run() is called after a successful parse when the user chose this command.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>

#include "ctab/table_io.h"

namespace ctab::cli {

/// Exit codes are part of the CLI contract.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 2;  ///< bad usage or bad input

struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};

Command addInfoCommand(CLI::App& app);
Command addConvertCommand(CLI::App& app);
Command addSegmentCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addLearnCommand(CLI::App& app);
Command addDiffCommand(CLI::App& app);
Command addExperimentCommand(CLI::App& app);
Command addCompensateCommand(CLI::App& app);
Command addAutocalCommand(CLI::App& app);
Command addCalibrateSimCommand(CLI::App& app);
Command addRelightCommand(CLI::App& app);

/// The LoadOptions of a --classes flag (empty: none given), or why it is not a class list.
inline Result<LoadOptions> loadOptionsFromClassesFlag(const std::string& classesFlag) {
  LoadOptions load;
  if (classesFlag.empty()) return load;
  auto classes = ClassSet::fromList(classesFlag);
  if (!classes) return Error{"--classes: " + classes.error().message};
  load.classes = classes.value();
  return load;
}

/// One line on stderr: "ctab: <message>". Returns kExitFailure for `return fail(...)`.
inline int fail(const std::string& message) {
  std::cerr << "ctab: " << message << "\n";
  return kExitFailure;
}
inline void warn(const std::string& message) {
  std::cerr << "ctab: warning: " << message << "\n";
}

/// Every command reads its tables through these: what the load found and mended (a
/// .c64's end marker, the names a .raw was given, ...) is printed on stderr, once.
/// The report, when given, keeps the load's counts for the command's own line.
/// `warnings`, when given, receives them too (ctab info --json lists them).
inline Result<TableSet> readTableSet(const std::string& path, LoadOptions options,
                                     ConversionReport* report = nullptr,
                                     std::vector<std::string>* warnings = nullptr) {
  ConversionReport own;
  ConversionReport& r = report ? *report : own;
  options.report = &r;
  auto set = loadTableSet(path, options);
  if (set)
    for (const std::string& w : r.warnings) warn(w);
  if (set && warnings) *warnings = r.warnings;
  r.warnings.clear();
  return set;
}
inline Result<TableDocument> readTable(const std::string& path, LoadOptions options = {}) {
  ConversionReport report;
  options.report = &report;
  auto doc = loadTable(path, options);
  if (doc)
    for (const std::string& w : report.warnings) warn(w);
  return doc;
}

/// --table FILE[:NAME]: the file's table NAME (a .ctab holding several), or its first.
inline Result<TableDocument> loadTableSpec(const std::string& spec) {
  const auto [file, name] = splitTableSpec(spec);
  LoadOptions load;
  load.table = name;
  return readTable(file, load);
}

}  // namespace ctab::cli
