// The --truth DIR and --truth-map FILE options shared by eval and learn.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "ctab/evaluation.h"

#include "frame_input.h"

namespace ctab::cli {

struct TruthOptions {
  std::string dir;
  std::string mapFile;
};

void addTruthOptions(CLI::App& command, TruthOptions& options);

/// The mapping of --truth-map (nullopt without one), with names from classes.
Result<std::optional<TruthMapping>> loadTruthMapping(const TruthOptions& options,
                                                     const ClassSet& classes);

/// A frame and its truth, of equal size.
struct LabelledFrame {
  LoadedImage frame;
  ClassImage truth;
};

/// Reads an input and its truth (TRUTH/STEM.pgm or .png, through the mapping); the
/// error names the file and the problem, a size mismatch included.
Result<LabelledFrame> loadLabelledFrame(const std::string& input, const FrameFormat& format,
                                        const TruthOptions& truth,
                                        const std::optional<TruthMapping>& mapping);

}  // namespace ctab::cli
