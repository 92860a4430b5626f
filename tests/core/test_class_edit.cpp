// Class edits against a slow reference that works on the names of each cell's
// classes: whatever the bits, a cell must keep exactly the names it had (less the
// removed class), and undoing the changes must give back every cell.
#include <gtest/gtest.h>
#include <random>
#include <set>

#include "ctab/class_edit.h"

#include "class_names.h"

namespace ctab {
namespace {

using test::classNamesOf;

ColorTable randomTable(const ClassSet& classes, std::uint32_t seed) {
  ColorTable table;
  std::mt19937 rng(seed);
  const ClassBits mask = classes.validBits();
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); i += 1 + rng() % 5) {
    ClassBits v = ClassBits(rng() & mask);
    if (rng() % 2) v &= ClassBits(v & -v);  // half single classes, half sets of any size
    (void)table.setCell(i, v);
  }
  return table;
}

// Applies the mapping's changes, checks every cell against the names it had, then
// checks that reverting them restores the table exactly.
void expectNamesKept(const ColorTable& before, const ClassSet& oldSet, const ClassMapping& mapping,
                     const std::string& removed) {
  const ChangeList changes = remapChanges(before, mapping);
  ColorTable after = before;
  after.apply(changes);
  int ambiguousSeen = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    std::set<std::string> expected = classNamesOf(before.cell(i), oldSet);
    expected.erase(removed);
    ASSERT_EQ(classNamesOf(after.cell(i), mapping.classes), expected) << "cell " << i;
    ASSERT_EQ(after.cell(i) & ~mapping.classes.validBits(), 0) << "cell " << i;
    ambiguousSeen += isAmbiguous(before.cell(i));
  }
  EXPECT_GT(ambiguousSeen, 1000);  // the tables do test ambiguous sets
  after.revert(changes);
  EXPECT_EQ(after, before);
}

TEST(ClassEdit, RemovingEachClassClearsItsBitAndShiftsTheOthers) {
  const ClassSet set = ClassSet::defaults();
  const ColorTable table = randomTable(set, 3);
  for (int bit = 0; bit < set.size(); ++bit) {
    auto mapping = removeClass(set, bit);
    ASSERT_TRUE(mapping) << mapping.error().message;
    EXPECT_EQ(mapping->classes.size(), set.size() - 1);
    EXPECT_FALSE(mapping->classes.indexOf(set.at(bit).name));
    expectNamesKept(table, set, mapping.value(), set.at(bit).name);
  }
}

TEST(ClassEdit, ReorderingPermutesTheBitsOfEveryCell) {
  const ClassSet set = ClassSet::fromList("a,b,c,d,e,f,g,h").value();
  const ColorTable table = randomTable(set, 4);
  std::mt19937 rng(9);
  std::vector<int> order{0, 1, 2, 3, 4, 5, 6, 7};
  for (int trial = 0; trial < 12; ++trial) {
    std::shuffle(order.begin(), order.end(), rng);
    auto mapping = reorderClasses(set, order);
    ASSERT_TRUE(mapping) << mapping.error().message;
    for (int i = 0; i < 8; ++i)
      EXPECT_EQ(mapping->classes.at(i), set.at(order[std::size_t(i)]));
    expectNamesKept(table, set, mapping.value(), "");
  }
}

TEST(ClassEdit, MovingOneClassUpIsASwapOfTwoBits) {
  const ClassSet set = ClassSet::defaults();
  auto mapping = reorderClasses(set, {1, 0, 2, 3, 4, 5, 6});
  ASSERT_TRUE(mapping);
  EXPECT_EQ(remapBits(0b01, mapping.value()), 0b10);
  EXPECT_EQ(remapBits(0b11, mapping.value()), 0b11);  // orange|yellow stays orange|yellow
  EXPECT_EQ(remapBits(0b101, mapping.value()), 0b110);
}

TEST(ClassEdit, TheInverseMappingUndoesRemoveAndReorder) {
  const ClassSet set = ClassSet::defaults();
  for (auto mapping : {removeClass(set, 3), reorderClasses(set, {6, 0, 5, 1, 4, 2, 3})}) {
    ASSERT_TRUE(mapping);
    const ClassMapping back = inverseMapping(mapping.value(), set);
    EXPECT_EQ(back.classes, set);
    for (int v = 0; v < 128; ++v) {
      const ClassBits kept = remapBits(remapBits(ClassBits(v), mapping.value()), back);
      const ClassBits expected = mapping->classes.size() < set.size() ? ClassBits(v & ~8) : v;
      EXPECT_EQ(kept, expected) << "cell value " << v;
    }
  }
}

