#include <gtest/gtest.h>

#include "ctab/formats/c64_format.h"

#include "test_support.h"

namespace ctab {
namespace {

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

TEST(C64Format, BhumanRealTableHasTheCellCountsItReallyHas) {
  CTAB_REQUIRE_SHARED("data/bhuman2009-nao/coltable.c64");
  auto bytes = readFileBytes((test::sharedDir() / "data/bhuman2009-nao/coltable.c64").string());
  ASSERT_TRUE(bytes.ok());
  auto doc = decodeC64(bytes.value(), "coltable.c64");
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  const TableStats s = computeStats(doc->table);
  const ClassSet& c = doc->classes;
  EXPECT_EQ(s.exact[*c.indexOf("orange")], 1051u);
  EXPECT_EQ(s.exact[*c.indexOf("yellow")], 683u);
  EXPECT_EQ(s.exact[*c.indexOf("blue")], 707u);
  EXPECT_EQ(s.exact[*c.indexOf("white")], 1126u);
  EXPECT_EQ(s.exact[*c.indexOf("green")], 1059u);
  EXPECT_EQ(s.none, 257518u);
  EXPECT_EQ(s.ambiguous, 0u);
  // Re-encoding gives B-Human's bytes back exactly.
  auto again = encodeC64(doc->table, "t.c64");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value(), bytes.value());
}

TEST(C64Format, RoundTripKeepsEveryCellIncludingAmbiguousSets) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    // Ambiguous sets over bits 0..6 (bit 7 alone is fine: robotBlue = value 8).
    ColorTable table = test::randomTable(rng, 7, true);
    table.setCell(12345, 0x80);
    auto bytes = encodeC64(table, "t.c64");
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    auto back = decodeC64(bytes.value(), "t.c64");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->table, table);
  }
}

TEST(C64Format, AmbiguousValuesUseBhumansEncoding) {
  Bytes b;
  putRecord(b, 1, 0x80 | 0x09);  // orange|white in B-Human's numbering: bits 0 and 3
  putRecord(b, 1, 8);            // robotBlue
  putRecord(b, kTableCells - 2, 0);
  putEnd(b);
  auto doc = decodeC64(b, "t.c64");
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(doc->table.cell(0u), 0x09);
  EXPECT_EQ(doc->table.cell(1u), 0x80);
  EXPECT_EQ(doc->classes.describe(0x09), "orange|white");
}

TEST(C64Format, AnAmbiguousSetWithBitSevenCannotBeExported) {
  ColorTable table;
  table.setCell(5, 0x81);
  auto bytes = encodeC64(table, "t.c64");
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.error().message.find("t.c64: cannot save as .c64: cell 5"), std::string::npos);
}

TEST(C64Format, EachBadInputHasItsOwnMessage) {
  EXPECT_EQ(decodeError({}), "t.c64: file is empty");
  Bytes overflow;
  putRecord(overflow, kTableCells, 0);
  putRecord(overflow, 1, 0);
  putEnd(overflow);
  EXPECT_NE(decodeError(overflow).find("run of 1 cells at byte 5 overflows the table"),
            std::string::npos);
  Bytes huge;
  putRecord(huge, 0xffffffffu, 1);
  EXPECT_NE(decodeError(huge).find("overflows the table"), std::string::npos);
  Bytes shortTable;
  putRecord(shortTable, 1000, 0);
  putEnd(shortTable);
  EXPECT_NE(decodeError(shortTable).find("end marker after only 1000 of 262144 cells"),
            std::string::npos);
  Bytes noEnd;
  putRecord(noEnd, kTableCells, 0);
  EXPECT_NE(decodeError(noEnd).find("truncated"), std::string::npos);
  Bytes cutRecord;
  putRecord(cutRecord, 10, 0);
  cutRecord.resize(8);
  EXPECT_NE(decodeError(cutRecord).find("truncated"), std::string::npos);
  Bytes badValue;
  putRecord(badValue, 10, 9);
  EXPECT_NE(decodeError(badValue).find("unknown class value 9 at byte 4"), std::string::npos);
  Bytes trailing;
  putRecord(trailing, kTableCells, 0);
  putEnd(trailing);
  trailing.push_back(1);
  EXPECT_NE(decodeError(trailing).find("1 unexpected bytes after the end marker"),
            std::string::npos);
}

}  // namespace
}  // namespace ctab
