// Passes 5b and 6, shared by every mode: the final regions labelled in one sweep over
// the resolved runs, and their statistics summed into blobs.
#include <algorithm>

#include "label_sweep.h"
#include "segmenter_internal.h"

namespace ctab {

using detail::growTo;
using detail::LabelledRun;
using detail::LabelTally;
using detail::SweepRows;

namespace detail {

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
  static const bool hybrid = detail::hybridSweepSupported();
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
    labelCount_ = tally.labels;
    unitedLabels_ = tally.united;
    return;
  }
#endif
  SweepRows sweepRows(rows, seg.width);
  if (options_.connectivity == 8)
    detail::walkRows<1, false>(seg.runs, 0, seg.height, sweepRows, labelParent_.data(),
                               labelStats_.data(), tally);
  else
    detail::walkRows<0, false>(seg.runs, 0, seg.height, sweepRows, labelParent_.data(),
                               labelStats_.data(), tally);
  labelCount_ = tally.labels;
  unitedLabels_ = tally.united;
}

// Pass 6: each label's statistics go to its root; each root is one blob.
void Segmenter::collectBlobs(Segmentation& seg) {
  std::uint32_t* parent = labelParent_.data();
  const std::uint32_t labels = labelCount_;
  // Most frames' labels never meet (U-shapes are rare): then every label is a root.
  for (std::uint32_t l = 0; unitedLabels_ && l < labels; ++l) {
    if (parent[l] == l) continue;  // a root already: most labels
    const std::uint32_t root = detail::findRoot(parent, l);
    detail::LabelStats& r = labelStats_[root];
    const detail::LabelStats& s = labelStats_[l];
    r.area += s.area;
    r.runs += s.runs;
    r.negX0 = std::max(r.negX0, s.negX0);
    r.x1 = std::max(r.x1, s.x1);
    r.y0 = std::min(r.y0, s.y0);
    r.y1 = std::max(r.y1, s.y1);
    r.twiceSumX += s.twiceSumX;
    r.sumY += s.sumY;
  }
  // Sized once and then overwritten, instead of an emplace_back (a capacity check and
  // a cleared record) per blob.
  std::vector<Blob>& blobs = seg.blobs;
  if (blobs.size() < labels) blobs.resize(labels);
  std::size_t kept = 0;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const detail::LabelStats& s = labelStats_[l];
    if (parent[l] != l || s.area < static_cast<std::uint32_t>(options_.minArea)) continue;
    Blob& b = blobs[kept++];
    b.cls = s.cls;
    b.area = s.area;
    b.x0 = -s.negX0;
    b.y0 = s.y0;
    b.x1 = s.x1;
    b.y1 = s.y1;
    b.cx = static_cast<double>(s.twiceSumX) / (2.0 * s.area);
    b.cy = static_cast<double>(s.sumY) / s.area;
    b.runs = s.runs;
  }
  blobs.resize(kept);
}

}  // namespace ctab
