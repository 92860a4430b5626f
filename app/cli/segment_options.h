// The segmentation options shared by segment, bench and eval.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "ctab/segmentation.h"

namespace ctab::cli {

struct SegmentFlags {
  std::string mode = "ambiguous";
  int threshold = 2;
  int connectivity = 4;
  int minArea = 1;
};

/// Adds --threshold, --connectivity and --min-area (and --mode when withMode).
void addSegmentFlags(CLI::App& command, SegmentFlags& flags, bool withMode);

SegmentationMode parseMode(const std::string& name);
SegmenterOptions toOptions(const SegmentFlags& flags);

}  // namespace ctab::cli
