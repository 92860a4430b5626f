#include "ctab/table_comparison.h"

#include <array>
#include <cstdio>

namespace ctab {

TableComparison compareTables(const ColorTable& a, const ColorTable& b) {
  TableComparison c;
  c.changes = diff(a, b);
  for (const CellChange& change : c.changes)
    for (int k = 0; k < kMaxClasses; ++k) {
      const bool before = change.before & (1u << k), after = change.after & (1u << k);
      c.gained[std::size_t(k)] += after && !before;
      c.lost[std::size_t(k)] += before && !after;
    }
  return c;
}

std::string describeComparison(const TableComparison& c, const ClassSet& names) {
  char line[160];
  std::snprintf(line, sizeof line, "%zu of %d cells differ\n", c.changes.size(), kTableCells);
  std::string text = line;
  for (int k = 0; k < names.size(); ++k) {
    const auto i = std::size_t(k);
    if (!c.gained[i] && !c.lost[i]) continue;
    std::snprintf(line, sizeof line, "  %-12s +%u -%u cells\n", names.at(k).name.c_str(),
                  c.gained[i], c.lost[i]);
    text += line;
  }
  return text;
}

bool NamedComparison::sameNames() const {
  for (const Class& c : classes)
    if (!c.inA || !c.inB) return false;
  return true;
}

NamedComparison compareTablesByName(const TableDocument& a, const TableDocument& b) {
  NamedComparison out;
  // Each class of either table gets a place in the union (at most 16); every cell value
  // of each table becomes the mask of the places of its classes' names.
  std::array<int, kMaxClasses> placeOfA{}, placeOfB{};
  for (int k = 0; k < a.classes.size(); ++k) {
    placeOfA[std::size_t(k)] = int(out.classes.size());
    out.classes.push_back({a.classes.at(k).name, true, false});
  }
  for (int k = 0; k < b.classes.size(); ++k) {
    const auto same = a.classes.indexOf(b.classes.at(k).name);
    if (same) {
      placeOfB[std::size_t(k)] = placeOfA[std::size_t(*same)];
      out.classes[std::size_t(placeOfB[std::size_t(k)])].inB = true;
    } else {
      placeOfB[std::size_t(k)] = int(out.classes.size());
      out.classes.push_back({b.classes.at(k).name, false, true});
    }
  }
  const auto masks = [](const ClassSet& classes, const std::array<int, kMaxClasses>& place) {
    std::array<std::uint32_t, 256> m{};
    for (int v = 0; v < 256; ++v)
      for (int k = 0; k < classes.size(); ++k)
        if (v & (1 << k)) m[std::size_t(v)] |= 1u << place[std::size_t(k)];
    return m;
  };
  const auto maskA = masks(a.classes, placeOfA), maskB = masks(b.classes, placeOfB);
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const std::uint32_t ma = maskA[a.table.cell(i)], mb = maskB[b.table.cell(i)];
    if (ma == mb) continue;
    ++out.changedCells;
    for (std::size_t j = 0; j < out.classes.size(); ++j) {
      out.classes[j].gained += (mb >> j & 1) && !(ma >> j & 1);
      out.classes[j].lost += (ma >> j & 1) && !(mb >> j & 1);
    }
  }
  return out;
}

std::string describeNamedComparison(const NamedComparison& c) {
  char line[200];
  std::snprintf(line, sizeof line, "%u of %d cells differ (classes compared by name)\n",
                c.changedCells, kTableCells);
  std::string text = line;
  std::string onlyA, onlyB;
  for (const NamedComparison::Class& k : c.classes) {
    if (!k.inB) onlyA += (onlyA.empty() ? "" : ", ") + k.name;
    if (!k.inA) onlyB += (onlyB.empty() ? "" : ", ") + k.name;
  }
  if (!onlyA.empty()) text += "only in A: " + onlyA + "\n";
  if (!onlyB.empty()) text += "only in B: " + onlyB + "\n";
  for (const NamedComparison::Class& k : c.classes) {
    if (!k.gained && !k.lost) continue;
    std::snprintf(line, sizeof line, "  %-12s +%u -%u cells\n", k.name.c_str(), k.gained, k.lost);
    text += line;
  }
  return text;
}

ClassImage differingPixels(const ImageView& frame, const ColorTable& a, const ColorTable& b) {
  ClassImage mask(frame.width, frame.height);
  std::uint8_t p[3];
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      pixelAt(frame, x, y, p);
      mask.at(x, y) = a.classify(p[0], p[1], p[2]) != b.classify(p[0], p[1], p[2]);
    }
  return mask;
}

}  // namespace ctab
