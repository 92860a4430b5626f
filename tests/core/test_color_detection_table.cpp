#include <gtest/gtest.h>

#include "ctab/color_detection_table.h"

#include "test_support.h"

namespace ctab {
namespace {

constexpr int kOrange = 0, kYellow = 1;

TEST(ColorDetectionTable, FromColorsIsTheBoundingBoxPerLevel) {
  const auto cdt = ColorDetectionTable::fromColors(
      ClassSet::defaults(), kOrange,
      {{100, 60, 170}, {103, 80, 160}, {101, 70, 200}, {200, 10, 10}});
  ASSERT_TRUE(cdt.rect(kOrange, 12));  // Y 100..103 is level 12
  EXPECT_EQ(*cdt.rect(kOrange, 12), (CdtRect{60, 80, 160, 200}));
  EXPECT_EQ(*cdt.rect(kOrange, 25), (CdtRect{10, 10, 10, 10}));
  EXPECT_FALSE(cdt.rect(kOrange, 13));
  EXPECT_FALSE(cdt.rect(kYellow, 12));
}

TEST(ColorDetectionTable, AddColorGrowsJustEnough) {
  ColorDetectionTable cdt;
  cdt.addColor(kOrange, {16, 50, 50});
  cdt.addColor(kOrange, {17, 40, 55});
  EXPECT_EQ(*cdt.rect(kOrange, 2), (CdtRect{40, 50, 50, 55}));
  cdt.addColor(kOrange, {18, 45, 52});  // inside: no change
  EXPECT_EQ(*cdt.rect(kOrange, 2), (CdtRect{40, 50, 50, 55}));
}

// A 20 x 10 rectangle, Cb 10..29, Cr 100..109; the four cuts through a colour keep
// cbMax-cb, cb-cbMin (times the height) or crMax-cr, cr-crMin (times the width).
struct ShrinkCase {
  std::uint8_t cb, cr;
  CdtRect expected;
  const char* why;
};

TEST(ColorDetectionTable, DeleteColorMakesTheCutThatLosesTheLeastArea) {
  const CdtRect start{10, 29, 100, 109};
  const ShrinkCase cases[] = {
      // keeps: low-Cb cut 15*10=150, high-Cb cut 4*10=40, low-Cr 20*2=40, high-Cr 20*7=140
      {14, 107, {15, 29, 100, 109}, "cut away low Cb"},
      // keeps: 4*10=40, 15*10=150, 20*7=140, 20*2=40 ... mirrored in Cb
      {25, 107, {10, 24, 100, 109}, "cut away high Cb"},
      // cb 19: keeps 100 / 90; cr 101: keeps 20*8=160 / 20*1=20
      {19, 101, {10, 29, 102, 109}, "cut away low Cr"},
      // cb 19: keeps 100 / 90; cr 108: keeps 20*1=20 / 20*8=160
      {19, 108, {10, 29, 100, 107}, "cut away high Cr"},
  };
  for (const auto& c : cases) {
    ColorDetectionTable cdt;
    cdt.setRect(kOrange, 5, start);
    ASSERT_TRUE(cdt.deleteColor(kOrange, {40, c.cb, c.cr})) << c.why;
    EXPECT_EQ(*cdt.rect(kOrange, 5), c.expected) << c.why;
    EXPECT_FALSE(cdt.rect(kOrange, 5)->contains(c.cb, c.cr)) << c.why;
  }
}

TEST(ColorDetectionTable, DeleteColorTiesGoInTheDocumentedOrder) {
  // A 3x3 square, centre deleted: all four cuts keep 3 cells; the first (raise cbMin) wins.
  ColorDetectionTable cdt;
  cdt.setRect(kOrange, 0, CdtRect{10, 12, 20, 22});
  ASSERT_TRUE(cdt.deleteColor(kOrange, {0, 11, 21}));
  EXPECT_EQ(*cdt.rect(kOrange, 0), (CdtRect{12, 12, 20, 22}));
  // 1 wide in Cb, 3 high in Cr, bottom deleted: Cb cuts keep nothing, raise crMin keeps 2.
  cdt.setRect(kOrange, 0, CdtRect{10, 10, 20, 22});
  ASSERT_TRUE(cdt.deleteColor(kOrange, {0, 10, 20}));
  EXPECT_EQ(*cdt.rect(kOrange, 0), (CdtRect{10, 10, 21, 22}));
}

TEST(ColorDetectionTable, DeletingTheLastColourRemovesTheRectangle) {
  ColorDetectionTable cdt;
  cdt.addColor(kOrange, {0, 5, 5});
  EXPECT_FALSE(cdt.deleteColor(kOrange, {0, 6, 5}));  // not inside: no change
  EXPECT_TRUE(cdt.rect(kOrange, 0));
  EXPECT_TRUE(cdt.deleteColor(kOrange, {0, 5, 5}));
  EXPECT_FALSE(cdt.rect(kOrange, 0));
}

TEST(ColorDetectionTable, RasterizeMarksEveryCellTheRectangleMeets) {
  ColorDetectionTable cdt;
  cdt.setRect(kOrange, 3, CdtRect{3, 4, 8, 8});  // Cb 3..4 meets cells 0 and 1; Cr 8 cell 2
  const ColorTable table = cdt.rasterize();
  const TableStats stats = computeStats(table);
  EXPECT_EQ(stats.exact[kOrange], 4u);  // 2 Y cells (Y 24..31) x 2 Cb cells x 1 Cr cell
  EXPECT_EQ(table.cell(CellCoord{6, 0, 2}), 1);
  EXPECT_EQ(table.cell(CellCoord{7, 1, 2}), 1);
  EXPECT_EQ(table.cell(CellCoord{8, 1, 2}), 0);
  EXPECT_EQ(table.cell(CellCoord{6, 2, 2}), 0);
  EXPECT_EQ(table.classify(25, 3, 9), 1);
}

TEST(ColorDetectionTable, OverlappingClassesGiveAmbiguousCells) {
  ColorDetectionTable cdt;
  cdt.setRect(kOrange, 10, CdtRect{0, 15, 0, 15});
  cdt.setRect(kYellow, 10, CdtRect{12, 31, 12, 31});
  const TableStats stats = computeStats(cdt.rasterize());
  EXPECT_EQ(stats.ambiguous, 2u);  // cell (3, 3) at both Y cells of the level
  EXPECT_EQ(stats.exact[kOrange], 2u * 15);
  EXPECT_EQ(stats.exact[kYellow], 2u * (25 - 1));
}

TEST(ColorDetectionTable, TableToRectanglesAndBackKeepsEveryCell) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(0, 63), pick(0, 3);
  for (int trial = 0; trial < 10; ++trial) {
    ColorDetectionTable cdt;
    for (int c = 0; c < 4; ++c)
      for (int level = 0; level < kCdtLevels; ++level) {
        if (pick(rng) == 0) continue;
        int a = cell(rng), b = cell(rng), d = cell(rng), e = cell(rng);
        if (a > b) std::swap(a, b);
        if (d > e) std::swap(d, e);
        std::uniform_int_distribution<int> off(0, 3);
        cdt.setRect(c, level,
                    CdtRect{static_cast<std::uint8_t>(4 * a + off(rng)),
                            static_cast<std::uint8_t>(4 * b + off(rng)),
                            static_cast<std::uint8_t>(4 * d + off(rng)),
                            static_cast<std::uint8_t>(4 * e + off(rng))});
        auto r = *cdt.rect(c, level);
        if (r.cbMin > r.cbMax) std::swap(r.cbMin, r.cbMax);
        if (r.crMin > r.crMax) std::swap(r.crMin, r.crMax);
        cdt.setRect(c, level, r);
      }
    const ColorTable table = cdt.rasterize();
    const ColorTable again = ColorDetectionTable::fromTable(table, cdt.classes()).rasterize();
    EXPECT_EQ(diff(table, again).size(), 0u) << "trial " << trial;
  }
}

TEST(ColorDetectionTable, FromTableCoversCellsThatAreNotARectangle) {
  ColorTable table;
  table.setCell(cellIndex(CellCoord{0, 1, 1}), 1);
  table.setCell(cellIndex(CellCoord{1, 3, 5}), 1);
  const auto cdt = ColorDetectionTable::fromTable(table, ClassSet::defaults());
  EXPECT_EQ(*cdt.rect(kOrange, 0), (CdtRect{4, 15, 4, 23}));
  EXPECT_EQ(computeStats(cdt.rasterize()).exact[kOrange], 2u * 3 * 5);
}

// A random rectangle of 8-bit coordinates at a level.
CdtRect randomRect(std::mt19937& rng) {
  std::uniform_int_distribution<int> v(0, 255);
  int a = v(rng), b = v(rng), c = v(rng), d = v(rng);
  if (a > b) std::swap(a, b);
  if (c > d) std::swap(c, d);
  return CdtRect{std::uint8_t(a), std::uint8_t(b), std::uint8_t(c), std::uint8_t(d)};
}

CdtRect cellRangeOf(std::uint32_t cell) {
  const CellCoord c = cellCoord(cell);
  return CdtRect{std::uint8_t(4 * c.cb), std::uint8_t(4 * c.cb + 3), std::uint8_t(4 * c.cr),
                 std::uint8_t(4 * c.cr + 3)};
}

bool rectsMeet(const CdtRect& a, const CdtRect& b) {
  return a.cbMin <= b.cbMax && b.cbMin <= a.cbMax && a.crMin <= b.crMax && b.crMin <= a.crMax;
}

TEST(ColorDetectionTable, AddCellGrowsAsLittleAsAnyColourOfTheCellWould) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::uint32_t> anyCell(0, kTableCells - 1);
  for (int trial = 0; trial < 300; ++trial) {
    const std::uint32_t cell = anyCell(rng);
    const int level = cellCoord(cell).y / 2;
    ColorDetectionTable cdt;
    const CdtRect start = randomRect(rng);
    cdt.setRect(kOrange, level, start);
    cdt.addCell(kOrange, cell);
    // Reference: the least area over adding each of the cell's 16 colours.
    const CdtRect range = cellRangeOf(cell);
    int least = 1 << 30;
    for (int cb = range.cbMin; cb <= range.cbMax; ++cb)
      for (int cr = range.crMin; cr <= range.crMax; ++cr) {
        ColorDetectionTable ref;
        ref.setRect(kOrange, level, start);
        ref.addColor(kOrange, Ycbcr{std::uint8_t(level * 8), std::uint8_t(cb), std::uint8_t(cr)});
        least = std::min(least, ref.rect(kOrange, level)->area());
      }
    ASSERT_EQ(cdt.rect(kOrange, level)->area(), least) << "trial " << trial;
    EXPECT_TRUE(cdt.rasterize().cell(cell) & 1) << "trial " << trial;
  }
}

