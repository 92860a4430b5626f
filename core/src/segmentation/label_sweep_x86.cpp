// The 4-connected labelling sweep for x86 CPUs with AVX2, BMI1 and BMI2: dense rows
// pixel-wise with bit masks, the others by the portable walk.
//
// Why: in speckle (runs of one or two pixels of classes that alternate at random) the
// walk's loops over the runs above and its new-or-known branch are coin flips, and a
// camera never shows the predictor the same frame twice (docs/PERFORMANCE.md). A
// pixel row decides each run with the same instructions whatever its neighbours: a
// bit mask of the pixels whose class equals the pixel above says which pixels above
// the run share its class, the lowest such bit names the label it joins (read off a
// row of labels per pixel), and its statistics go to that label or to a fresh one
// chosen by a select. Sparse rows (a field with a few noise pixels, a real frame's
// long runs) the walk predicts well and takes for less, so each row goes the way that
// suits it (denseRow() in label_sweep.h).
#include "label_sweep.h"
#include "segmenter_internal.h"
#include "unaligned_loads.h"

#if defined(__x86_64__)
#include <climits>
#include <cstddef>
#include <immintrin.h>

#define CTAB_SWEEP_TARGET __attribute__((target("avx2,bmi,bmi2")))

namespace ctab::detail {
namespace {

// Pixels per window: a 64-bit load at byte x / 8 shifted by x % 8 holds 57 valid bits.
constexpr unsigned kWindow = 56;

// Bit i: whether pixel x + i equals the pixel above, for i < n <= kWindow, read off
// equalBits' mask.
CTAB_SWEEP_TARGET inline std::uint64_t equalWindow(const std::uint8_t* equalAbove, unsigned x,
                                                   unsigned n) {
  return _bzhi_u64(load64(equalAbove + (x >> 3)) >> (x & 7), n);
}

// Bit x of out: a[x] == b[x], for the 64-pixel words that hold pixels from..to-1
// (to > from). Windows read a word past the last; its bits lie past every run and
// are masked off.
CTAB_SWEEP_TARGET void equalBits(const ClassBits* a, const ClassBits* b, int width, int from,
                                 int to, std::uint64_t* out) {
  int x = from & ~63;
  for (; x < to && x + 64 <= width; x += 64) {
    const auto* pa = reinterpret_cast<const __m256i*>(a + x);
    const auto* pb = reinterpret_cast<const __m256i*>(b + x);
    const auto low = static_cast<std::uint32_t>(
        _mm256_movemask_epi8(_mm256_cmpeq_epi8(_mm256_loadu_si256(pa), _mm256_loadu_si256(pb))));
    const auto high = static_cast<std::uint32_t>(_mm256_movemask_epi8(
        _mm256_cmpeq_epi8(_mm256_loadu_si256(pa + 1), _mm256_loadu_si256(pb + 1))));
    out[x >> 6] = low | static_cast<std::uint64_t>(high) << 32;
  }
  if (x < to) {  // the row's last, partial word
    std::uint64_t m = 0;
    for (int i = 0; x + i < width; ++i)
      m |= static_cast<std::uint64_t>(a[x + i] == b[x + i]) << i;
    out[x >> 6] = m;
  }
}

// Label rows: the label of every pixel's run, written by a pixel row for a pixel row
// below it (or drawn from the walk's runs). Pixels of class none hold stale labels,
// never read: a run reads only pixels above of its own class.
constexpr int kLabelPad = 16;  // a short run's label is stored as 8 lanes at once
constexpr int kClassPad = 64;  // a drawn class row is stored 32 bytes at a time

CTAB_SWEEP_TARGET inline void fillLabels(std::uint32_t* labels, unsigned x0, unsigned x1,
                                         std::uint32_t label) {
  const __m256i v = _mm256_set1_epi32(static_cast<int>(label));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(labels + x0), v);
  for (unsigned x = x0 + 8; x < x1; x += 8)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(labels + x), v);
}

CTAB_SWEEP_TARGET void drawLabels(const LabelledRun* runs, std::uint32_t* labels) {
  for (const LabelledRun* r = runs; r->x0 != SweepRows::kBeyond; ++r)
    fillLabels(labels, static_cast<unsigned>(r->x0), static_cast<unsigned>(r->x1), r->label);
}

// A short run touching two or more equal runs above (rare): each further one, at the
// starts of the bit groups in `groups`, is united with the run's label.
CTAB_SWEEP_TARGET __attribute__((noinline)) bool uniteGroups(std::uint32_t* parent,
                                                             const std::uint32_t* labelsAbove,
                                                             unsigned x0, std::uint64_t groups,
                                                             std::uint32_t label) {
  bool united = false;
  for (; groups; groups &= groups - 1) {
    const std::uint32_t other = labelsAbove[x0 + static_cast<unsigned>(_tzcnt_u64(groups))];
    if (other != label) {
      unite(parent, label, other);
      united = true;
    }
  }
  return united;
}

