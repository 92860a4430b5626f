// The segmenter's driver and its first pass (classification and run-length encoding);
// the later passes live beside it: ambiguous_regions.cpp (group, vote, resolve,
// merge), mode_filter.cpp, final_regions.cpp (labels and blobs).
#include <algorithm>

#include "row_kernels.h"
#include "segmenter_internal.h"

namespace ctab {

using detail::growTo;
using detail::lap;
using Clock = detail::Clock;

const char* modeName(SegmentationMode mode) {
  switch (mode) {
    case SegmentationMode::Ambiguous:
      return "ambiguous";
    case SegmentationMode::Plain:
      return "plain";
    case SegmentationMode::ModeFilter:
      return "modefilter";
  }
  return "?";
}

const std::array<const char*, StageTimings::kStages>& StageTimings::names() {
  static const std::array<const char*, kStages> n{"classify", "group", "vote",
                                                  "resolve",  "merge", "blobs"};
  return n;
}

Status validate(const SegmenterOptions& options) {
  if (options.threshold < 0) return Error{"threshold must be 0 or more"};
  if (options.connectivity != 4 && options.connectivity != 8)
    return Error{"connectivity must be 4 or 8, not " + std::to_string(options.connectivity)};
  if (options.minArea < 1) return Error{"minimum blob area must be 1 or more"};
  return {};
}

void renderRuns(const RunList& runs, int width, int height, ClassImage& out) {
  out.width = width;
  out.height = height;
  out.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  for (const Run& r : runs.runs)
    std::fill_n(&out.pixels[static_cast<std::size_t>(r.y) * width + r.x0], r.length(), r.cls);
}

Segmenter::Segmenter(SegmenterOptions options)
    : options_(validate(options) ? options : SegmenterOptions{}), classifier_(options_.kernels) {}

Status Segmenter::setOptions(const SegmenterOptions& options) {
  Status valid = validate(options);
  if (!valid) return valid;
  if (options.kernels != options_.kernels) classifier_ = PixelClassifier(options.kernels);
  options_ = options;
  return valid;
}

Status Segmenter::segment(const ImageView& image, const ColorTable& table, Segmentation& seg) {
  if (Status valid = validate(image); !valid) return valid;
  auto t = Clock::now();
  seg.width = image.width;
  seg.height = image.height;
  seg.timings = StageTimings{};
  encodeRows(image, table, seg);
  seg.timings.classify = lap(t);
  switch (options_.mode) {
    case SegmentationMode::Ambiguous:
      groupAndVote(seg);
      seg.timings.group = lap(t);
      totalVotes();
      seg.timings.vote = lap(t);
      resolveRegions();
      seg.timings.resolve = lap(t);
      mergeResolvedRuns(seg);
      break;
    case SegmentationMode::Plain:
      detail::copyRuns(seg.rawRuns, seg.runs);
      break;
    case SegmentationMode::ModeFilter:
      applyModeFilter(seg);
      seg.timings.resolve = lap(t);
      break;
  }
  labelFinalRegions(seg);
  seg.timings.merge = lap(t);
  collectBlobs(seg);
  seg.timings.blobs = lap(t);
  return {};
}

// Pass 1: classify each row, run-length encode it while it is in the cache, and note
// which runs are ambiguous (the only ones passes 2 to 4 look at).
void Segmenter::encodeRows(const ImageView& image, const ColorTable& table, Segmentation& seg) {
  const detail::RowKernels& kernels = classifier_.kernels();
  const auto classify = kernels.classifyFor(image.format);
  const ClassBits* lut = classifier_.prepare(table);
  const int w = image.width, h = image.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  ClassImage& raw = seg.rawClasses;
  raw.width = w;
  raw.height = h;
  raw.pixels.resize(pixels);
  RunList& rr = seg.rawRuns;
  rr.runs.resize(pixels);  // at most one run per pixel; left uninitialised
  rr.rowStart.resize(static_cast<std::size_t>(h) + 1);
  growTo(encodeScratch_, detail::encodeScratchSize(w));
  growTo(ambiguousRuns_, pixels);
  ambiguousRowStart_.resize(static_cast<std::size_t>(h) + 1);
  std::uint32_t n = 0, m = 0;
  Run* runs = rr.runs.data();
  // Plain regions keep ambiguous runs as they are: only the other modes need the
  // list, and only when the table has ambiguous cells at all.
  const bool listAmbiguous =
      options_.mode != SegmentationMode::Plain && classifier_.hasAmbiguousCells(table);
  std::uint32_t* ambiguous = ambiguousRuns_.data();
  for (int y = 0; y < h; ++y) {
    ClassBits* row = &raw.pixels[static_cast<std::size_t>(y) * w];
    classify(image.row(y), lut, row, w);
    rr.rowStart[static_cast<std::size_t>(y)] = n;
    ambiguousRowStart_[static_cast<std::size_t>(y)] = m;
    const std::uint32_t end = n + kernels.encodeRuns(row, w, static_cast<std::uint16_t>(y),
                                                     runs + n, encodeScratch_.data());
    if (!listAmbiguous) {
      n = end;
      continue;
    }
    for (; n < end; ++n) {  // branch-free append
      ambiguous[m] = n;
      m += isAmbiguous(runs[n].cls);
    }
  }
  rr.rowStart[static_cast<std::size_t>(h)] = n;
  ambiguousRowStart_[static_cast<std::size_t>(h)] = m;
  rr.runs.resize(n);
}

}  // namespace ctab