TEST(ColorDetectionTable, DeleteCellKeepsTheLargestOneSidedCut) {
  std::mt19937 rng(12);
  std::uniform_int_distribution<std::uint32_t> anyCell(0, kTableCells - 1);
  int removedWhole = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const CdtRect start = randomRect(rng);
    // A cell that meets the rectangle: one of its colours, at a random level.
    std::uniform_int_distribution<int> cb(start.cbMin, start.cbMax), cr(start.crMin, start.crMax);
    const std::uint32_t cell =
        cellIndex(std::uint8_t(anyCell(rng) % 256), std::uint8_t(cb(rng)), std::uint8_t(cr(rng)));
    const int level = cellCoord(cell).y / 2;
    ColorDetectionTable cdt;
    cdt.setRect(kOrange, level, start);
    ASSERT_TRUE(cdt.deleteCell(kOrange, cell));
    EXPECT_FALSE(cdt.rasterize().cell(cell) & 1) << "trial " << trial;
    // Reference: every rectangle that moves one side of start to any place and no
    // longer meets the cell; the largest one's area.
    const CdtRect range = cellRangeOf(cell);
    int best = 0;
    for (int side = 0; side < 4; ++side)
      for (int v = 0; v < 256; ++v) {
        CdtRect r = start;
        std::uint8_t* edge[4] = {&r.cbMin, &r.cbMax, &r.crMin, &r.crMax};
        *edge[side] = std::uint8_t(v);
        if (r.cbMin > r.cbMax || r.crMin > r.crMax || rectsMeet(r, range)) continue;
        if (r.cbMin < start.cbMin || r.cbMax > start.cbMax || r.crMin < start.crMin ||
            r.crMax > start.crMax)
          continue;  // a cut only shrinks
        best = std::max(best, r.area());
      }
    if (best == 0) {
      EXPECT_FALSE(cdt.rect(kOrange, level)) << "trial " << trial;
      ++removedWhole;
    } else {
      ASSERT_TRUE(cdt.rect(kOrange, level)) << "trial " << trial;
      EXPECT_EQ(cdt.rect(kOrange, level)->area(), best) << "trial " << trial;
    }
  }
  EXPECT_LT(removedWhole, 400);
}

