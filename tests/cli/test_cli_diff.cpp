// Issue 30, item 7: ctab diff compares tables of different class sets by class name
// (as Copy Classes matches them), lists the classes only one table has, and says so
// in its first line; --by-bit keeps the comparison of bit positions.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::CliRun;
using test::ScratchDir;

// orange at cell 10, white at 20, green at 30, under the classes in the given order.
std::string save(const ScratchDir& dir, const std::string& name,
                 const std::vector<std::string>& order) {
  TableDocument doc{ClassSet::fromNames(order).value(), ColorTable(), {}};
  const std::pair<std::uint32_t, const char*> cells[] = {
      {10, "orange"}, {20, "white"}, {30, "green"}};
  for (const auto& [cell, cls] : cells)
    if (const auto bit = doc.classes.indexOf(cls))
      (void)doc.table.setCell(cell, ClassBits(1u << *bit));
  const std::string path = dir.file(name);
  EXPECT_TRUE(saveTable(path, doc).ok());
  return path;
}

TEST(CliDiff, TheSameClassesInAnotherOrderDiffAsEqual) {
  ScratchDir dir;
  const std::string a = save(dir, "a.ctab", {"orange", "yellow", "red", "blue", "green", "white"});
  const std::string b = save(dir, "b.ctab", {"white", "green", "blue", "red", "yellow", "orange"});
  const CliRun r = test::runCtab(dir, {"diff", a, b});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "0 of 262144 cells differ (classes compared by name)\n");
  // By bit they differ: every classified cell.
  const CliRun bits = test::runCtab(dir, {"diff", "--by-bit", a, b});
  EXPECT_EQ(bits.exitCode, 1);
  EXPECT_NE(bits.out.find("3 of 262144 cells differ\n"), std::string::npos) << bits.out;
}

TEST(CliDiff, ClassesOnlyOneTableHasAreListedAndTheSharedOnesComparedByName) {
  ScratchDir dir;
  // The defaults' red and blue sit at B-Human's white and green bits.
  const std::string ours =
      save(dir, "ours.ctab", {"orange", "yellow", "skyblue", "red", "blue", "green", "white"});
  const std::string bhuman = save(
      dir, "bh.ctab", {"orange", "yellow", "blue", "white", "green", "black", "red", "robotBlue"});
  const CliRun r = test::runCtab(dir, {"diff", ours, bhuman});
  EXPECT_EQ(r.exitCode, 1);  // the class sets differ, though the cells agree by name
  EXPECT_EQ(r.out,
            "0 of 262144 cells differ (classes compared by name)\n"
            "only in A: skyblue\n"
            "only in B: black, robotBlue\n");
  const CliRun json = test::runCtab(dir, {"diff", "--json", ours, bhuman});
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["compared"], "by name");
  EXPECT_EQ(j["changed_cells"], 0);
  EXPECT_EQ(j["only_in_b"], nlohmann::json::array({"black", "robotBlue"}));
  // By bit, the old report: "red" and "blue" gain what are B-Human's white and green.
  const CliRun bits = test::runCtab(dir, {"diff", "--by-bit", ours, bhuman});
  EXPECT_NE(bits.out.find("class sets differ"), std::string::npos) << bits.out;
}

}  // namespace
}  // namespace ctab
