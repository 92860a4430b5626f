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
  auto bytes = readFileBytes(options.mapFile, kMaxTextFileBytes);
  if (!bytes) return bytes.error();
  auto mapping =
      TruthMapping::parse(std::string(bytes->begin(), bytes->end()), options.mapFile, classes);
  if (!mapping) return mapping.error();
  return std::optional<TruthMapping>{std::move(mapping.value())};
}

Result<LabelledFrame> loadLabelledFrame(const std::string& input, const FrameFormat& format,
                                        const TruthOptions& truth,
                                        const std::optional<TruthMapping>& mapping) {
  auto frame = loadFrame(input, format);
  if (!frame) return frame.error();
  auto labels = loadTruth(truth.dir, stemOf(input), mapping);
  if (!labels) return labels.error();
  const ImageView& v = frame->view;
  if (labels->width != v.width || labels->height != v.height)
    return fileError(input, "its truth is " + std::to_string(labels->width) + "x" +
                                std::to_string(labels->height) + ", the frame " +
                                std::to_string(v.width) + "x" + std::to_string(v.height));
  return LabelledFrame{std::move(frame.value()), std::move(labels.value())};
}

}  // namespace ctab::cli
