#include <algorithm>
#include <cstdlib>
#include <gtest/gtest.h>

#include "ctab/color_table.h"

#include "test_support.h"

namespace ctab {
namespace {

constexpr ClassBits kOrange = 1, kYellow = 2, kRed = 8;

int chebyshev(CellCoord a, CellCoord b) {
  return std::max({std::abs(a.y - b.y), std::abs(a.cb - b.cb), std::abs(a.cr - b.cr)});
}

// Slow, obviously correct paint: every cell of the table, tested against every colour.
ColorTable referencePaint(ColorTable table, const std::vector<Ycbcr>& colours, int radius,
                          PaintOp op, ClassBits classes) {
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    bool covered = false;
    for (const Ycbcr& c : colours)
      covered = covered || chebyshev(cellCoord(i), cellCoord(cellIndex(c.y, c.cb, c.cr))) <= radius;
    if (!covered) continue;
    ClassBits v = table.cell(i);
    if (op == PaintOp::Add) v |= classes;
    if (op == PaintOp::Remove) v &= static_cast<ClassBits>(~classes);
    if (op == PaintOp::SetExclusive) v = classes;
    if (op == PaintOp::Clear) v = 0;
    table.setCell(i, v);
  }
  return table;
}

bool inside(CellCoord c) {
  return c.y >= 0 && c.y < 64 && c.cb >= 0 && c.cb < 64 && c.cr >= 0 && c.cr < 64;
}

// Grow by scattering each class cell onto its neighbours.
ColorTable referenceGrow(const ColorTable& table, ClassBits bit) {
  ColorTable out = table;
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    if (!(table.cell(i) & bit)) continue;
    const CellCoord c = cellCoord(i);
    for (int d = 0; d < 27; ++d) {
      const CellCoord n{c.y + d / 9 - 1, c.cb + (d / 3) % 3 - 1, c.cr + d % 3 - 1};
      if (inside(n)) out.setCell(cellIndex(n), out.cell(n) | bit);
    }
  }
  return out;
}

// Shrink by scattering each non-class cell's "erode" onto its neighbours.
ColorTable referenceShrink(const ColorTable& table, ClassBits bit) {
  ColorTable out = table;
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    if (table.cell(i) & bit) continue;
    const CellCoord c = cellCoord(i);
    for (int d = 0; d < 27; ++d) {
      const CellCoord n{c.y + d / 9 - 1, c.cb + (d / 3) % 3 - 1, c.cr + d % 3 - 1};
      if (inside(n)) out.setCell(cellIndex(n), out.cell(n) & static_cast<ClassBits>(~bit));
    }
  }
  return out;
}

// The change list must be exactly the difference, and must undo and redo.
void expectChangesAreExact(const ColorTable& before, const ColorTable& after,
                           const ChangeList& changes) {
  EXPECT_EQ(changes, diff(before, after));
  ColorTable undone = after;
  undone.revert(changes);
  EXPECT_EQ(undone, before);
  undone.apply(changes);
  EXPECT_EQ(undone, after);
}

TEST(ColorTable, IndexIsYSlowestCrFastestOfTheSixHighBits) {
  EXPECT_EQ(cellIndex(0, 0, 0), 0u);
  EXPECT_EQ(cellIndex(0, 0, 4), 1u);
  EXPECT_EQ(cellIndex(0, 0, 3), 0u);
  EXPECT_EQ(cellIndex(0, 4, 0), 64u);
  EXPECT_EQ(cellIndex(4, 0, 0), 4096u);
  EXPECT_EQ(cellIndex(255, 255, 255), 262143u);
  EXPECT_EQ(cellIndex(128, 64, 200), (32u << 12) | (16u << 6) | 50u);
  ColorTable table;
  table.setCell(cellIndex(100, 50, 200), kOrange);
  EXPECT_EQ(table.classify(101, 49, 203), kOrange);  // same cell
  EXPECT_EQ(table.classify(104, 50, 200), 0);        // next Y cell
}

