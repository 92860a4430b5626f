#include "ctab/table_comparison.h"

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
