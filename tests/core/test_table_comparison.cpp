// Comparing tables: per-class gains and losses against a brute-force count, and the
// pixels of a frame that two tables classify differently.
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>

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

// The names of a cell's classes, the slow and obvious way.
std::set<std::string> namesOf(const TableDocument& doc, std::uint32_t cell) {
  std::set<std::string> names;
  for (int k = 0; k < doc.classes.size(); ++k)
    if (doc.table.cell(cell) >> k & 1) names.insert(doc.classes.at(k).name);
  return names;
}

// The same cells under the classes in another order: each bit moved to its name's.
TableDocument reordered(const TableDocument& doc, const std::vector<std::string>& order) {
  TableDocument out{ClassSet::fromNames(order).value(), ColorTable(), {}};
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    ClassBits bits = 0;
    for (const std::string& name : namesOf(doc, i))
      bits = ClassBits(bits | 1u << *out.classes.indexOf(name));
    if (bits) (void)out.table.setCell(i, bits);
  }
  return out;
}

TEST(TableComparison, ByNameTheSameClassesInAnotherOrderAreEqual) {
  const std::vector<std::string> names{"orange", "yellow", "skyblue", "red",
                                       "blue",   "green",  "white"};
  const TableDocument a{ClassSet::fromNames(names).value(), randomTable(3), {}};
  const TableDocument b =
      reordered(a, {"white", "green", "orange", "blue", "red", "yellow", "skyblue"});
  ASSERT_FALSE(a.classes == b.classes);
  ASSERT_GT(compareTables(a.table, b.table).changes.size(), 1000u);  // by bit they differ
  const NamedComparison c = compareTablesByName(a, b);
  EXPECT_EQ(c.changedCells, 0u);
  EXPECT_TRUE(c.sameNames());
}

TEST(TableComparison, ByNameCountsEachClassAgainstTheNamesOfEveryCell) {
  // B-Human's case: classes one table has and the other not, the shared ones at other
  // bits (the defaults' red and blue are bits 3 and 4, B-Human's white and green).
  const TableDocument a{
      ClassSet::fromNames({"orange", "yellow", "skyblue", "red", "blue", "green", "white"}).value(),
      randomTable(4),
      {}};
  const TableDocument b{
      ClassSet::fromNames({"orange", "yellow", "blue", "white", "green", "black", "red"}).value(),
      randomTable(5),
      {}};
  const NamedComparison c = compareTablesByName(a, b);
  std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> want;
  std::uint32_t differ = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const auto before = namesOf(a, i), after = namesOf(b, i);
    differ += before != after;
    for (const std::string& n : after)
      want[n].first += !before.count(n);
    for (const std::string& n : before)
      want[n].second += !after.count(n);
  }
  EXPECT_EQ(c.changedCells, differ);
  EXPECT_FALSE(c.sameNames());
  ASSERT_EQ(c.classes.size(), 8u);  // a's seven, then black
  EXPECT_EQ(c.classes[7].name, "black");
  EXPECT_TRUE(c.classes[7].inB && !c.classes[7].inA);
  EXPECT_TRUE(c.classes[2].inA && !c.classes[2].inB);  // skyblue
  for (const NamedComparison::Class& k : c.classes) {
    EXPECT_EQ(k.gained, want[k.name].first) << k.name;
    EXPECT_EQ(k.lost, want[k.name].second) << k.name;
  }
  const std::string text = describeNamedComparison(c);
  EXPECT_NE(
      text.find("cells differ (classes compared by name)\nonly in A: skyblue\nonly in B: black\n"),
      std::string::npos)
      << text;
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
