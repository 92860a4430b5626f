// What importing and exporting the other teams' tables share: class names matched
// as their users write them, a format's class as they know it, the vote that picks
// one value for a grid cell, a cell value's classes and how grid cells and ours
// cover each other.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ctab/formats/foreign_table.h"

namespace ctab::foreign_detail {

inline bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& n) { return sameClassName(n, name); });
}

// Whether a format's class is meant by `theirs`: its own name or its first of ours.
inline bool namesForeignClass(const ForeignClass& c, const std::string& theirs) {
  return sameClassName(c.name, theirs) || sameClassName(c.ours.front(), theirs);
}

inline std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The most frequent of n values; ties go to the first of them. `skipEmpty` counts
// only values other than `empty` (unless all are empty).
template <typename T>
T mostFrequent(const T* v, int n, bool skipEmpty, T empty) {
  T best = v[0];
  int bestCount = 0;
  for (int i = 0; i < n; ++i) {
    if (skipEmpty && v[i] == empty) continue;
    int count = 0;
    for (int j = 0; j < n; ++j)
      count += v[j] == v[i];
    if (count > bestCount) {
      best = v[i];
      bestCount = count;
    }
  }
  return bestCount == 0 ? empty : best;
}

// A format's class as its users know it: the name, and the value that stands for it in
// one-value-per-cell formats ("blue (6)"), since the same name means other colours in
// other teams' enums.
inline std::string foreignClassLabel(const ForeignSpec& spec, int index) {
  std::string label = spec.classes[std::size_t(index)].name;
  if (!spec.bitmask)
    for (const ForeignValue& fv : spec.values)
      if (fv.classes.size() == 1 && fv.classes[0] == index)
        label += " (" + std::to_string(fv.value) + ")";
  return label;
}

// A cell value decoded to the set of the format's classes (bit i: class i).
using ForeignMask = std::uint32_t;

// Per byte value: its classes, or nullopt when the format gives the value no meaning.
inline std::array<std::optional<ForeignMask>, 256> valueMasks(const ForeignSpec& spec) {
  std::array<std::optional<ForeignMask>, 256> masks{};
  if (spec.bitmask) {
    std::uint32_t known = spec.ignoredBits;
    for (std::uint8_t b : spec.bits)
      known |= b;
    for (int v = 0; v < 256; ++v) {
      if (v & ~known) continue;
      ForeignMask m = 0;
      for (std::size_t i = 0; i < spec.bits.size(); ++i)
        if (v & spec.bits[i]) m |= 1u << i;
      masks[static_cast<std::size_t>(v)] = m;
    }
    return masks;
  }
  masks[spec.empty] = 0;
  for (const ForeignValue& fv : spec.values) {
    ForeignMask m = 0;
    for (int c : fv.classes)
      m |= 1u << c;
    masks[fv.value] = m;
  }
  return masks;
}

// The grid cells that one axis coordinate of ours covers (finer grids) or lies in.
struct AxisSpan {
  int first, count;
};
inline AxisSpan spanOf(int ours, int bits) {
  if (bits >= kTableBitsPerChannel)
    return {ours << (bits - kTableBitsPerChannel), 1 << (bits - kTableBitsPerChannel)};
  return {ours >> (kTableBitsPerChannel - bits), 1};
}

}  // namespace ctab::foreign_detail