TEST(ColorDetectionTable, MovingAnEdgeKeepsTheRectangleWhole) {
  const CdtRect r{40, 80, 100, 140};
  EXPECT_EQ(moveEdge(r, CdtEdge::CbMin, 30), (CdtRect{30, 80, 100, 140}));
  EXPECT_EQ(moveEdge(r, CdtEdge::CbMax, 90), (CdtRect{40, 90, 100, 140}));
  EXPECT_EQ(moveEdge(r, CdtEdge::CrMin, 120), (CdtRect{40, 80, 120, 140}));
  EXPECT_EQ(moveEdge(r, CdtEdge::CrMax, 300), (CdtRect{40, 80, 100, 255}));
  // Past the opposite side it stops there: one value wide, never inverted.
  EXPECT_EQ(moveEdge(r, CdtEdge::CbMin, 200), (CdtRect{80, 80, 100, 140}));
  EXPECT_EQ(moveEdge(r, CdtEdge::CrMax, -5), (CdtRect{40, 80, 100, 100}));
}

TEST(ColorDetectionTable, DeleteCellOfACellOutsideChangesNothing) {
  ColorDetectionTable cdt;
  cdt.setRect(kOrange, 0, CdtRect{0, 7, 0, 7});
  EXPECT_FALSE(cdt.deleteCell(kOrange, cellIndex(CellCoord{0, 2, 0})));
  EXPECT_FALSE(cdt.deleteCell(kOrange, cellIndex(CellCoord{2, 0, 0})));  // another level
  EXPECT_EQ(*cdt.rect(kOrange, 0), (CdtRect{0, 7, 0, 7}));
}

}  // namespace
}  // namespace ctab
