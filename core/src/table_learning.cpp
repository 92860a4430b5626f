#include "ctab/table_learning.h"

namespace ctab {

Status validate(const LearnOptions& o) {
  if (o.minCount < 1) return Error{"--min-count must be 1 or more"};
  if (!(o.significantShare > 0 && o.significantShare <= 1))
    return Error{"--significant must be in (0, 1]"};
  if (!(o.dominantShare >= o.significantShare && o.dominantShare <= 1))
    return Error{"--dominant must be in [significant, 1]"};
  if (o.fill < 0 || o.fill > 16) return Error{"--fill must be 0..16"};
  return {};
}

ColourStatistics::ColourStatistics() : counts_(kTableCells) {}

Status ColourStatistics::add(const ImageView& image, const ClassImage& truth) {
  if (Status valid = validate(image); !valid) return valid;
  if (truth.width != image.width || truth.height != image.height)
    return Error{"truth is " + std::to_string(truth.width) + "x" + std::to_string(truth.height) +
                 " but the image is " + std::to_string(image.width) + "x" +
                 std::to_string(image.height)};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const ClassBits label = truth.at(x, y);
      if (isAmbiguous(label)) continue;
      int index = kMaxClasses;  // none
      for (int c = 0; c < kMaxClasses; ++c)
        if (label == (1u << c)) index = c;
      std::uint8_t p[3];
      pixelAt(image, x, y, p);
      ++counts_[cellIndex(p[0], p[1], p[2])][static_cast<std::size_t>(index)];
      ++pixels_;
    }
  return {};
}

ColorTable ColourStatistics::learn(const LearnOptions& options) const {
  std::vector<ClassBits> cells(kTableCells, 0);
  std::vector<bool> seen(kTableCells, false);
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    const auto& n = counts_[i];
    std::uint64_t total = 0;
    for (std::uint32_t v : n)
      total += v;
    seen[i] = total > 0;
    if (total < static_cast<std::uint64_t>(options.minCount)) continue;
    const double none = static_cast<double>(n[kMaxClasses]) / total;
    if (none >= options.dominantShare) continue;  // mostly unlabelled: stays none
    int top = 0;
    ClassBits significant = 0;
    for (int c = 0; c < kMaxClasses; ++c) {
      if (n[static_cast<std::size_t>(c)] > n[static_cast<std::size_t>(top)]) top = c;
      if (static_cast<double>(n[static_cast<std::size_t>(c)]) / total >= options.significantShare)
        significant = static_cast<ClassBits>(significant | (1u << c));
    }
    if (static_cast<double>(n[static_cast<std::size_t>(top)]) / total >= options.dominantShare)
      cells[i] = static_cast<ClassBits>(1u << top);
    else
      cells[i] = significant;  // one class, an ambiguous set, or none
  }
  // Fill unseen cells from their neighbours, one ring of cells per round.
  for (int round = 0; round < options.fill; ++round) {
    std::vector<ClassBits> next = cells;
    for (std::uint32_t i = 0; i < kTableCells; ++i) {
      if (seen[i] || cells[i]) continue;
      const CellCoord c = cellCoord(i);
      int votes[256] = {};
      int best = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int db = -1; db <= 1; ++db)
          for (int dr = -1; dr <= 1; ++dr) {
            const CellCoord n{c.y + dy, c.cb + db, c.cr + dr};
            if (n.y < 0 || n.y >= kTableSide || n.cb < 0 || n.cb >= kTableSide || n.cr < 0 ||
                n.cr >= kTableSide)
              continue;
            const ClassBits v = cells[cellIndex(n)];
            if (v && (++votes[v] > votes[best] || (votes[v] == votes[best] && v < best))) best = v;
          }
      next[i] = static_cast<ClassBits>(best);
    }
    for (std::uint32_t i = 0; i < kTableCells; ++i)
      if (next[i] && !cells[i]) seen[i] = true;
    cells.swap(next);
  }
  return ColorTable(std::move(cells));
}

}  // namespace ctab
