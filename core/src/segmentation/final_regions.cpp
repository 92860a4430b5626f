// Passes 5b and 6, shared by every mode: the final regions labelled in one sweep over
// the resolved runs, and their statistics summed into blobs.
#include <algorithm>

#include "blob_records.h"
#include "cpu_features.h"
#include "label_sweep.h"
#include "segmenter_internal.h"

namespace ctab {

using detail::growTo;
using detail::LabelledRun;
using detail::LabelTally;
using detail::SweepRows;

namespace detail {
namespace {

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

}  // namespace

template <int Reach, bool StopAtDense>
int walkRows(const RunList& fr, int from, int height, SweepRows& rows, std::uint32_t* parent,
             LabelStats* stats, LabelTally& tally) {
  const Run* runs = fr.runs.data();
  const std::uint32_t* rowStart = fr.rowStart.data();
  std::uint32_t labels = tally.labels;
  bool united = tally.united;
  int y = from;
  for (; y < height; ++y) {
    const Run* begin = runs + rowStart[y];
    const Run* end = runs + rowStart[y + 1];
    if constexpr (StopAtDense)
      if (y > 0 && denseRow(begin, end)) break;
    rows.endRow(
        walkRow<Reach>(begin, end, rows.above, rows.current, parent, stats, labels, united));
  }
  tally.labels = labels;
  tally.united = united;
  return y;
}
template int walkRows<0, true>(const RunList&, int, int, SweepRows&, std::uint32_t*, LabelStats*,
                               LabelTally&);

}  // namespace detail

// Pass 5b: final regions in one sweep over the runs. Each run takes the label of the
// first equal run above that it touches (or a new one), labels that meet are united,
// and each label sums its runs' statistics; the smaller label stays the root, so a
// region's root label is that of its first run.
void Segmenter::labelFinalRegions(const Segmentation& seg) {
  const std::size_t n = seg.runs.runs.size();
  growTo(labelRows_, 2 * SweepRows::capacity(seg.width));
  // One label per run at most, and the slot a pixel row sets up for the run after
  // its last.
  growTo(labelParent_, n + 1);
  growTo(labelStats_, n + 1);
  LabelledRun* rows = labelRows_.data();
  LabelTally tally;
#if defined(__x86_64__)
  static const bool hybrid = detail::supportsLabelSweepAvx2(detail::cpuFeatures());
  if (hybrid && options_.connectivity == 4 && options_.kernels == KernelChoice::Best) {
    // The final runs are the raw runs in plain mode, and in the others when no run is
    // ambiguous: then the raw classes are their image. Otherwise the sweep draws the
    // rows it needs from the final runs.
    const bool finalIsRaw = options_.mode == SegmentationMode::Plain ||
                            ambiguousRowStart_[static_cast<std::size_t>(seg.height)] == 0;
    const ClassBits* classes = finalIsRaw ? seg.rawClasses.pixels.data() : nullptr;
    growTo(sweepBits_, detail::hybridSweepBitWords(seg.width));
    growTo(sweepLabels_, detail::hybridSweepLabelWords(seg.width));
    growTo(sweepClasses_, detail::hybridSweepClassBytes(seg.width));
    tally = detail::labelRunsHybrid(seg.runs, classes, seg.width, seg.height, rows,
                                    sweepBits_.data(), sweepLabels_.data(), sweepClasses_.data(),
                                    labelParent_.data(), labelStats_.data());
  } else
#endif
  {
    SweepRows sweepRows(rows, seg.width);
    if (options_.connectivity == 8)
      detail::walkRows<1, false>(seg.runs, 0, seg.height, sweepRows, labelParent_.data(),
                                 labelStats_.data(), tally);
    else
      detail::walkRows<0, false>(seg.runs, 0, seg.height, sweepRows, labelParent_.data(),
                                 labelStats_.data(), tally);
  }
  labelCount_ = tally.labels;
  unitedLabels_ = tally.united;
}

// Pass 6: each label's statistics go to its root; each root is one blob.
void Segmenter::collectBlobs(Segmentation& seg) {
  std::uint32_t* parent = labelParent_.data();
  detail::LabelStats* stats = labelStats_.data();
  const std::uint32_t labels = labelCount_;
  const auto minArea = static_cast<std::uint32_t>(options_.minArea);
  // Sized once and then overwritten, instead of an emplace_back (a capacity check and
  // a cleared record) per blob.
  std::vector<Blob>& blobs = seg.blobs;
  if (blobs.size() < labels) blobs.resize(labels);
  auto mergeIntoRoots = detail::mergeIntoRoots;
  auto writeBlobs = detail::writeBlobs;
#if defined(__x86_64__)
  static const bool avx2 = detail::supportsBlobRecordsAvx2(detail::cpuFeatures());
  if (avx2 && options_.kernels == KernelChoice::Best) {
    mergeIntoRoots = detail::mergeIntoRootsAvx2;
    writeBlobs = detail::writeBlobsAvx2;
  }
#endif
  // Most frames' labels never meet (U-shapes are rare): then every label is a root.
  if (unitedLabels_) mergeIntoRoots(stats, parent, labels);
  blobs.resize(writeBlobs(stats, parent, labels, minArea, blobs.data()));
}

}  // namespace ctab
