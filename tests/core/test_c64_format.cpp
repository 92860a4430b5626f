// B-Human's .c64 as B-Human's own code reads it (spec section 13): the fixed class
// enum by name, robotBlue's bit as the set flag, the end marker the robot ignores.
#include <gtest/gtest.h>

#include "ctab/formats/c64_format.h"
#include "ctab/table_io.h"

#include "class_names.h"
#include "test_support.h"

namespace ctab {
namespace {

using test::classNamesOf;

void putRecord(Bytes& b, std::uint32_t length, std::uint8_t value) {
  for (int i = 0; i < 4; ++i)
    b.push_back(static_cast<std::uint8_t>(length >> (8 * i)));
  b.push_back(value);
}
void putEnd(Bytes& b) {
  b.insert(b.end(), {0, 0, 0, 0});
}

std::string decodeError(const Bytes& bytes) {
  auto doc = decodeC64(bytes, "t.c64");
  return doc.ok() ? "" : doc.error().message;
}

// The warnings a file that loads gives.
std::vector<std::string> decodeWarnings(const Bytes& bytes) {
  ConversionReport report;
  auto doc = decodeC64(bytes, "t.c64", nullptr, {}, &report);
  EXPECT_TRUE(doc.ok()) << doc.error().message;
  return report.warnings;
}

TableDocument bhumanNamed(ColorTable table) {
  return {ClassSet::bhuman(), std::move(table), {}};
}

TEST(C64Format, BhumansRealTablesHaveTheirCountsAndRoundTripByteForByte) {
  CTAB_REQUIRE_SHARED("data/bhuman2009-nao/coltable.c64");
  for (const char* name : {"coltable.c64", "coltable_simulator.c64"}) {
    auto bytes = readFileBytes((test::sharedDir() / "data/bhuman2009-nao" / name).string());
    ASSERT_TRUE(bytes.ok());
    ConversionReport report;
    auto doc = decodeC64(bytes.value(), name, nullptr, {}, &report);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
    if (std::string(name) == "coltable.c64") {
      const TableStats s = computeStats(doc->table);
      const ClassSet& c = doc->classes;
      EXPECT_EQ(s.exact[*c.indexOf("orange")], 1051u);
      EXPECT_EQ(s.exact[*c.indexOf("yellow")], 683u);
      EXPECT_EQ(s.exact[*c.indexOf("blue")], 707u);
      EXPECT_EQ(s.exact[*c.indexOf("white")], 1126u);
      EXPECT_EQ(s.exact[*c.indexOf("green")], 1059u);
      EXPECT_EQ(s.none, 257518u);
      EXPECT_EQ(s.ambiguous, 0u);
    }
    // Classes are named from B-Human's enum, in its order, only those that occur.
    for (const auto& cls : doc->classes.all())
      EXPECT_TRUE(bhumanSpec().classes.end() !=
                  std::find_if(bhumanSpec().classes.begin(), bhumanSpec().classes.end(),
                               [&](const ForeignClass& f) { return f.name == cls.name; }))
          << cls.name;
    auto again = encodeC64(doc.value(), name);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(again.value(), bytes.value()) << name;
  }
}

TEST(C64Format, RandomTablesRoundTripByNameIncludingAmbiguousSets) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    // Sets over the first seven classes; robotBlue alone or with one other.
    ColorTable table = test::randomTable(rng, 7, true);
    (void)table.setCell(12345, 0x80);
    (void)table.setCell(12346, 0x81);
    const TableDocument doc = bhumanNamed(table);
    ConversionReport report;
    auto bytes = encodeC64(doc, "t.c64", {}, &report);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    ASSERT_EQ(report.warnings.size(), 1u);  // ambiguous cells mean nothing on the 2009 robot
    EXPECT_NE(report.warnings[0].find("ambiguous sets, which B-Human's 2009 code gives no meaning"),
              std::string::npos);
    auto back = decodeC64(bytes.value(), "t.c64");
    ASSERT_TRUE(back.ok()) << back.error().message;
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTableCells); ++i)
      ASSERT_EQ(classNamesOf(back->table.cell(i), back->classes),
                classNamesOf(doc.table.cell(i), doc.classes))
          << "cell " << i;
  }
}

