// Passes 2 to 5a of the ambiguous pipeline: ambiguous runs grouped into regions with
// their perimeter votes counted in the same sweep, the regions' vote totals, their
// resolution, and the resolved runs.
//
// Every pass is a straight walk over runs whose cost does not depend on how the
// ambiguity is spread: the sweep decides with look-up tables and masks instead of
// branches, because in speckle (ambiguous single pixels among unambiguous ones) every
// such branch is a coin flip.
#include <algorithm>
#include <cstring>

#include "segmenter_internal.h"

namespace ctab {

using detail::growTo;
using detail::kClassBytes;

// Passes 2 and 3 together, row by row over the rows that hold ambiguous runs and the
// rows below them. Each ambiguous run gets a new label (its region, until unions say
// otherwise); each touching pair of runs is seen once, from the lower run or the
// right one:
// - two ambiguous runs of equal class sharing a column: their labels are united;
// - an ambiguous run and a single-class run of one of its members: the edge count
//   (the columns they share, or 1 side by side) is a vote for that member, added to
//   the ambiguous run's label.
// Label 0 is a sink: masked-off votes land there instead of behind a branch, since in
// speckle (ambiguous single pixels among unambiguous ones) every such branch is a
// coin flip.
void Segmenter::groupAndVote(const Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  const std::uint32_t* ambiguousStart = ambiguousRowStart_.data();
  const std::size_t ambiguousRuns = ambiguousStart[seg.height];
  regionCount_ = 0;
  regionsUnited_ = false;
  if (ambiguousRuns == 0) return;
  const Run* runs = rr.runs.data();
  const std::uint32_t* rowStart = rr.rowStart.data();
  growTo(runLabel_, rr.runs.size());
  // Labels 1..ambiguousRuns, the sink, and one slot that the last run may write.
  const std::size_t slots = ambiguousRuns + 2;
  growTo(regionParent_, slots);
  growTo(regionClass_, slots);
  growTo(votes_, slots * kMaxClasses);
  std::uint32_t* label = runLabel_.data();
  std::uint32_t* parent = regionParent_.data();
  ClassBits* regionClass = regionClass_.data();
  std::uint32_t* votes = votes_.data();
  std::fill_n(votes, kMaxClasses, 0u);  // the sink
  parent[0] = 0;
  regionClass[0] = 0;
  std::uint32_t next = 1;
  bool united = false;
  bool previousRowLabelled = false;
  for (int y = 0; y < seg.height; ++y) {
    const bool ambiguousHere = ambiguousStart[y + 1] > ambiguousStart[y];
    const bool ambiguousAbove = y > 0 && ambiguousStart[y] > ambiguousStart[y - 1];
    // Votes and unions need an ambiguous run on one side of the pair.
    if (!ambiguousHere && !ambiguousAbove) {
      previousRowLabelled = false;
      continue;
    }
    const std::uint32_t b0 = rowStart[y], b1 = rowStart[y + 1];
    std::uint32_t a = y > 0 ? rowStart[y - 1] : b0;
    const std::uint32_t aEnd = b0;
    // The row above was skipped (no ambiguous run in it or above it): its runs are
    // unambiguous, their label the sink.
    if (!previousRowLabelled) std::fill(label + a, label + aEnd, 0u);
    for (std::uint32_t j = b0; j < b1; ++j) {
      const Run b = runs[j];
      const std::uint32_t bAmbiguous = kClassBytes.ambiguous[b.cls];
      // A new label, written whether or not the run is ambiguous and kept only if it is.
      parent[next] = next;
      regionClass[next] = b.cls;
      std::fill_n(votes + static_cast<std::size_t>(next) * kMaxClasses, kMaxClasses, 0u);
      const std::uint32_t own = bAmbiguous ? next : 0;
      next += bAmbiguous;
      label[j] = own;
      std::uint32_t* ownVotes = votes + static_cast<std::size_t>(own) * kMaxClasses;
      // Side by side: the runs left and right, when they touch.
      if (j > b0) {
        const Run& l = runs[j - 1];
        const std::uint32_t counts =
            bAmbiguous & kClassBytes.single[l.cls] & (l.x1 == b.x0) & ((l.cls & b.cls) != 0);
        ownVotes[kClassBytes.singleBit[l.cls]] += counts;
      }
      if (j + 1 < b1) {
        const Run& r = runs[j + 1];
        const std::uint32_t counts =
            bAmbiguous & kClassBytes.single[r.cls] & (r.x0 == b.x1) & ((r.cls & b.cls) != 0);
        ownVotes[kClassBytes.singleBit[r.cls]] += counts;
      }
      // Above: the runs sharing columns with b (runs above that end left of b end
      // left of every later b too).
      while (a < aEnd && runs[a].x1 <= b.x0)
        ++a;
      for (std::uint32_t k = a; k < aEnd && runs[k].x0 < b.x1; ++k) {
        const Run up = runs[k];
        const std::uint32_t upAmbiguous = kClassBytes.ambiguous[up.cls];
        const auto shared = static_cast<std::uint32_t>(std::min(up.x1, b.x1) - std::max(up.x0, b.x0));
        // At most one side can vote: the ambiguous one, for the other's class.
        const ClassBits other = upAmbiguous ? b.cls : up.cls;
        const std::uint32_t target = upAmbiguous ? label[k] : own;
        const std::uint32_t counts = (upAmbiguous | bAmbiguous) & kClassBytes.single[other] &
                                     ((up.cls & b.cls) != 0);
        votes[static_cast<std::size_t>(target) * kMaxClasses + kClassBytes.singleBit[other]] +=
            shared & (0u - counts);
        if (upAmbiguous & (up.cls == b.cls)) {
          detail::unite(parent, label[k], own);
          united = true;
        }
      }
    }
    previousRowLabelled = true;
  }
  regionCount_ = next;  // labels 0 (the sink) to next - 1
  regionsUnited_ = united;
}

// Each label's votes go to its region's root (the labels of one region are united),
// and every label points at its root directly.
void Segmenter::totalVotes() {
  if (!regionsUnited_) return;  // every label a region of its own
  std::uint32_t* parent = regionParent_.data();
  std::uint32_t* votes = votes_.data();
  for (std::uint32_t l = 1; l < regionCount_; ++l) {
    if (parent[l] == l) continue;
    const std::uint32_t root = detail::findRoot(parent, l);
    parent[l] = root;
    for (int c = 0; c < kMaxClasses; ++c)
      votes[root * kMaxClasses + static_cast<std::uint32_t>(c)] +=
          votes[l * kMaxClasses + static_cast<std::uint32_t>(c)];
  }
}

// Pass 4: the best-voted member wins (lowest bit on a tie) if it beats the threshold;
// a label that is not a root takes its root's decision (roots come first).
void Segmenter::resolveRegions() {
  growTo(resolved_, std::max<std::size_t>(regionCount_, 1));
  const std::uint32_t* parent = regionParent_.data();
  const std::uint32_t* votes = votes_.data();
  const ClassBits* regionClass = regionClass_.data();
  const std::uint32_t threshold = static_cast<std::uint32_t>(options_.threshold);
  resolved_[0] = 0;
  for (std::uint32_t l = 1; l < regionCount_; ++l) {
    if (parent[l] != l) {
      resolved_[l] = resolved_[parent[l]];
      continue;
    }
    const std::uint32_t* v = votes + static_cast<std::size_t>(l) * kMaxClasses;
    int best = -1;
    std::uint32_t bestVotes = 0;
    for (unsigned bits = regionClass[l]; bits != 0; bits &= bits - 1) {
      const int c = __builtin_ctz(bits);
      if (best < 0 || v[c] > bestVotes) {
        best = c;
        bestVotes = v[c];
      }
    }
    resolved_[l] = bestVotes > threshold ? static_cast<ClassBits>(1u << best) : ClassBits{0};
  }
}

// Pass 5a: the resolved runs, each row's successive runs of equal class joined and
// none dropped. Rows without an ambiguous run are maximal already and are copied.
void Segmenter::mergeResolvedRuns(Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  RunList& out = seg.runs;
  if (regionCount_ == 0) {  // nothing to resolve: the raw runs are already maximal
    detail::copyRuns(rr, out);
    return;
  }
  out.runs.resize(rr.runs.size());
  out.rowStart.resize(static_cast<std::size_t>(seg.height) + 1);
  const Run* src = rr.runs.data();
  Run* dst = out.runs.data();
  const std::uint32_t* label = runLabel_.data();
  const ClassBits* resolved = resolved_.data();
  std::uint32_t n = 0;
  for (int y = 0; y < seg.height; ++y) {
    out.rowStart[static_cast<std::size_t>(y)] = n;
    const std::uint32_t begin = rr.rowStart[static_cast<std::size_t>(y)];
    const std::uint32_t end = rr.rowStart[static_cast<std::size_t>(y) + 1];
    if (ambiguousRowStart_[static_cast<std::size_t>(y) + 1] ==
        ambiguousRowStart_[static_cast<std::size_t>(y)]) {
      std::memcpy(dst + n, src + begin, (end - begin) * sizeof(Run));
      n += end - begin;
      continue;
    }
    // The open run stays in a register as 64 bits; each resolved run either extends
    // it, replaces it (writing it out) or, resolved to none, leaves it. Selects, not
    // branches: which of the three happens is the speckle's coin flip again.
    std::uint64_t open = 0;
    bool haveOpen = false;
    for (std::uint32_t i = begin; i < end; ++i) {
      Run r = src[i];
      const ClassBits resolvedClass = resolved[label[i]];
      r.cls = kClassBytes.ambiguous[r.cls] ? resolvedClass : r.cls;
      std::uint64_t bits;
      std::memcpy(&bits, &r, sizeof bits);
      Run o;
      std::memcpy(&o, &open, sizeof o);
      const bool keep = r.cls != 0;
      const bool join = haveOpen & keep & (o.cls == r.cls) & (o.x1 == r.x0);
      const bool emit = haveOpen & keep & !join;
      std::memcpy(dst + n, &open, sizeof open);
      n += emit;
      Run joined = o;
      joined.x1 = r.x1;
      std::uint64_t joinedBits;
      std::memcpy(&joinedBits, &joined, sizeof joinedBits);
      open = join ? joinedBits : (keep ? bits : open);
      haveOpen |= keep;
    }
    if (haveOpen) std::memcpy(dst + n++, &open, sizeof open);
  }
  out.rowStart[static_cast<std::size_t>(seg.height)] = n;
  out.runs.resize(n);
}

}  // namespace ctab