TEST(ColorTable, PaintRadiusZeroChangesOneCellAndReportsIt) {
  ColorTable table;
  const auto changes = table.paint(Ycbcr{100, 50, 200}, 0, PaintOp::Add, kOrange);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0], (CellChange{cellIndex(100, 50, 200), 0, kOrange}));
  EXPECT_TRUE(table.paint(Ycbcr{100, 50, 200}, 0, PaintOp::Add, kOrange).empty());
}

TEST(ColorTable, PaintCoversACubeCutAtTheTablesFaces) {
  ColorTable table;
  EXPECT_EQ(table.paint(Ycbcr{128, 128, 128}, 1, PaintOp::Add, kOrange).size(), 27u);
  EXPECT_EQ(table.paint(Ycbcr{128, 128, 128}, 2, PaintOp::Add, kYellow).size(), 125u);
  ColorTable corner;
  EXPECT_EQ(corner.paint(Ycbcr{0, 0, 255}, 2, PaintOp::Add, kOrange).size(), 27u);  // 3x3x3
}

TEST(ColorTable, OpsAddRemoveSetExclusiveAndClear) {
  ColorTable table;
  const Ycbcr c{60, 70, 180};
  table.paint(c, 0, PaintOp::Add, kOrange);
  table.paint(c, 0, PaintOp::Add, kRed);
  EXPECT_EQ(table.classify(c.y, c.cb, c.cr), kOrange | kRed);  // ambiguous red|orange
  table.paint(c, 0, PaintOp::Remove, kOrange);
  EXPECT_EQ(table.classify(c.y, c.cb, c.cr), kRed);
  table.paint(c, 0, PaintOp::SetExclusive, kYellow | kOrange);
  EXPECT_EQ(table.classify(c.y, c.cb, c.cr), kYellow | kOrange);
  table.paint(c, 0, PaintOp::Clear, 0);
  EXPECT_EQ(table.classify(c.y, c.cb, c.cr), 0);
}

TEST(ColorTable, StrokesMatchTheSlowReferenceAndUndoExactly) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255), radius(0, 3), opPick(0, 3), bits(0, 127);
  for (int trial = 0; trial < 12; ++trial) {
    ColorTable table = test::randomTable(rng, 7, true, 0.4);
    std::vector<Ycbcr> stroke;
    const int n = 1 + trial % 5;
    for (int k = 0; k < n; ++k) {
      // Neighbouring colours overlap, as the pixels of a real brush stroke do.
      const Ycbcr base{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                       static_cast<std::uint8_t>(byte(rng))};
      stroke.push_back(base);
      stroke.push_back({base.y, static_cast<std::uint8_t>(std::min(255, base.cb + 5)), base.cr});
    }
    const int r = radius(rng);
    const PaintOp op = static_cast<PaintOp>(opPick(rng));
    const ClassBits cls = static_cast<ClassBits>(bits(rng));
    const ColorTable before = table;
    const ColorTable expected = referencePaint(table, stroke, r, op, cls);
    const ChangeList changes = table.paint(stroke, r, op, cls);
    EXPECT_EQ(table, expected) << "trial " << trial;
    expectChangesAreExact(before, table, changes);
    EXPECT_TRUE(std::is_sorted(changes.begin(), changes.end(),
                               [](auto& a, auto& b) { return a.index < b.index; }));
  }
}

TEST(ColorTable, ClearEverywhereRemovesOnlyThatClass) {
  std::mt19937 rng(3);
  ColorTable table = test::randomTable(rng, 4, true, 0.5);
  const ColorTable before = table;
  const ChangeList changes = table.clearEverywhere(kYellow);
  for (std::uint32_t i = 0; i < kTableCells; ++i)
    ASSERT_EQ(table.cell(i), before.cell(i) & ~kYellow) << i;
  expectChangesAreExact(before, table, changes);
  EXPECT_FALSE(changes.empty());
}

