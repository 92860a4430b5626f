#include "ctab/color_table.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace ctab {
namespace {

ClassBits applyOp(ClassBits cell, PaintOp op, ClassBits classes) {
  switch (op) {
    case PaintOp::Add:
      return static_cast<ClassBits>(cell | classes);
    case PaintOp::Remove:
      return static_cast<ClassBits>(cell & ~classes);
    case PaintOp::SetExclusive:
      return classes;
    case PaintOp::Clear:
      return 0;
  }
  return cell;
}

// Revisions come from one counter for all tables, so that two tables with the same
// revision hold the same cells (one is a copy of the other, unchanged since).
std::uint64_t freshRevision() {
  static std::atomic<std::uint64_t> counter{1};
  return counter.fetch_add(1, std::memory_order_relaxed);
}

int clampCell(int v) {
  return std::clamp(v, 0, kTableSide - 1);
}

// Calls f(index) for every cell of the cube around the centre, cut at the faces.
template <typename F>
void forEachCellInCube(CellCoord centre, int radius, F&& f) {
  const int y0 = clampCell(centre.y - radius), y1 = clampCell(centre.y + radius);
  const int b0 = clampCell(centre.cb - radius), b1 = clampCell(centre.cb + radius);
  const int r0 = clampCell(centre.cr - radius), r1 = clampCell(centre.cr + radius);
  for (int y = y0; y <= y1; ++y)
    for (int cb = b0; cb <= b1; ++cb)
      for (int cr = r0; cr <= r1; ++cr)
        f(cellIndex(CellCoord{y, cb, cr}));
}

// For each cell, whether any of its 26 neighbours (or itself) satisfies pred;
// cells outside the table are treated as `outside`.
template <typename Pred>
std::vector<bool> anyNeighbour(const ColorTable& table, Pred&& pred, bool outside) {
  std::vector<bool> result(kTableCells, false);
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    const CellCoord c = cellCoord(i);
    bool found = false;
    for (int dy = -1; dy <= 1 && !found; ++dy)
      for (int db = -1; db <= 1 && !found; ++db)
        for (int dr = -1; dr <= 1 && !found; ++dr) {
          const CellCoord n{c.y + dy, c.cb + db, c.cr + dr};
          const bool inside = n.y >= 0 && n.y < kTableSide && n.cb >= 0 && n.cb < kTableSide &&
                              n.cr >= 0 && n.cr < kTableSide;
          found = inside ? pred(table.cell(n)) : outside;
        }
    result[i] = found;
  }
  return result;
}

}  // namespace

ColorTable::ColorTable() : cells_(kTableCells, 0), revision_(freshRevision()) {}

ColorTable::ColorTable(std::vector<ClassBits> cells)
    : cells_(std::move(cells)), revision_(freshRevision()) {
  if (cells_.size() != static_cast<std::size_t>(kTableCells))
    throw std::invalid_argument("ColorTable needs exactly 262144 cells");
}

ChangeList ColorTable::setCell(std::uint32_t index, ClassBits value) {
  ChangeList changes;
  if (cells_[index] != value) {
    changes.push_back({index, cells_[index], value});
    cells_[index] = value;
    revision_ = freshRevision();
  }
  return changes;
}

ChangeList ColorTable::paint(Ycbcr colour, int radius, PaintOp op, ClassBits classes) {
  return paint(std::vector<Ycbcr>{colour}, radius, op, classes);
}

ChangeList ColorTable::paint(const std::vector<Ycbcr>& colours, int radius, PaintOp op,
                             ClassBits classes) {
  radius = std::clamp(radius, 0, kTableSide);
  std::vector<std::uint32_t> cells;
  for (const Ycbcr& colour : colours) {
    const CellCoord centre = cellCoord(cellIndex(colour.y, colour.cb, colour.cr));
    forEachCellInCube(centre, radius, [&](std::uint32_t index) { cells.push_back(index); });
  }
  return paintCells(cells, op, classes);
}

