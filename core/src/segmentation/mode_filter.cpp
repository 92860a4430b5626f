// The mode-filter baseline (Palma-Amestoy et al.), with the ambiguous pipeline's
// semantics for everything but the resolution.
#include <algorithm>
#include <cstring>

#include "row_kernels.h"
#include "segmenter_internal.h"

namespace ctab {

using detail::kClassBytes;

// Each ambiguous pixel takes the member class most frequent among the unambiguous
// pixels of its 3x3 neighbourhood (lowest bit on a tie), else none; raw pixels only,
// in one round. Only rows with ambiguous runs change: they are filtered in a row
// buffer and encoded again, the others keep their raw runs.
void Segmenter::applyModeFilter(Segmentation& seg) {
  const int w = seg.width, h = seg.height;
  const ClassBits* raw = seg.rawClasses.pixels.data();
  const RunList& rr = seg.rawRuns;
  RunList& out = seg.runs;
  out.runs.resize(static_cast<std::size_t>(w) * h);  // filtering may split runs
  out.rowStart.resize(static_cast<std::size_t>(h) + 1);
  detail::growTo(filterRow_, static_cast<std::size_t>(w));
  ClassBits* row = filterRow_.data();
  const detail::RowKernels& kernels = detail::kernelsFor(options_.kernels);
  const std::uint32_t* ambiguousStart = ambiguousRowStart_.data();
  std::uint32_t n = 0;
  for (int y = 0; y < h; ++y) {
    out.rowStart[static_cast<std::size_t>(y)] = n;
    const std::uint32_t begin = rr.rowStart[static_cast<std::size_t>(y)];
    const std::uint32_t end = rr.rowStart[static_cast<std::size_t>(y) + 1];
    if (ambiguousStart[y + 1] == ambiguousStart[y]) {
      std::memcpy(out.runs.data() + n, rr.runs.data() + begin, (end - begin) * sizeof(Run));
      n += end - begin;
      continue;
    }
    std::memcpy(row, raw + static_cast<std::size_t>(y) * w, static_cast<std::size_t>(w));
    const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
    for (std::uint32_t k = ambiguousStart[y]; k < ambiguousStart[y + 1]; ++k) {
      const Run& r = rr.runs[ambiguousRuns_[k]];
      const ClassBits cls = r.cls;
      // A neighbour's count, in the 8-bit lane of its class (at most 8 a pixel):
      // register adds, no branch (whether a neighbour counts is a coin flip in
      // speckle) and no read-modify-write of memory.
      auto lane = [cls](ClassBits q) -> std::uint64_t {
        const std::uint64_t counts = kClassBytes.single[q] & ((q & cls) != 0);
        return counts << (8 * kClassBytes.singleBit[q]);
      };
      for (int x = r.x0; x < r.x1; ++x) {
        std::uint64_t counts = 0;
        if (x > 0 && x + 1 < w && y > 0 && y + 1 < h) {  // inside: all nine, unrolled
          for (int dy = -1; dy <= 1; ++dy) {
            const ClassBits* line = raw + static_cast<std::size_t>(y + dy) * w + x;
            counts += lane(line[-1]) + lane(line[0]) + lane(line[1]);
          }
        } else {
          const int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1);
          for (int yy = y0; yy <= y1; ++yy) {
            const ClassBits* line = raw + static_cast<std::size_t>(yy) * w;
            for (int xx = x0; xx <= x1; ++xx)
              counts += lane(line[xx]);
          }
        }
        // The most frequent member, the lowest bit on a tie: the first member, then
        // each other one if it has more (selects).
        unsigned bits = cls;
        int best = __builtin_ctz(bits);
        for (bits &= bits - 1; bits != 0; bits &= bits - 1) {
          const int c = __builtin_ctz(bits);
          best = ((counts >> (8 * c)) & 0xff) > ((counts >> (8 * best)) & 0xff) ? c : best;
        }
        row[x] =
            ((counts >> (8 * best)) & 0xff) ? static_cast<ClassBits>(1u << best) : ClassBits{0};
      }
    }
    n += kernels.encodeRuns(row, w, static_cast<std::uint16_t>(y), out.runs.data() + n,
                            encodeScratch_.data());
  }
  out.rowStart[static_cast<std::size_t>(h)] = n;
  out.runs.resize(n);
}

}  // namespace ctab
