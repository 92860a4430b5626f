// The final labelling sweep (pass 5b), shared by its two builds: the portable one in
// final_regions.cpp, which walks the runs of the row above for every run, and the x86
// one in label_sweep_x86.cpp, which takes dense rows pixel-wise with bit masks and
// walks the others with the same code as the portable one.
#pragma once

#include <algorithm>
#include <cstdint>

#include "ctab/segmentation.h"

#include "segmenter_internal.h"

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

inline void startLabel(LabelStats& s, const Run& r) {
  const std::int64_t length = r.x1 - r.x0;
  s.area = static_cast<std::uint32_t>(length);
  s.runs = 1;
  s.negX0 = -r.x0;
  s.x1 = r.x1 - 1;
  s.y0 = s.y1 = r.y;
  s.twiceSumX = (static_cast<std::int64_t>(r.x0) + r.x1 - 1) * length;
  s.sumY = r.y * length;
  s.cls = r.cls;
}

inline void addRun(LabelStats& s, const Run& r) {
  const std::int64_t length = r.x1 - r.x0;
  s.area += static_cast<std::uint32_t>(length);
  s.runs += 1;
  s.negX0 = std::max<std::int32_t>(s.negX0, -r.x0);
  s.x1 = std::max<std::int32_t>(s.x1, r.x1 - 1);
  s.y1 = r.y;  // rows come in order; y0 is the label's first row
  s.twiceSumX += (static_cast<std::int64_t>(r.x0) + r.x1 - 1) * length;
  s.sumY += r.y * length;
}

/// One row of the walk: each run takes the label of the first equal run above that it
/// touches (or a new one), labels that meet are united, and each label sums its runs'
/// statistics. The connectivity's reach (0 or 1) is known at compile time and all
/// state lives in locals: as a member function the compiler spilled half of it.
/// Returns the end of the row's labelled runs in `out`.
template <int Reach>
inline LabelledRun* walkRow(const Run* r, const Run* end, const LabelledRun* a, LabelledRun* out,
                            std::uint32_t* parent, LabelStats* stats, std::uint32_t& labels,
                            bool& united) {
  constexpr std::uint32_t kNoLabel = ~0u;
  // Locals, stored back once: through the references every store to the statistics
  // might change them, which made the walk 5% slower.
  std::uint32_t next = labels;
  bool anyUnited = false;
  for (; r != end; ++r) {
    const Run run = *r;
    std::uint32_t label = kNoLabel;
    while (a->x1 + Reach <= run.x0)
      ++a;
    const LabelledRun* k = a;
    for (; k->x0 < run.x1 + Reach; ++k) {
      if (k->cls != run.cls) continue;
      if (label == kNoLabel) {
        label = k->label;
      } else if (k->label != label) {
        unite(parent, label, k->label);
        anyUnited = true;
      }
    }
    // The next run starts at run.x1 or later: with 4-connectivity, of the runs above
    // just seen only the last can touch it, and only if it ends past this one.
    // Stepping there now (a select) leaves the skip loop above with nothing to do
    // unless the row has gaps, instead of a data-dependent count of steps per run.
    // (With 8-connectivity the one before can touch it diagonally too.)
    if constexpr (Reach == 0) {
      if (k != a) a = k - 1 + ((k - 1)->x1 <= run.x1);
    }
    if (label == kNoLabel) {
      label = next++;
      parent[label] = label;
      startLabel(stats[label], run);
    } else {
      addRun(stats[label], run);
    }
    *out++ = {run.x0, run.x1, label, run.cls};
  }
  labels = next;
  united |= anyUnited;
  return out;
}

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
/// Whether this CPU runs labelRunsHybrid.
bool hybridSweepSupported();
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