// The run's label: `joined`, or the fresh slot `next` (and the count advanced) when
// joined is ~0u (no equal pixel above). Conditional moves: GCC compiles the select
// to a branch whatever it is written as, and in speckle the branch is a coin flip.
inline std::uint32_t takeLabel(std::uint32_t joined, std::uint32_t& next) {
  std::uint32_t label = joined;
  const std::uint32_t advanced = next + 1;
  __asm__(
      "cmpl $-1, %[joined]\n\t"
      "cmove %[next], %[label]\n\t"
      "cmove %[advanced], %[next]"
      : [label] "+r"(label), [next] "+r"(next)
      : [joined] "r"(joined), [advanced] "r"(advanced)
      : "cc");
  return label;
}

struct Joined {
  std::uint32_t label;  // ~0u: no equal run above
  bool united;
};

// A run longer than one window, window by window: the first equal run above names
// its label, the others are united with it.
CTAB_SWEEP_TARGET __attribute__((noinline)) Joined joinLongRun(std::uint32_t* parent,
                                                               const std::uint32_t* labelsAbove,
                                                               const std::uint8_t* equalAbove,
                                                               unsigned x0, unsigned x1) {
  Joined j{~0u, false};
  std::uint64_t carry = 0;  // whether the window before ended on an equal pixel
  for (unsigned s = x0; s < x1; s += kWindow) {
    const unsigned n = std::min(kWindow, x1 - s);
    const std::uint64_t m = equalWindow(equalAbove, s, n);
    std::uint64_t groups = m & ~((m << 1) | carry);
    carry = (m >> (n - 1)) & 1;
    if (groups && j.label == ~0u) {
      j.label = labelsAbove[s + static_cast<unsigned>(_tzcnt_u64(groups))];
      groups &= groups - 1;
    }
    if (groups) j.united |= uniteGroups(parent, labelsAbove, s, groups, j.label);
  }
  return j;
}

// One dense row, pixel-wise. Every run sets up the next label's slot with neutral
// statistics and parent, and adds its share to its label: the slot is kept (the
// label count grows) only when no equal pixel lies above, a select instead of the
// walk's coin-flip branch. The row's labels go to a label row when the row below is
// dense too, else to the walk's runs.
template <bool ForWalk>
CTAB_SWEEP_TARGET __attribute__((noinline)) LabelledRun* pixelRow(
    const Run* r, const Run* end, const std::uint32_t* labelsAbove, const std::uint8_t* equalAbove,
    std::uint32_t* labelsHere, LabelledRun* out, std::uint32_t* parent, LabelStats* stats,
    std::uint32_t& labels, bool& united) {
  static_assert(offsetof(LabelStats, negX0) == 8 && offsetof(LabelStats, twiceSumX) == 16 &&
                offsetof(LabelStats, sumY) == 24);
  const __m256i neutral = _mm256_setr_epi32(0, 0, INT_MIN, INT_MIN, 0, 0, 0, 0);
  const __m128i noEnds = _mm_set1_epi32(INT_MIN);
  const __m256i noEnds256 = _mm256_set1_epi32(INT_MIN);
  std::uint32_t next = labels;
  bool anyUnited = false;
  for (; r != end; ++r) {
    const Run run = *r;
    const unsigned x0 = run.x0, x1 = run.x1, length = x1 - x0, y = run.y;
    std::uint32_t joined;
    if (length <= kWindow) {
      const std::uint64_t equal = equalWindow(equalAbove, x0, length);
      const auto first = static_cast<unsigned>(_tzcnt_u64(equal | (1ull << length)));
      joined = labelsAbove[x0 + first] | (0u - (equal == 0));
      std::uint64_t more = equal & ~(equal << 1);  // the first pixel of each equal run
      more &= more - 1;
      if (__builtin_expect(more != 0, 0))
        anyUnited |= uniteGroups(parent, labelsAbove, x0, more, joined);
    } else {
      const Joined j = joinLongRun(parent, labelsAbove, equalAbove, x0, x1);
      joined = j.label;
      anyUnited |= j.united;
    }
    parent[next] = next;
    LabelStats* fresh = stats + next;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(fresh), neutral);
    fresh->y0 = fresh->y1 = static_cast<std::int32_t>(y);
    fresh->cls = run.cls;
    const std::uint32_t label = takeLabel(joined, next);
    // One add counts area and runs and sums both sums, one max widens -x0 and x1 (the
    // other lanes' maximum is with INT_MIN, which leaves them as they are).
    auto* s = reinterpret_cast<__m256i*>(stats + label);
    const __m128i counts = _mm_cvtsi64_si128(static_cast<long long>(length | 1ull << 32));
    const __m128i ends = _mm_insert_epi64(
        noEnds,
        static_cast<long long>(static_cast<std::uint64_t>(x1 - 1) << 32 |
                               static_cast<std::uint32_t>(-static_cast<std::int32_t>(x0))),
        1);
    const __m128i sums =
        _mm_insert_epi64(_mm_cvtsi64_si128(static_cast<long long>(x0 + x1 - 1) * length),
                         static_cast<long long>(y) * length, 1);
    const __m256i add = _mm256_inserti128_si256(_mm256_castsi128_si256(counts), sums, 1);
    const __m256i widen = _mm256_inserti128_si256(noEnds256, ends, 0);
    _mm256_storeu_si256(s, _mm256_max_epi32(_mm256_add_epi64(_mm256_loadu_si256(s), add), widen));
    stats[label].y1 = static_cast<std::int32_t>(y);
    if constexpr (ForWalk)
      *out++ = {run.x0, run.x1, label, run.cls};
    else
      fillLabels(labelsHere, x0, x1, label);
  }
  labels = next;
  united |= anyUnited;
  return out;
}