TEST(C64Format, ValuesMeanBhumansEnumAndTheFlagIsRobotBlue) {
  Bytes b;
  putRecord(b, 1, 0x80 | 0x09);  // orange|white: bits 0 and 3 of the enum
  putRecord(b, 1, 8);            // robotBlue
  putRecord(b, 1, 0x80 | 0x01);  // orange with the flag alone: {orange, robotBlue}
  putRecord(b, 1, 0x80);         // the flag alone: {robotBlue}
  putRecord(b, 1, 7);            // red
  putRecord(b, 49, 0x80);        // 49 more flags alone
  putRecord(b, kTableCells - 54, 0);
  putEnd(b);
  ConversionReport report;
  auto doc = decodeC64(b, "t.c64", nullptr, {}, &report);
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  // Issue 30: the flag alone becomes robotBlue (and so robotBlue on a round trip),
  // which the load says, counting the cells.
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("t.c64: 50 cells hold a bare 0x80"), std::string::npos)
      << report.warnings[0];
  auto names = [&](std::uint32_t i) { return classNamesOf(doc->table.cell(i), doc->classes); };
  using Set = std::set<std::string>;
  EXPECT_EQ(names(0), (Set{"orange", "white"}));
  EXPECT_EQ(names(1), (Set{"robotBlue"}));
  EXPECT_EQ(names(2), (Set{"orange", "robotBlue"}));
  EXPECT_EQ(names(3), (Set{"robotBlue"}));
  EXPECT_EQ(names(4), (Set{"red"}));
}

TEST(C64Format, ExportMapsOurClassesByNameNotByPosition) {
  // Our default classes: orange, yellow, skyblue, red, blue, green, white. By position
  // red would be B-Human's white and green its black; by name they stay themselves.
  TableDocument ours;
  const char* names[] = {"orange", "yellow", "red", "green", "white"};
  for (int i = 0; i < 5; ++i)
    (void)ours.table.setCell(static_cast<std::uint32_t>(100 + i),
                             static_cast<ClassBits>(1u << *ours.classes.indexOf(names[i])));
  auto bytes = encodeC64(ours, "t.c64");
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  auto robot = decodeC64(bytes.value(), "t.c64");
  ASSERT_TRUE(robot.ok());
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(classNamesOf(robot->table.cell(static_cast<std::uint32_t>(100 + i)), robot->classes),
              std::set<std::string>{names[i]});
  // The byte values are B-Human's enum: red 7, green 5, white 4.
  const Bytes& b = bytes.value();
  EXPECT_EQ(b[4], 0);          // cells 0-99 none
  EXPECT_EQ(b[4 + 5 * 3], 7);  // cell 102: red
  EXPECT_EQ(b[4 + 5 * 4], 5);  // cell 103: green
  EXPECT_EQ(b[4 + 5 * 5], 4);  // cell 104: white

  // skyblue has no B-Human class: refused by name, fine once mapped.
  (void)ours.table.setCell(200, static_cast<ClassBits>(1u << *ours.classes.indexOf("skyblue")));
  auto refused = encodeC64(ours, "t.c64");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message.rfind("t.c64: class skyblue has no counterpart in B-Human", 0),
            0u)
      << refused.error().message;
  ExportOptions mapped;
  mapped.mapping.pairs = {{"blue", "skyblue"}, {"robotBlue", "blue"}};
  auto withMap = encodeC64(ours, "t.c64", mapped);
  ASSERT_TRUE(withMap.ok()) << withMap.error().message;
  auto back = decodeC64(withMap.value(), "t.c64");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(classNamesOf(back->table.cell(200), back->classes), std::set<std::string>{"blue"});
}

TEST(C64Format, AmbiguousCellsAreResolvedOnRequestAndRobotBlueLossesAreSaid) {
  TableDocument doc = bhumanNamed(ColorTable());
  (void)doc.table.setCell(1, 0x03);         // orange|yellow
  (void)doc.table.setCell(2, 0x80 | 0x03);  // orange|yellow|robotBlue: robotBlue lost
  ConversionReport kept;
  auto keptBytes = encodeC64(doc, "t.c64", {}, &kept);
  ASSERT_TRUE(keptBytes.ok());
  ASSERT_EQ(kept.warnings.size(), 2u);
  EXPECT_NE(kept.warnings[0].find("2 cells hold ambiguous sets"), std::string::npos);
  EXPECT_NE(kept.warnings[1].find("1 cell holds robotBlue with two or more other classes"),
            std::string::npos)
      << kept.warnings[1];

  ExportOptions yellowFirst;
  yellowFirst.priority = {"yellow"};
  ConversionReport resolved;
  auto bytes = encodeC64(doc, "t.c64", yellowFirst, &resolved);
  ASSERT_TRUE(bytes.ok());
  EXPECT_TRUE(resolved.warnings.empty());
  EXPECT_EQ(resolved.policyLine(), "--priority decided 2 cells");
  auto back = decodeC64(bytes.value(), "t.c64");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(classNamesOf(back->table.cell(1), back->classes), std::set<std::string>{"yellow"});
  EXPECT_EQ(classNamesOf(back->table.cell(2), back->classes), std::set<std::string>{"yellow"});

  ExportOptions none;
  none.ambiguous = AmbiguousPolicy::None;
  ConversionReport cleared;
  auto noneBytes = encodeC64(doc, "t.c64", none, &cleared);
  ASSERT_TRUE(noneBytes.ok());
  EXPECT_EQ(cleared.policyLine(), "--ambiguous none decided 2 cells");
  auto empty = decodeC64(noneBytes.value(), "t.c64");
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(computeStats(empty->table).none, std::uint32_t(kTableCells));
}

