// Issue 30, item 1: a .c64 is B-Human's runs or NaoTH's one byte a cell, decided on
// the whole file. A NaoTH table a few bytes off its size is NaoTH's, with a warning
// that says what was cut or added; a file neither format explains is refused, naming
// both readings, and is never turned into a table by the robot's mending of runs.
#include <gtest/gtest.h>
#include <random>

#include "ctab/formats/c64_format.h"
#include "ctab/formats/foreign_formats.h"
#include "ctab/table_io.h"

#include "foreign_test_support.h"

namespace ctab::test {
namespace {

bool mentions(const ConversionReport& report, const std::string& text) {
  for (const std::string& w : report.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

// A real-shaped NaoTH table: the default table as our NaoTH writer exports it.
Bytes naothTable() {
  auto start = loadTable(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab");
  EXPECT_TRUE(start.ok());
  SaveOptions naoth;
  naoth.format = "naoth";
  return exported("t.c64", start.value(), naoth);
}

TEST(C64Detection, ANaothTableCutOrExtendedByAFewBytesIsNaothsWithAWarning) {
  const Bytes whole = naothTable();
  ASSERT_EQ(whole.size(), std::size_t(kTableCells));
  auto reference = loaded("t.c64", whole);
  ASSERT_TRUE(reference.ok()) << reference.error().message;
  std::size_t classified = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i)
    classified += reference->table.cell(i) != 0;
  ASSERT_GT(classified, 1000u);  // not an empty table
  std::mt19937 rng(30);
  for (std::size_t k = 1; k <= kNaothSizeSlack; ++k) {
    // Cut: the last k cells are missing, read as empty.
    const Bytes cut(whole.begin(), whole.end() - std::ptrdiff_t(k));
    ConversionReport report;
    FileFormat read;
    LoadOptions options;
    options.report = &report;
    options.formatRead = &read;
    auto doc = loaded("t.c64", cut, options);
    ASSERT_TRUE(doc.ok()) << k << " bytes cut: " << doc.error().message;
    EXPECT_EQ(read.foreign, &naothFormat()) << k;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
      const bool lost = i >= kTableCells - k;
      const ClassBits want = lost ? 0 : reference->table.cell(i);
      ASSERT_EQ(doc->classes.describe(doc->table.cell(i)), reference->classes.describe(want))
          << k << " bytes cut, cell " << i;
    }
    EXPECT_TRUE(mentions(
        report, std::to_string(k) + (k == 1 ? " byte" : " bytes") + " short of NaoTH's 262144"));
    // Extended: a newline and then what a careless copy may add.
    Bytes longer = whole;
    longer.push_back('\n');
    while (longer.size() < whole.size() + k)
      longer.push_back(std::uint8_t(rng()));
    ConversionReport more;
    options.report = &more;
    doc = loaded("t.c64", longer, options);
    ASSERT_TRUE(doc.ok()) << k << " bytes added: " << doc.error().message;
    EXPECT_EQ(read.foreign, &naothFormat());
    EXPECT_TRUE(doc->table == reference->table) << k << " bytes added";
    EXPECT_TRUE(mentions(more, "after NaoTH's 262144 (0a")) << k;
  }
}

TEST(C64Detection, RandomFilesNearNaothsSizeAreRefusedNamingBothReadings) {
  std::mt19937 rng(31);
  for (std::size_t size = kTableCells - 40; size <= kTableCells + 40; ++size) {
    Bytes noise(size);
    for (auto& b : noise)
      b = std::uint8_t(rng());
    auto doc = loaded("noise.c64", noise);
    ASSERT_FALSE(doc.ok()) << size << " random bytes read as a table";
    const std::string& why = doc.error().message;
    EXPECT_NE(why.find("noise.c64: neither B-Human's runs ("), std::string::npos) << why;
    EXPECT_NE(why.find(") nor a NaoTH table ("), std::string::npos) << why;
    EXPECT_EQ(why.find('\n'), std::string::npos);
  }
  // NaoTH's values only, but far off its size, and no runs either.
  Bytes small(1000, 7);
  auto doc = loaded("small.c64", small);
  ASSERT_FALSE(doc.ok());
  EXPECT_NE(doc.error().message.find("it has 1000 bytes, not 262144"), std::string::npos)
      << doc.error().message;
}

TEST(C64Detection, BHumansOwnFilesAndTheRobotsMendingStillRead) {
  // A B-Human table with a run of no cells and a last run past the end: B-Human's,
  // mended as the robot mends it (the runs make sense), not refused.
  Bytes runs;
  const auto record = [&](std::uint32_t length, std::uint8_t value) {
    for (int i = 0; i < 4; ++i)
      runs.push_back(std::uint8_t(length >> (8 * i)));
    runs.push_back(value);
  };
  record(5000, 1);
  record(0, 2);
  record(kTableCells, 5);  // 5000 past the end
  ConversionReport report;
  FileFormat read;
  LoadOptions options;
  options.report = &report;
  options.formatRead = &read;
  auto doc = loaded("bh.c64", runs, options);
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(read.kind, TableFormat::C64);
  EXPECT_EQ(doc->classes.describe(doc->table.cell(4999)), "orange");
  EXPECT_EQ(doc->classes.describe(doc->table.cell(5000)), "green");
  EXPECT_TRUE(mentions(report, "past the table's end"));
  // NaoTH's exact size and bytes stays NaoTH's.
  options.report = nullptr;
  ASSERT_TRUE(loaded("n.c64", naothTable(), options).ok());
  EXPECT_EQ(read.foreign, &naothFormat());
}

}  // namespace
}  // namespace ctab::test