TEST(ColorTable, GrowAndShrinkOneCell) {
  ColorTable table;
  table.setCell(cellIndex(CellCoord{10, 10, 10}), kOrange);
  EXPECT_EQ(table.grow(0).size(), 26u);
  EXPECT_EQ(computeStats(table).exact[0], 27u);
  EXPECT_EQ(table.shrink(0).size(), 26u);  // the 3x3x3 cube erodes to its centre
  EXPECT_EQ(table.cell(CellCoord{10, 10, 10}), kOrange);
  EXPECT_EQ(table.shrink(0).size(), 1u);
  EXPECT_EQ(computeStats(table).none, static_cast<std::uint32_t>(kTableCells));

  // At the table's corner it grows to 2x2x2; shrinking erodes the seven cells that
  // face the inside, but the faces of the table do not erode the corner cell.
  ColorTable corner;
  corner.setCell(cellIndex(CellCoord{63, 63, 63}), kOrange);
  EXPECT_EQ(corner.grow(0).size(), 7u);
  EXPECT_EQ(corner.shrink(0).size(), 7u);
  EXPECT_EQ(corner.cell(CellCoord{63, 63, 63}), kOrange);
  // A class that fills the table keeps every cell: only neighbours without it erode.
  ColorTable full(std::vector<ClassBits>(kTableCells, kOrange));
  EXPECT_TRUE(full.shrink(0).empty());
}

TEST(ColorTable, GrowAndShrinkMatchTheReferenceOnRandomTables) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    ColorTable table = test::randomTable(rng, 3, true, 0.15);
    const ColorTable before = table;
    const ChangeList grown = table.grow(trial);
    EXPECT_EQ(table, referenceGrow(before, static_cast<ClassBits>(1u << trial)));
    expectChangesAreExact(before, table, grown);
    const ColorTable beforeShrink = table;
    const ChangeList shrunk = table.shrink(trial);
    EXPECT_EQ(table, referenceShrink(beforeShrink, static_cast<ClassBits>(1u << trial)));
    expectChangesAreExact(beforeShrink, table, shrunk);
  }
}

TEST(ColorTable, StatsCountExactAmbiguousAndNone) {
  ColorTable table;
  table.setCell(1, kOrange);
  table.setCell(2, kOrange);
  table.setCell(3, kOrange | kRed);
  table.setCell(4, kOrange | kRed);
  table.setCell(5, kOrange | kYellow);
  const TableStats s = computeStats(table);
  EXPECT_EQ(s.exact[0], 2u);
  EXPECT_EQ(s.inAmbiguous[0], 3u);
  EXPECT_EQ(s.inAmbiguous[3], 2u);
  EXPECT_EQ(s.ambiguous, 3u);
  EXPECT_EQ(s.none, static_cast<std::uint32_t>(kTableCells - 5));
  ASSERT_EQ(s.ambiguousSets.size(), 2u);
  EXPECT_EQ(s.ambiguousSets[0], (std::pair<ClassBits, std::uint32_t>{kOrange | kRed, 2}));
}

TEST(ColorTable, RevisionGrowsWithEveryChangeOnly) {
  ColorTable table;
  const auto r0 = table.revision();
  table.paint(Ycbcr{1, 2, 3}, 0, PaintOp::Add, kOrange);
  const auto r1 = table.revision();
  EXPECT_GT(r1, r0);
  table.paint(Ycbcr{1, 2, 3}, 0, PaintOp::Add, kOrange);  // no change
  EXPECT_EQ(table.revision(), r1);
  ColorTable copy = table;
  EXPECT_EQ(copy.revision(), table.revision());
  copy.paint(Ycbcr{9, 9, 9}, 0, PaintOp::Add, kOrange);
  table.paint(Ycbcr{200, 9, 9}, 0, PaintOp::Add, kOrange);
  EXPECT_NE(copy.revision(), table.revision());  // both changed, differently
  EXPECT_NE(ColorTable().revision(), ColorTable().revision());
}

}  // namespace
}  // namespace ctab
