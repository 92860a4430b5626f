// Copying classes between tables, against a slow reference that works on the names
// of each cell's classes.
#include <gtest/gtest.h>
#include <random>
#include <set>

#include "ctab/class_copy.h"

#include "class_names.h"

namespace ctab {
namespace {

using test::classNamesOf;

TableDocument randomDocument(const std::string& classList, std::uint32_t seed) {
  TableDocument doc;
  doc.classes = ClassSet::fromList(classList).value();
  std::mt19937 rng(seed);
  const ClassBits mask = ClassBits((1u << doc.classes.size()) - 1);
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); i += 1 + rng() % 7) {
    ClassBits v = ClassBits(rng() & mask);
    if (rng() % 3) v &= ClassBits(v & -v);  // mostly single classes, some ambiguous
    (void)doc.table.setCell(i, v);
  }
  return doc;
}

TEST(ClassCopy, MatchesANameByNameReferenceInBothModes) {
  // The same classes in another order, and one the target lacks.
  const TableDocument target = randomDocument("orange,yellow,green,white", 1);
  const TableDocument source = randomDocument("white,green,pink,orange", 2);
  EXPECT_EQ(sharedClassNames(target.classes, source.classes),
            (std::vector<std::string>{"white", "green", "orange"}));
  const std::vector<std::string> copied{"orange", "white"};
  for (ClassCopyMode mode : {ClassCopyMode::Replace, ClassCopyMode::Add}) {
    auto changes = copyClasses(target, source, copied, mode);
    ASSERT_TRUE(changes.ok()) << changes.error().message;
    ColorTable result = target.table;
    result.apply(changes.value());
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
      std::set<std::string> expected = classNamesOf(target.table.cell(i), target.classes);
      const std::set<std::string> from = classNamesOf(source.table.cell(i), source.classes);
      for (const std::string& n : copied) {
        if (mode == ClassCopyMode::Replace) expected.erase(n);
        if (from.count(n)) expected.insert(n);
      }
      ASSERT_EQ(classNamesOf(result.cell(i), target.classes), expected) << "cell " << i;
    }
    // Changes list only cells that changed, so undoing restores the target exactly.
    for (const CellChange& c : changes.value())
      EXPECT_NE(c.before, c.after);
    result.revert(changes.value());
    EXPECT_TRUE(result == target.table);
  }
}

TEST(ClassCopy, ANameMissingFromEitherTableIsAnError) {
  const TableDocument target = randomDocument("orange,green", 3),
                      source = randomDocument("orange,pink", 4);
  auto missingInTarget = copyClasses(target, source, {"pink"}, ClassCopyMode::Replace);
  ASSERT_FALSE(missingInTarget.ok());
  EXPECT_NE(missingInTarget.error().message.find("'pink'"), std::string::npos);
  auto missingInSource = copyClasses(target, source, {"green"}, ClassCopyMode::Add);
  ASSERT_FALSE(missingInSource.ok());
  EXPECT_NE(missingInSource.error().message.find("source"), std::string::npos);
}

// Issue 19: an import into a set maps the file's classes onto the set's (or leaves
// them out), as ctab convert --class-map does; against a reference that works on the
// names of each cell's classes.
TEST(ClassCopy, TranslatingClassesFollowsTheMapByName) {
  const TableDocument source = randomDocument("orange,pink,green,goal,white", 5);
  const ClassSet target = ClassSet::fromList("white,green,orange,red").value();
  ForeignClassMap map;
  map.pairs = {{"pink", "red"}, {"goal", "orange"}};  // goal merges into orange
  auto translated = translateClasses(source, target, map);
  ASSERT_TRUE(translated.ok()) << translated.error().message;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    std::set<std::string> expected;
    for (const std::string& name : classNamesOf(source.table.cell(i), source.classes))
      expected.insert(name == "pink" ? "red" : name == "goal" ? "orange" : name);
    ASSERT_EQ(classNamesOf(translated->cell(i), target), expected) << "cell " << i;
  }
  // Left out: its bit goes, the other members of an ambiguous set stay.
  map.pairs = {{"goal", "orange"}};
  map.drop = {"pink"};
  translated = translateClasses(source, target, map);
  ASSERT_TRUE(translated.ok());
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    std::set<std::string> expected;
    for (const std::string& name : classNamesOf(source.table.cell(i), source.classes))
      if (name != "pink") expected.insert(name == "goal" ? "orange" : name);
    ASSERT_EQ(classNamesOf(translated->cell(i), target), expected) << "cell " << i;
  }
  EXPECT_EQ(classesWithoutCounterpart(source.classes, target),
            (std::vector<std::string>{"pink", "goal"}));
}

TEST(ClassCopy, TranslatingRefusesWhatTheMapLeavesOpen) {
  const TableDocument source = randomDocument("orange,pink,goal", 6);
  const ClassSet target = ClassSet::fromList("orange,red").value();
  auto refused = translateClasses(source, target, {});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("no class pink, goal here"), std::string::npos)
      << refused.error().message;
  EXPECT_NE(refused.error().message.find("orange, red"), std::string::npos);
  ForeignClassMap bad;
  bad.pairs = {{"pink", "magenta"}};
  bad.drop = {"goal"};
  refused = translateClasses(source, target, bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("'magenta'"), std::string::npos);
}

}  // namespace
}  // namespace ctab
