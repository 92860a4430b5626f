// The --truth DIR and --truth-map FILE options shared by eval and learn.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "ctab/evaluation.h"

namespace ctab::cli {

struct TruthOptions {
  std::string dir;
  std::string mapFile;
};

void addTruthOptions(CLI::App& command, TruthOptions& options);

/// The mapping of --truth-map (nullopt without one), with names from classes.
Result<std::optional<TruthMapping>> loadTruthMapping(const TruthOptions& options,
                                                     const ClassSet& classes);

}  // namespace ctab::cli
