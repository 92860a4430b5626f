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
#include "unaligned_loads.h"

namespace ctab {

using detail::growTo;
using detail::kClassBytes;
using detail::load32;

namespace {

// A vote of pixel q for a region of class `cls`: one edge when q is exactly one
// member class, masked to nothing otherwise (a select, not a branch: in speckle
// whether a neighbour counts is a coin flip).
inline void countVote(std::uint32_t* count, ClassBits q, ClassBits cls, std::uint32_t edges) {
  const std::uint32_t counts = kClassBytes.single[q] & ((q & cls) != 0);
  count[kClassBytes.singleBit[q]] += edges & (0u - counts);
}

// Bytes 0..length-1 of a four-byte window.
constexpr std::uint64_t kWindowMask[5] = {0, 0xff, 0xffff, 0xffffff, 0xffffffff};

// Bit 7 of each byte of `word` that equals `value` (exact: no carry crosses bytes).
inline std::uint64_t equalBytes(std::uint64_t word, ClassBits value) {
  constexpr std::uint64_t kLow7 = 0x7f7f7f7f7f7f7f7full, kHigh = 0x8080808080808080ull;
  const std::uint64_t x = word ^ (0x0101010101010101ull * value);
  return ~(((x & kLow7) + kLow7) | x) & kHigh;
}

// How many bytes equalBytes marked: their flags gathered into the top byte by one
// multiply (a popcount without the instruction, which baseline x86-64 lacks).
inline std::uint32_t countBytes(std::uint64_t flags) {
  return static_cast<std::uint32_t>(((flags >> 7) * 0x0101010101010101ull) >> 56);
}

}  // namespace

// Passes 2 and 3 together, over the ambiguous runs only. Each run's votes are read
// off the raw class image, pixel by pixel along the run above, below and at both
// ends: no walk over neighbouring runs, whose lengths in speckle make every loop exit
// a coin flip. Labels of the row above are kept per pixel, so that an equal ambiguous
// pixel above names the region a run belongs to. Runs of up to four pixels (speckle)
// take one fixed, masked window and join the region of their first equal pixel above
// or start one; longer runs start one and unite with those above.
void Segmenter::groupAndVote(const Segmentation& seg) {
  const int w = seg.width, h = seg.height;
  const std::uint32_t* ambiguousStart = ambiguousRowStart_.data();
  const std::size_t ambiguousRuns = ambiguousStart[h];
  regionCount_ = 0;
  regionsUnited_ = false;
  if (ambiguousRuns == 0) return;
  const Run* runs = seg.rawRuns.runs.data();
  const ClassBits* raw = seg.rawClasses.pixels.data();
  // Labels 1..ambiguousRuns at most (0 is never given), and the slot the last run
  // sets up unkept.
  const std::size_t slots = ambiguousRuns + 2;
  growTo(regionParent_, slots);
  growTo(regionClass_, slots);
  growTo(votes_, slots * kMaxClasses);
  const std::size_t labelStride = static_cast<std::size_t>(w);
  growTo(pixelLabels_, 2 * labelStride);
  growTo(ambiguousLabel_, ambiguousRuns + 1);  // one more, read by the merge unselected
  std::uint32_t* ambiguousLabel = ambiguousLabel_.data();
  ambiguousLabel[ambiguousRuns] = 0;
  std::uint32_t next = 1;
  std::uint32_t* parent = regionParent_.data();
  ClassBits* regionClass = regionClass_.data();
  std::uint32_t* votes = votes_.data();
  bool united = false;
  for (int y = 0; y < h; ++y) {
    if (ambiguousStart[y + 1] == ambiguousStart[y]) continue;
    const ClassBits* here = raw + static_cast<std::size_t>(y) * w;
    const ClassBits* above = y > 0 ? here - w : nullptr;
    // The first row reads itself as "above" with every vote and match masked off.
    const ClassBits* aboveRow = above ? above : here;
    const std::uint64_t hasAbove = above != nullptr;
    const ClassBits* below = y + 1 < h ? here + w : nullptr;
    // Row y's labels, and row y - 1's: read only where the pixel above is ambiguous of
    // the run's class, so only where row y - 1 wrote them.
    std::uint32_t* labelsHere = pixelLabels_.data() + (y & 1) * labelStride;
    const std::uint32_t* labelsAbove = pixelLabels_.data() + ((y + 1) & 1) * labelStride;
    for (std::uint32_t k = ambiguousStart[y]; k < ambiguousStart[y + 1]; ++k) {
      const Run r = runs[ambiguousRuns_[k]];
      const ClassBits cls = r.cls;
      // The next label's slot, set up for every run and kept only when the run starts
      // a region of its own.
      parent[next] = next;
      regionClass[next] = cls;
      std::fill_n(votes + static_cast<std::size_t>(next) * kMaxClasses, kMaxClasses, 0u);
      std::uint32_t own;
      const int length = r.x1 - r.x0;
      if (length <= 4 && r.x0 + 4 <= w) {
        // A window of four pixels above and below (inside the row: a run in the row's
        // last three pixels goes the long way), bytes past the run masked off:
        // a class's votes are the window's bytes equal to it (masked bytes are 0, never
        // a class), counted eight at a time in one word.
        const std::uint64_t inside = kWindowMask[length];
        const std::uint64_t aboveBytes = load32(aboveRow + r.x0) & (inside & (0u - hasAbove));
        const std::uint64_t belowBytes = below ? load32(below + r.x0) & inside : 0;
        const std::uint64_t window = aboveBytes | belowBytes << 32;
        const ClassBits left = r.x0 > 0 ? here[r.x0 - 1] : ClassBits{0};
        const ClassBits right = r.x1 < w ? here[r.x1] : ClassBits{0};
        // The first equal pixel above names the region the run joins (a select), or
        // it starts one; a second region above is a union, rare in speckle.
        // With masks: GCC made branches of both selects, coin flips in speckle. With
        // no equal pixel, `first` is the window's last (a label read and masked off).
        const std::uint64_t equalAbove = equalBytes(aboveBytes, cls);
        const auto first = static_cast<std::uint32_t>(__builtin_ctzll(equalAbove | 1ull << 31) / 8);
        const std::uint32_t joined =
            labelsAbove[r.x0 + first] & (0u - static_cast<std::uint32_t>(equalAbove != 0));
        const std::uint32_t startsOwn = joined == 0;
        own = joined | (next & (0u - startsOwn));
        next += startsOwn;
        bool other = false;
        for (int i = 1; i < 4; ++i)
          other |= ((equalAbove >> (8 * i + 7)) & 1) & (labelsAbove[r.x0 + i] != own);
        if (other) {
          for (int i = 1; i < 4; ++i)
            if (((equalAbove >> (8 * i + 7)) & 1) && labelsAbove[r.x0 + i] != own)
              detail::unite(parent, own, labelsAbove[r.x0 + i]);
          united = true;
        }
        // All four written: a pixel past the run is another run's, whose label is
        // written when that run comes (if ambiguous) or never read (if not).
        for (int i = 0; i < 4; ++i)
          labelsHere[r.x0 + i] = own;
        // Only member classes can win a vote; the other slots are never read.
        std::uint32_t* ownVotes = votes + static_cast<std::size_t>(own) * kMaxClasses;
        for (unsigned bits = cls; bits != 0; bits &= bits - 1) {
          const unsigned c = static_cast<unsigned>(__builtin_ctz(bits));
          const auto member = static_cast<ClassBits>(1u << c);
          ownVotes[c] +=
              countBytes(equalBytes(window, member)) + (left == member) + (right == member);
        }
      } else {
        own = next++;
        std::uint32_t last = 0;  // the label above last united with
        std::uint32_t count[kMaxClasses] = {};
        if (r.x0 > 0) countVote(count, here[r.x0 - 1], cls, 1);
        if (r.x1 < w) countVote(count, here[r.x1], cls, 1);
        for (int x = r.x0; x < r.x1; ++x) {
          if (above) countVote(count, above[x], cls, 1);
          if (below) countVote(count, below[x], cls, 1);
          labelsHere[x] = own;
          if (above && above[x] == cls && labelsAbove[x] != last) {
            last = labelsAbove[x];
            detail::unite(parent, own, last);
            united = true;
          }
        }
        std::copy_n(count, kMaxClasses, votes + static_cast<std::size_t>(own) * kMaxClasses);
      }
      ambiguousLabel[k] = own;
    }
  }
  regionCount_ = next;  // labels 1 to next - 1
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
    // The row's ambiguous runs come in order; one past the last reads a label
    // that is selected away.
    std::uint32_t k = ambiguousRowStart_[static_cast<std::size_t>(y)];
    const std::uint32_t* ambiguousLabel = ambiguousLabel_.data();
    // A run as a word: x0 in bits 0-15, x1 in 16-31, y in 32-47, the class in 48-55.
    constexpr std::uint64_t kX1 = 0xffffull << 16, kClass = 0xffull << 48;
    for (std::uint32_t i = begin; i < end; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, src + i, sizeof bits);
      const auto raw = static_cast<ClassBits>(bits >> 48);
      const std::uint32_t ambiguous = kClassBytes.ambiguous[raw];
      const ClassBits resolvedClass = resolved[ambiguousLabel[k]];
      k += ambiguous;
      const ClassBits cls = ambiguous ? resolvedClass : raw;
      bits = (bits & ~kClass) | (static_cast<std::uint64_t>(cls) << 48);
      const bool keep = cls != 0;
      const bool join = haveOpen & keep & ((open & kClass) == (bits & kClass)) &
                        (((open >> 16) & 0xffff) == (bits & 0xffff));
      std::memcpy(dst + n, &open, sizeof open);
      n += haveOpen & keep & !join;
      // With masks: GCC made a branch of the join select, mispredicted in speckle.
      const std::uint64_t joinMask = 0 - static_cast<std::uint64_t>(join);
      const std::uint64_t keepMask = 0 - static_cast<std::uint64_t>(keep);
      const std::uint64_t extended = (open & ~kX1) | (bits & kX1);
      const std::uint64_t replaced = (bits & keepMask) | (open & ~keepMask);
      open = (extended & joinMask) | (replaced & ~joinMask);
      haveOpen |= keep;
    }
    if (haveOpen) std::memcpy(dst + n++, &open, sizeof open);
  }
  out.rowStart[static_cast<std::size_t>(seg.height)] = n;
  out.runs.resize(n);
}

}  // namespace ctab
