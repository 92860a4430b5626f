// Region-based segmentation with ambiguous colour classes (Röfer, RoboCup 2007), with
// the semantics of shared/spec/segmentation.md, and the two baselines that share
// them: plain CMVision-style regions and a 3x3 mode filter.
//
// The pipeline works on runs, as the paper's passes do:
//  1. classify pixels and run-length encode each row (runs of class none are not
//     kept: they take part in nothing later);
//  2. group runs of equal ambiguous class into regions (union-find with path
//     compression; a region's first run is its root);
//  3. perimeter votes: per ambiguous region, the unambiguous member-class pixels that
//     touch it from above, below, left and right;
//  4. resolve each region to its best-voted member, or delete it;
//  5. merge: successive equal runs of a row are joined, then runs of equal class are
//     grouped into final regions;
//  6. collect blobs: class, area, bounding box, centroid, run count.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/image.h"
#include "ctab/pixel_classifier.h"

namespace ctab {

enum class SegmentationMode {
  Ambiguous,   ///< Röfer's resolution of ambiguous regions by perimeter votes
  Plain,       ///< CMVision: no resolution; ambiguous sets are classes of their own
  ModeFilter,  ///< each ambiguous pixel takes its 3x3 neighbourhood's most frequent member
};
const char* modeName(SegmentationMode mode);

struct SegmenterOptions {
  SegmentationMode mode = SegmentationMode::Ambiguous;
  /// A region resolves to its best member c* only when votes(c*) > threshold.
  int threshold = 2;
  /// Blob connectivity, 4 or 8. Ambiguous regions are always 4-connected.
  int connectivity = 4;
  /// Blobs smaller than this (in pixels) are not reported.
  int minArea = 1;
  KernelChoice kernels = KernelChoice::Best;
};

/// @brief Checks the options once; the pipeline trusts them.
Status validate(const SegmenterOptions& options);

/// @brief A horizontal run of equal class: pixels x0 .. x1-1 of row y. (Trivially
/// constructible on purpose: run buffers are sized without being cleared.)
struct Run {
  std::uint16_t x0;
  std::uint16_t x1;  ///< one past the last pixel
  std::uint16_t y;
  ClassBits cls;
  std::uint8_t unused;
  int length() const { return x1 - x0; }
};

/// @brief A std::allocator whose resize() leaves new trivial elements uninitialised:
/// buffers that the next pass overwrites anyway need no clearing every frame.
template <typename T>
struct UninitializedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <typename U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// @brief Runs of an image, row by row: rowStart[y] .. rowStart[y+1]-1 index row y's
/// runs, in ascending x. Runs of class none are left out.
struct RunList {
  std::vector<Run, UninitializedAllocator<Run>> runs;
  std::vector<std::uint32_t> rowStart;  ///< height + 1 entries

  std::size_t rowBegin(int y) const { return rowStart[static_cast<std::size_t>(y)]; }
  std::size_t rowEnd(int y) const { return rowStart[static_cast<std::size_t>(y) + 1]; }
};

struct Blob {
  ClassBits cls = 0;
  std::uint32_t area = 0;              ///< pixels
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< bounding box, inclusive
  double cx = 0, cy = 0;               ///< centroid: mean x and y of the pixel centres
  std::uint32_t runs = 0;              ///< runs (maximal row segments) the blob consists of
};

/// @brief Milliseconds per stage of the last segment() call, as in the paper's Fig. 3.
struct StageTimings {
  double classify = 0;  ///< classification and run-length encoding
  double group = 0;     ///< ambiguous regions and each run's perimeter votes (one sweep)
  double vote = 0;      ///< the regions' vote totals
  double resolve = 0;   ///< resolution (or the mode filter)
  double merge = 0;     ///< joining runs and grouping final regions
  double blobs = 0;     ///< blob collection
  double total() const { return classify + group + vote + resolve + merge + blobs; }
  static constexpr int kStages = 6;
  static const std::array<const char*, kStages>& names();
  std::array<double, kStages> values() const {
    return {classify, group, vote, resolve, merge, blobs};
  }
  /// @brief Adds another frame's timings, stage by stage (for sums over frames).
  StageTimings& operator+=(const StageTimings& o) {
    classify += o.classify;
    group += o.group;
    vote += o.vote;
    resolve += o.resolve;
    merge += o.merge;
    blobs += o.blobs;
    return *this;
  }
};

/// @brief The result of one frame. Reuse one object across frames: its buffers are
/// kept, so a warmed-up pipeline allocates nothing.
struct Segmentation {
  int width = 0, height = 0;
  ClassImage rawClasses;    ///< the table's class of every pixel
  RunList rawRuns;          ///< runs of rawClasses
  RunList runs;             ///< runs of the resolved class image, successive equal runs joined
  std::vector<Blob> blobs;  ///< in raster order of each blob's first pixel
  StageTimings timings;
};

/// @brief Why a pixel ended up with its class: the answer to "what happened here?" that
/// the editor shows under the cursor. Filled from the segmenter's last frame.
struct PixelExplanation {
  ClassBits raw = 0;       ///< the table's class of the pixel
  ClassBits resolved = 0;  ///< its class after resolution (what the blobs are made of)
  /// True when the pixel lies in an ambiguous region that perimeter votes decided
  /// (ambiguous mode only); then the fields below describe that region.
  bool votedRegion = false;
  std::array<std::uint32_t, kMaxClasses> votes{};  ///< perimeter votes per member class
  std::uint32_t regionRuns = 0;                    ///< runs the region consists of
  int threshold = 0;                               ///< the threshold the best member had to beat
};

/// @brief Draws runs into a class image (pixels outside runs are none).
void renderRuns(const RunList& runs, int width, int height, ClassImage& out);

namespace detail {
/// A run of the row above as the labelling sweep reads it. Each row ends with a
/// sentinel whose x0 and x1 exceed every run's, so the sweep needs no bounds checks
/// (removing them made the sweep a fifth faster).
struct LabelledRun {
  std::int32_t x0, x1;
  std::uint32_t label;
  ClassBits cls;
};

/// A provisional label's share of a final region, laid out so that the x86 sweep adds
/// a run's share with one 256-bit add and max (label_sweep_x86.cpp).
struct LabelStats {
  std::uint32_t area, runs;  // one 64-bit add counts both (area < 2^32)
  std::int32_t negX0, x1;    // -x0, so that one max widens both ends
  std::int64_t twiceSumX, sumY;
  std::int32_t y0, y1;
  ClassBits cls;
};
}  // namespace detail

class Segmenter {
 public:
  explicit Segmenter(SegmenterOptions options = {});

