// What the segmenter's passes (one file each) share: the union-find, class-byte
// look-up tables, small vector helpers and the stage clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstring>
#include <vector>

#include "ctab/segmentation.h"

namespace ctab::detail {

using Clock = std::chrono::steady_clock;

// Milliseconds since t, and t moved to now: one call per finished stage.
inline double lap(Clock::time_point& t) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

// Per class byte: whether it is ambiguous, whether it is a single class and which.
// Looked up instead of branched on: in speckle the branches are coin flips.
struct ClassByteTables {
  std::uint8_t ambiguous[256];
  std::uint8_t single[256];     // 1 when exactly one bit is set
  std::uint8_t singleBit[256];  // that bit (0 otherwise: only read together with single)
  constexpr ClassByteTables() : ambiguous(), single(), singleBit() {
    for (int v = 0; v < 256; ++v) {
      int bits = 0;
      for (int b = 0; b < 8; ++b)
        bits += (v >> b) & 1;
      ambiguous[v] = bits >= 2;
      single[v] = bits == 1;
    }
    for (int i = 0; i < 8; ++i)
      singleBit[1 << i] = static_cast<std::uint8_t>(i);
  }
};
inline constexpr ClassByteTables kClassBytes;

inline std::uint32_t findRoot(std::uint32_t* parent, std::uint32_t x) {
  std::uint32_t root = x;
  while (parent[root] != root)
    root = parent[root];
  while (parent[x] != root) {  // path compression
    const std::uint32_t next = parent[x];
    parent[x] = root;
    x = next;
  }
  return root;
}

// The smaller index becomes the root, so a region's root is its first run's label.
inline void unite(std::uint32_t* parent, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t ra = findRoot(parent, a), rb = findRoot(parent, b);
  if (ra < rb)
    parent[rb] = ra;
  else if (rb < ra)
    parent[ra] = rb;
}

template <typename T, typename A>
void growTo(std::vector<T, A>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

// A plain memcpy: vector assignment constructs elements one by one through the
// uninitialising allocator.
inline void copyRuns(const RunList& from, RunList& to) {
  to.runs.resize(from.runs.size());
  if (!from.runs.empty())
    std::memcpy(to.runs.data(), from.runs.data(), from.runs.size() * sizeof(Run));
  to.rowStart.assign(from.rowStart.begin(), from.rowStart.end());
}

}  // namespace ctab::detail