TEST(C64Format, AnEndMarkerTheRobotIgnoresLoadsWithAWarningThatSaysSo) {
  Bytes full;
  putRecord(full, kTableCells, 0);
  const auto missing = decodeWarnings(full);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0],
            "t.c64: the end marker after the 262144 cells is missing; B-Human's loader reads it "
            "unchanged, and so did this one");
  Bytes cut = full;
  cut.insert(cut.end(), {0, 0});
  const auto cutWarnings = decodeWarnings(cut);
  ASSERT_EQ(cutWarnings.size(), 1u);
  EXPECT_NE(cutWarnings[0].find("the end marker is cut short (2 of its 4 bytes)"),
            std::string::npos);
  Bytes junk = full;
  putEnd(junk);
  junk.push_back(1);
  const auto junkWarnings = decodeWarnings(junk);
  ASSERT_EQ(junkWarnings.size(), 1u);
  EXPECT_NE(junkWarnings[0].find("1 byte follows the end marker"), std::string::npos);
  Bytes notMarker = full;
  notMarker.insert(notMarker.end(), {7, 7, 7, 7, 7});
  const auto notMarkerWarnings = decodeWarnings(notMarker);
  ASSERT_EQ(notMarkerWarnings.size(), 1u);
  EXPECT_NE(notMarkerWarnings[0].find("the 5 bytes after the 262144 cells are not the end marker"),
            std::string::npos);
  Bytes proper = full;
  putEnd(proper);
  EXPECT_TRUE(decodeWarnings(proper).empty());
}

// Issue 20: B-Human's robot loads a .c64 whose last run reaches past the table's end
// (it cuts it) and one with a run of no cells (it skips it); so does ctab, saying so.
TEST(C64Format, WhatTheRobotMendsLoadsWithAWarning) {
  Bytes overflow;
  putRecord(overflow, kTableCells - 1, 1);
  putRecord(overflow, 2, 2);
  putEnd(overflow);
  ConversionReport report;
  auto doc = decodeC64(overflow, "t.c64", nullptr, {}, &report);
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(doc->classes.describe(doc->table.cell(kTableCells - 2)), "orange");
  EXPECT_EQ(doc->classes.describe(doc->table.cell(kTableCells - 1)), "yellow");
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("the last run reaches 1 cell past the table's end; it was cut"),
            std::string::npos)
      << report.warnings[0];
  Bytes huge;
  putRecord(huge, 0xffffffffu, 1);
  EXPECT_TRUE(decodeC64(huge, "t.c64").ok());
  Bytes emptyRun;
  putRecord(emptyRun, 1000, 1);
  putRecord(emptyRun, 0, 2);
  putRecord(emptyRun, kTableCells - 1000, 0);
  putEnd(emptyRun);
  ConversionReport skipped;
  doc = decodeC64(emptyRun, "t.c64", nullptr, {}, &skipped);
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(doc->classes.describe(doc->table.cell(999)), "orange");
  EXPECT_EQ(doc->classes.describe(doc->table.cell(1000)), "none");
  ASSERT_EQ(skipped.warnings.size(), 1u);
  EXPECT_NE(skipped.warnings[0].find("1 run of no cells was skipped"), std::string::npos);
  // Read exactly (to tell B-Human's files from NaoTH's), both are refused.
  EXPECT_FALSE(decodeC64(overflow, "t.c64", nullptr, {}, nullptr, C64Reading::Exact).ok());
  EXPECT_FALSE(decodeC64(emptyRun, "t.c64", nullptr, {}, nullptr, C64Reading::Exact).ok());
}

TEST(C64Format, EachBadInputHasItsOwnMessage) {
  EXPECT_EQ(decodeError({}), "t.c64: file is empty");
  Bytes shortTable;
  putRecord(shortTable, 1000, 0);
  putEnd(shortTable);
  EXPECT_NE(decodeError(shortTable).find("end marker after only 1000 of 262144 cells"),
            std::string::npos);
  // Cut inside a run: still an error (the robot would repeat the last value).
  Bytes cutRun;
  putRecord(cutRun, 1000, 0);
  EXPECT_NE(decodeError(cutRun).find("truncated: ends after 1000 of 262144 cells"),
            std::string::npos);
  Bytes cutRecord;
  putRecord(cutRecord, 10, 0);
  cutRecord.resize(8);
  EXPECT_NE(decodeError(cutRecord).find("truncated"), std::string::npos);
  Bytes noValue;
  putRecord(noValue, 10, 0);
  noValue.resize(4);
  EXPECT_NE(decodeError(noValue).find("has no class byte"), std::string::npos);
  Bytes badValue;
  putRecord(badValue, 10, 9);
  EXPECT_NE(decodeError(badValue).find("unknown class value 9 at byte 4"), std::string::npos);
}

}  // namespace
}  // namespace ctab