// Draws a row's classes from its runs (none between them), for modes whose final runs
// have no class image: each run is stored 32 pixels at a time and followed by 32
// pixels of none, which clears what its last store wrote past its end.
CTAB_SWEEP_TARGET void drawClasses(const Run* r, const Run* end, int width, ClassBits* row) {
  const __m256i none = _mm256_setzero_si256();
  for (int x = 0; x < width; x += 32)
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + x), none);
  for (; r != end; ++r) {
    const __m256i cls = _mm256_set1_epi8(static_cast<char>(r->cls));
    for (int x = r->x0; x < r->x1; x += 32)
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + x), cls);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(row + r->x1), none);
  }
}

}  // namespace


CTAB_SWEEP_TARGET LabelTally labelRunsHybrid(const RunList& fr, const ClassBits* classes, int width,
                                             int height, LabelledRun* rowBuffer,
                                             std::uint64_t* bits, std::uint32_t* labelRows,
                                             ClassBits* classRows, std::uint32_t* parent,
                                             LabelStats* stats) {
  const std::size_t classStride = static_cast<std::size_t>(width) + kClassPad;
  std::uint64_t* equal = bits;  // one padding word: windows load 8 bytes
  const std::size_t labelStride = static_cast<std::size_t>(width) + kLabelPad;
  std::uint32_t* labelRow[2] = {labelRows, labelRows + labelStride};
  SweepRows rows(rowBuffer, width);
  const Run* runs = fr.runs.data();
  const std::uint32_t* rowStart = fr.rowStart.data();
  LabelTally tally;
  int y = 0;
  while (y < height) {
    y = walkRows<0, true>(fr, y, height, rows, parent, stats, tally);
    // Rows y, y + 1, ... are dense; the row above y wrote the walk's runs.
    bool aboveInLabelRow = false;
    for (; y < height; ++y) {
      const Run* begin = runs + rowStart[y];
      const Run* end = runs + rowStart[y + 1];
      std::uint32_t* labelsHere = labelRow[y & 1];
      std::uint32_t* labelsAbove = labelRow[(y + 1) & 1];
      const ClassBits* row;
      const ClassBits* rowAbove;
      if (classes) {
        row = classes + static_cast<std::size_t>(y) * width;
        rowAbove = row - width;
      } else {  // drawn: this row, and the row above when the walk took it
        ClassBits* here = classRows + (y & 1) * classStride;
        ClassBits* above = classRows + ((y + 1) & 1) * classStride;
        drawClasses(begin, end, width, here);
        if (!aboveInLabelRow) drawClasses(runs + rowStart[y - 1], runs + rowStart[y], width, above);
        row = here;
        rowAbove = above;
      }
      equalBits(row, rowAbove, width, begin->x0, end[-1].x1, equal);
      if (!aboveInLabelRow) drawLabels(rows.above, labelsAbove);
      const auto* equalBytes = reinterpret_cast<const std::uint8_t*>(equal);
      if (y + 1 < height && denseRow(end, runs + rowStart[y + 2])) {
        pixelRow<false>(begin, end, labelsAbove, equalBytes, labelsHere, rows.current, parent,
                        stats, tally.labels, tally.united);
        aboveInLabelRow = true;
      } else {
        rows.endRow(pixelRow<true>(begin, end, labelsAbove, equalBytes, labelsHere, rows.current,
                                   parent, stats, tally.labels, tally.united));
        ++y;
        break;
      }
    }
  }
  return tally;
}

}  // namespace ctab::detail
#endif