ChangeList ColorTable::paintCells(const std::vector<std::uint32_t>& cells, PaintOp op,
                                  ClassBits classes) {
  ChangeList changes;
  for (const std::uint32_t index : cells) {
    if (index >= static_cast<std::uint32_t>(kTableCells)) continue;
    const ClassBits before = cells_[index];
    const ClassBits after = applyOp(before, op, classes);
    if (after != before) {  // ops are idempotent: a repeated cell changes once
      cells_[index] = after;
      changes.push_back({index, before, after});
    }
  }
  std::sort(changes.begin(), changes.end(),
            [](const CellChange& a, const CellChange& b) { return a.index < b.index; });
  if (!changes.empty()) revision_ = freshRevision();
  return changes;
}

ChangeList ColorTable::clearEverywhere(ClassBits classes) {
  ChangeList changes;
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    const ClassBits after = static_cast<ClassBits>(cells_[i] & ~classes);
    if (after != cells_[i]) {
      changes.push_back({i, cells_[i], after});
      cells_[i] = after;
    }
  }
  if (!changes.empty()) revision_ = freshRevision();
  return changes;
}

ChangeList ColorTable::grow(int classIndex) {
  const ClassBits bit = static_cast<ClassBits>(1u << classIndex);
  const auto near = anyNeighbour(
      *this, [bit](ClassBits v) { return (v & bit) != 0; }, false);
  ChangeList changes;
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    if (near[i] && !(cells_[i] & bit)) {
      const ClassBits after = static_cast<ClassBits>(cells_[i] | bit);
      changes.push_back({i, cells_[i], after});
      cells_[i] = after;
    }
  }
  if (!changes.empty()) revision_ = freshRevision();
  return changes;
}

ChangeList ColorTable::shrink(int classIndex) {
  const ClassBits bit = static_cast<ClassBits>(1u << classIndex);
  const auto nearOther = anyNeighbour(
      *this, [bit](ClassBits v) { return (v & bit) == 0; }, false);
  ChangeList changes;
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    if (nearOther[i] && (cells_[i] & bit)) {
      const ClassBits after = static_cast<ClassBits>(cells_[i] & ~bit);
      changes.push_back({i, cells_[i], after});
      cells_[i] = after;
    }
  }
  if (!changes.empty()) revision_ = freshRevision();
  return changes;
}

void ColorTable::apply(const ChangeList& changes) {
  for (const CellChange& c : changes)
    cells_[c.index] = c.after;
  if (!changes.empty()) revision_ = freshRevision();
}

void ColorTable::revert(const ChangeList& changes) {
  for (auto it = changes.rbegin(); it != changes.rend(); ++it)
    cells_[it->index] = it->before;
  if (!changes.empty()) revision_ = freshRevision();
}

TableStats computeStats(const ColorTable& table) {
  TableStats stats;
  std::uint32_t perSet[256] = {};
  for (std::uint32_t i = 0; i < kTableCells; ++i)
    ++perSet[table.cell(i)];
  for (int v = 0; v < 256; ++v) {
    const std::uint32_t n = perSet[v];
    if (n == 0) continue;
    const ClassBits bits = static_cast<ClassBits>(v);
    if (bits == 0) {
      stats.none = n;
    } else if (!isAmbiguous(bits)) {
      for (int c = 0; c < kMaxClasses; ++c)
        if (bits == (1u << c)) stats.exact[c] = n;
    } else {
      stats.ambiguous += n;
      stats.ambiguousSets.emplace_back(bits, n);
      for (int c = 0; c < kMaxClasses; ++c)
        if (bits & (1u << c)) stats.inAmbiguous[c] += n;
    }
  }
  std::stable_sort(stats.ambiguousSets.begin(), stats.ambiguousSets.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return stats;
}

ChangeList diff(const ColorTable& a, const ColorTable& b) {
  ChangeList changes;
  for (std::uint32_t i = 0; i < kTableCells; ++i)
    if (a.cell(i) != b.cell(i)) changes.push_back({i, a.cell(i), b.cell(i)});
  return changes;
}

}  // namespace ctab
