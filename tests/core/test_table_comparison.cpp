// Comparing tables: per-class gains and losses against a brute-force count, and the
// pixels of a frame that two tables classify differently.
#include <gtest/gtest.h>
#include <random>

#include "ctab/scene_renderer.h"
#include "ctab/table_comparison.h"

namespace ctab {
namespace {

ColorTable randomTable(std::uint32_t seed) {
  ColorTable t;
  std::mt19937 rng(seed);
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); i += 1 + rng() % 5)
    (void)t.setCell(i, ClassBits(rng() & 0x7F));
  return t;
}

TEST(TableComparison, CountsEachClassesGainsAndLossesCellByCell) {
  const ColorTable a = randomTable(1), b = randomTable(2);
  const TableComparison c = compareTables(a, b);
  std::array<std::uint32_t, kMaxClasses> gained{}, lost{};
  std::size_t differ = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    differ += a.cell(i) != b.cell(i);
    for (int k = 0; k < kMaxClasses; ++k) {
      gained[std::size_t(k)] += !(a.cell(i) >> k & 1) && (b.cell(i) >> k & 1);
      lost[std::size_t(k)] += (a.cell(i) >> k & 1) && !(b.cell(i) >> k & 1);
    }
  }
  EXPECT_EQ(c.changes.size(), differ);
  EXPECT_EQ(c.gained, gained);
  EXPECT_EQ(c.lost, lost);
  const std::string text = describeComparison(c, ClassSet::defaults());
  EXPECT_EQ(text.substr(0, text.find('\n')), std::to_string(differ) + " of 262144 cells differ");
  EXPECT_TRUE(compareTables(a, a).changes.empty());
}

TEST(TableComparison, MarksExactlyThePixelsWhoseClassWouldChange) {
  SceneParams params;
  params.seed = 5;
  const RenderedScene scene = renderScene(params);
  const ColorTable a = randomTable(3), b = randomTable(4);
  const ClassImage mask = differingPixels(scene.image.view(), a, b);
  ASSERT_EQ(mask.width, scene.image.width);
  std::uint8_t p[3];
  int marked = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      pixelAt(scene.image.view(), x, y, p);
      const bool differs = a.classify(p[0], p[1], p[2]) != b.classify(p[0], p[1], p[2]);
      ASSERT_EQ(mask.at(x, y) != 0, differs);
      marked += differs;
    }
  EXPECT_GT(marked, 0);
}

}  // namespace
}  // namespace ctab
