// The final labelling sweep (pass 5b) as its two builds share it: the walk over the
// runs above (final_regions.cpp, built for the baseline target) and, on x86 CPUs with
// AVX2, BMI1 and BMI2, label_sweep_x86.cpp, which takes dense rows pixel-wise with bit
// masks and hands stretches of sparse rows to the walk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>

#include "ctab/segmentation.h"

namespace ctab::detail {

struct LabelTally {
  std::uint32_t labels = 0;
  bool united = false;  // whether any two labels met
};

/// The sweep's two rows of labelled runs (a row has at most width runs). Each row ends
/// in a sentinel whose x0 and x1 exceed every run's, so the walk needs no bounds
/// checks (removing them made the sweep a fifth faster).
struct SweepRows {
  static constexpr std::int32_t kBeyond = 1 << 20;
  static std::size_t capacity(int width) { return static_cast<std::size_t>(width) + 1; }
  LabelledRun* above;
  LabelledRun* current;
  SweepRows(LabelledRun* buffer, int width) : above(buffer), current(buffer + capacity(width)) {
    above[0] = {kBeyond, kBeyond, 0, 0};
  }
  void endRow(LabelledRun* end) {
    *end = {kBeyond, kBeyond, 0, 0};
    std::swap(above, current);
  }
};

/// Whether a row is dense enough for the x86 sweep's pixel way: at least one run per
/// 20 pixels of the span its runs cover (speckle, where the walk mispredicts), and
/// enough runs to pay for the span's mask. Judged by the count and the span alone: a
/// pass over the runs to look closer (how many touch their neighbour) cost more than
/// it saved.
inline bool denseRow(const Run* begin, const Run* end) {
  const std::ptrdiff_t runs = end - begin;
  return runs >= 8 && runs * 20 >= end[-1].x1 - begin->x0;
}

/// The walk over rows from..height-1; with StopAtDense it stops before the first dense
/// row (the x86 sweep takes that one) and returns its index, else returns height.
/// Built for the baseline target in final_regions.cpp: inlined into the AVX2 sweep it
/// spilled registers around every run's loop.
template <int Reach, bool StopAtDense>
int walkRows(const RunList& runs, int from, int height, SweepRows& rows, std::uint32_t* parent,
             LabelStats* stats, LabelTally& tally);
extern template int walkRows<0, true>(const RunList&, int, int, SweepRows&, std::uint32_t*,
                                      LabelStats*, LabelTally&);

#if defined(__x86_64__)
/// The 4-connected sweep with dense rows taken pixel-wise (AVX2, BMI1 and BMI2):
/// `classes` is the image the runs were encoded from, or null: then the rows it needs
/// are drawn into `classRows`. Same labels as the walk.
LabelTally labelRunsHybrid(const RunList& runs, const ClassBits* classes, int width, int height,
                           LabelledRun* rowBuffer, std::uint64_t* bits, std::uint32_t* labelRows,
                           ClassBits* classRows, std::uint32_t* parent, LabelStats* stats);
/// (Whether this CPU runs labelRunsHybrid: supportsLabelSweepAvx2 in cpu_features.h.)
/// Words of `bits` and of `labelRows` that labelRunsHybrid needs for a row width.
inline std::size_t hybridSweepBitWords(int width) {
  return static_cast<std::size_t>(width + 63) / 64 + 2;
}
inline std::size_t hybridSweepLabelWords(int width) {
  return 2 * (static_cast<std::size_t>(width) + 16);
}
inline std::size_t hybridSweepClassBytes(int width) {
  return 2 * (static_cast<std::size_t>(width) + 64);
}
#endif

}  // namespace ctab::detail
