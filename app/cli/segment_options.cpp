#include "segment_options.h"

namespace ctab::cli {

void addSegmentFlags(CLI::App& command, SegmentFlags& flags, bool withMode) {
  if (withMode)
    command.add_option("--mode", flags.mode, "ambiguous (default), plain or modefilter")
        ->check(CLI::IsMember({"ambiguous", "plain", "modefilter"}));
  command
      .add_option("--threshold", flags.threshold,
                  "An ambiguous region resolves when its best member has more votes than this "
                  "(default 2)")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--connectivity", flags.connectivity, "Blob connectivity, 4 or 8 (default 4)")
      ->check(CLI::IsMember({4, 8}));
  command.add_option("--min-area", flags.minArea, "Smallest blob reported, in pixels (default 1)")
      ->check(CLI::PositiveNumber);
}

SegmentationMode parseMode(const std::string& name) {
  if (name == "plain") return SegmentationMode::Plain;
  if (name == "modefilter") return SegmentationMode::ModeFilter;
  return SegmentationMode::Ambiguous;
}

SegmenterOptions toOptions(const SegmentFlags& flags) {
  SegmenterOptions options;
  options.mode = parseMode(flags.mode);
  options.threshold = flags.threshold;
  options.connectivity = flags.connectivity;
  options.minArea = flags.minArea;
  return options;
}

}  // namespace ctab::cli
