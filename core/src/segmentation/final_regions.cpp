// Passes 5b and 6, shared by every mode: the final regions labelled in one sweep over
// the resolved runs, and their statistics summed into blobs.
#include <algorithm>

#include "segmenter_internal.h"

namespace ctab {
namespace {

using detail::growTo;

struct LabelTally {
  std::uint32_t labels = 0;
  bool united = false;  // whether any two labels met
};

// The labelling sweep, with the connectivity's reach (0 or 1) known at compile time
// and all state in locals: in the member version the compiler spilled half of it.
using detail::LabelledRun;

template <int Reach, typename Stats>
LabelTally labelRuns(const RunList& fr, int height, LabelledRun* rows, std::size_t rowCapacity,
                     std::uint32_t* parent, Stats* stats) {
  constexpr std::uint32_t kNoLabel = ~0u;
  constexpr std::int32_t kBeyond = 1 << 20;
  const Run* runs = fr.runs.data();
  const std::uint32_t* rowStart = fr.rowStart.data();
  LabelledRun* above = rows;  // the previous row's runs, then a sentinel
  LabelledRun* current = rows + rowCapacity;
  above[0] = {kBeyond, kBeyond, 0, 0};
  std::uint32_t labels = 0;
  bool united = false;
  for (int y = 0; y < height; ++y) {
    const LabelledRun* a = above;
    LabelledRun* out = current;
    const std::size_t end = rowStart[y + 1];
    for (std::size_t j = rowStart[y]; j < end; ++j) {
      const Run r = runs[j];
      std::uint32_t label = kNoLabel;
      while (a->x1 + Reach <= r.x0)
        ++a;
      const LabelledRun* k = a;
      for (; k->x0 < r.x1 + Reach; ++k) {
        if (k->cls != r.cls) continue;
        if (label == kNoLabel) {
          label = k->label;
        } else if (k->label != label) {
          detail::unite(parent, label, k->label);
          united = true;
        }
      }
      // The next run starts at r.x1 or later: with 4-connectivity, of the runs above
      // just seen only the last can touch it, and only if it ends past r. Stepping
      // there now (a select) leaves the skip loop above with nothing to do unless the
      // row has gaps, instead of a data-dependent count of steps per run. (With
      // 8-connectivity the one before can touch it diagonally too.)
      if constexpr (Reach == 0) {
        if (k != a) a = k - 1 + ((k - 1)->x1 <= r.x1);
      }
      const std::int64_t length = r.x1 - r.x0;
      const std::int64_t twiceSumX = (static_cast<std::int64_t>(r.x0) + r.x1 - 1) * length;
      if (label == kNoLabel) {
        label = labels++;
        parent[label] = label;
        Stats& s = stats[label];
        s.area = static_cast<std::uint32_t>(length);
        s.runs = 1;
        s.x0 = r.x0;
        s.x1 = r.x1 - 1;
        s.y0 = s.y1 = r.y;
        s.twiceSumX = twiceSumX;
        s.sumY = r.y * length;
        s.cls = r.cls;
      } else {
        Stats& s = stats[label];
        s.area += static_cast<std::uint32_t>(length);
        s.runs += 1;
        s.x0 = std::min<int>(s.x0, r.x0);
        s.x1 = std::max<int>(s.x1, r.x1 - 1);
        s.y1 = r.y;  // rows come in order; y0 is the label's first row
        s.twiceSumX += twiceSumX;
        s.sumY += r.y * length;
      }
      *out++ = {r.x0, r.x1, label, r.cls};
    }
    *out = {kBeyond, kBeyond, 0, 0};
    std::swap(above, current);
  }
  LabelTally tally;
  tally.labels = labels;
  tally.united = united;
  return tally;
}

}  // namespace

// Pass 5b: final regions in one sweep over the runs. Each run takes the label of the
// first equal run above that it touches (or a new one), labels that meet are united,
// and each label sums its runs' statistics; the smaller label stays the root, so a
// region's root label is that of its first run.
void Segmenter::labelFinalRegions(const Segmentation& seg) {
  const std::size_t n = seg.runs.runs.size();
  // Two rows of labelled runs (a row has at most width runs) and their sentinels.
  const std::size_t rowCapacity = static_cast<std::size_t>(seg.width) + 1;
  growTo(labelRows_, 2 * rowCapacity);
  growTo(labelParent_, n);
  growTo(labelStats_, n);
  LabelledRun* rows = labelRows_.data();
  const LabelTally tally = options_.connectivity == 8
                               ? labelRuns<1>(seg.runs, seg.height, rows, rowCapacity,
                                              labelParent_.data(), labelStats_.data())
                               : labelRuns<0>(seg.runs, seg.height, rows, rowCapacity,
                                              labelParent_.data(), labelStats_.data());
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
    LabelStats& r = labelStats_[root];
    const LabelStats& s = labelStats_[l];
    r.area += s.area;
    r.runs += s.runs;
    r.x0 = std::min(r.x0, s.x0);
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
    const LabelStats& s = labelStats_[l];
    if (parent[l] != l || s.area < static_cast<std::uint32_t>(options_.minArea)) continue;
    Blob& b = blobs[kept++];
    b.cls = s.cls;
    b.area = s.area;
    b.x0 = s.x0;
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