TEST(ClassEdit, RenameAndRecolourKeepTheCells) {
  const ClassSet set = ClassSet::defaults();
  auto renamed = renameClass(set, 2, "goal-blue");
  ASSERT_TRUE(renamed) << renamed.error().message;
  EXPECT_EQ(renamed->classes.at(2).name, "goal-blue");
  EXPECT_EQ(renamed->classes.at(2).color, set.at(2).color);
  EXPECT_TRUE(remapChanges(randomTable(set, 5), renamed.value()).empty());
  auto recoloured = recolourClass(set, 0, Rgb{1, 2, 3});
  ASSERT_TRUE(recoloured);
  EXPECT_EQ(recoloured->classes.at(0).color, (Rgb{1, 2, 3}));
  EXPECT_EQ(recoloured->classes.at(0).name, "orange");
}

TEST(ClassEdit, NamesAreCheckedAsTheFormatsNeedThem) {
  const ClassSet set = ClassSet::defaults();
  for (const char* bad : {"", "red|orange", "a,b", "two words", "tab\there", "yellow",
                          "a-name-far-longer-than-thirty-two-characters"}) {
    auto renamed = renameClass(set, 0, bad);
    EXPECT_FALSE(renamed) << "'" << bad << "' was accepted";
    if (!renamed) {
      EXPECT_FALSE(renamed.error().message.empty());
    }
  }
  EXPECT_TRUE(renameClass(set, 0, "orange"));  // its own name is no clash
  EXPECT_FALSE(addClass(set, BaseClass{"white", {}}));
  EXPECT_FALSE(renameClass(set, 7, "pink"));  // no class at bit 7
}

TEST(ClassEdit, AtMostEightClasses) {
  ClassSet set = ClassSet::defaults();
  auto added = addClass(set, BaseClass{"pink", {255, 0, 255}});
  ASSERT_TRUE(added);
  EXPECT_EQ(added->classes.size(), 8);
  EXPECT_EQ(added->source.back(), -1);
  EXPECT_TRUE(remapChanges(randomTable(set, 6), added.value()).empty());  // the new class is empty
  auto ninth = addClass(added->classes, BaseClass{"purple", {}});
  ASSERT_FALSE(ninth);
  EXPECT_NE(ninth.error().message.find("at most 8"), std::string::npos) << ninth.error().message;
}

TEST(ClassEdit, ReorderMustBeAPermutation) {
  const ClassSet set = ClassSet::defaults();
  EXPECT_FALSE(reorderClasses(set, {0, 0, 1, 2, 3, 4, 5}));
  EXPECT_FALSE(reorderClasses(set, {0, 1, 2}));
  EXPECT_FALSE(reorderClasses(set, {0, 1, 2, 3, 4, 5, 7}));
}

TEST(ClassEdit, ACdtsRectanglesFollowTheirClasses) {
  ColorDetectionTable cdt;
  cdt.setRect(0, 3, CdtRect{10, 20, 30, 40});
  cdt.setRect(2, 3, CdtRect{50, 60, 70, 80});
  cdt.setRect(6, 9, CdtRect{1, 2, 3, 4});
  const ClassSet set = cdt.classes();
  auto removed = removeClass(set, 0);
  ASSERT_TRUE(removed);
  const ColorDetectionTable afterRemove = remapCdt(cdt, removed.value());
  EXPECT_EQ(afterRemove.rect(1, 3), cdt.rect(2, 3));
  EXPECT_EQ(afterRemove.rect(5, 9), cdt.rect(6, 9));
  EXPECT_FALSE(afterRemove.rect(0, 3));
  EXPECT_EQ(afterRemove.classes(), removed->classes);
  // The mapping carries the CDT and its rasterization alike.
  ColorTable table = cdt.rasterize();
  table.apply(remapChanges(table, removed.value()));
  EXPECT_EQ(table, afterRemove.rasterize());

  auto reordered = reorderClasses(set, {6, 5, 4, 3, 2, 1, 0});
  ASSERT_TRUE(reordered);
  const ColorDetectionTable afterReorder = remapCdt(cdt, reordered.value());
  EXPECT_EQ(afterReorder.rect(6, 3), cdt.rect(0, 3));
  EXPECT_EQ(afterReorder.rect(0, 9), cdt.rect(6, 9));
  table = cdt.rasterize();
  table.apply(remapChanges(table, reordered.value()));
  EXPECT_EQ(table, afterReorder.rasterize());
}

}  // namespace
}  // namespace ctab