  const SegmenterOptions& options() const { return options_; }
  /// @brief Invalid options are refused and the old ones kept.
  Status setOptions(const SegmenterOptions& options);

  /// @brief Segments one frame with the table. Fails only on an invalid view.
  Status segment(const ImageView& image, const ColorTable& table, Segmentation& out);

  /// @brief Explains pixel (x, y) of the last segment() result `seg` (pass that same
  /// object, unchanged since). Out-of-image pixels give a default explanation.
  /// @note Valid until the next segment() call, whose region state it reads.
  PixelExplanation explain(const Segmentation& seg, int x, int y) const;

 private:
  void encodeRows(const ImageView& image, const ColorTable& table, Segmentation& seg);
  void groupAndVote(const Segmentation& seg);
  void totalVotes();
  void resolveRegions();
  void mergeResolvedRuns(Segmentation& seg);
  void applyModeFilter(Segmentation& seg);
  void labelFinalRegions(const Segmentation& seg);
  void collectBlobs(Segmentation& seg);

  SegmenterOptions options_;
  PixelClassifier classifier_;
  // Scratch kept between frames, so that a warmed-up segmenter allocates nothing.
  std::vector<std::uint16_t> encodeScratch_;
  std::vector<std::uint32_t> ambiguousRuns_;      // raw run indices of ambiguous runs
  std::vector<std::uint32_t> ambiguousRowStart_;  // per row, into ambiguousRuns_
  // The ambiguous regions: each ambiguous run has a label, labels are united into
  // regions; per label its class, its votes per member and its decision. Written in
  // place every frame, hence never cleared.
  template <typename T>
  using Scratch = std::vector<T, UninitializedAllocator<T>>;
  // Two rows: the label of each ambiguous pixel. Zeroed when it grows: the sweep
  // loads entries it then selects away, which must hold some value.
  std::vector<std::uint32_t> pixelLabels_;
  Scratch<std::uint32_t> ambiguousLabel_;  // per ambiguous run (raster order): its label
  Scratch<std::uint32_t> regionParent_;    // union-find forest over labels
  Scratch<ClassBits> regionClass_;         // per label: its raw class
  Scratch<std::uint32_t> votes_;           // per label, kMaxClasses members
  Scratch<ClassBits> resolved_;            // per label: resolved class or none
  std::uint32_t regionCount_ = 0;          // labels + 1 (label 0 unused); 0: no region
  bool regionsUnited_ = false;
  std::vector<detail::LabelledRun> labelRows_;  // two rows for the labelling sweep
  // Sized to the runs and written in place: built on the stack and copied, a
  // LabelStats cost a store-forwarding stall per new label.
  std::vector<std::uint32_t, UninitializedAllocator<std::uint32_t>> labelParent_;
  std::vector<detail::LabelStats, UninitializedAllocator<detail::LabelStats>> labelStats_;
  std::uint32_t labelCount_ = 0;
  bool unitedLabels_ = false;
  std::vector<std::uint64_t> sweepBits_;  // a pixel row's mask, zeroed once: windows read past it
  Scratch<std::uint32_t> sweepLabels_;    // two rows of labels per pixel (the same)
  Scratch<ClassBits> sweepClasses_;       // two rows of final classes, drawn (the same)
  Scratch<ClassBits> filterRow_;          // the mode filter's row being filtered
};

}  // namespace ctab
