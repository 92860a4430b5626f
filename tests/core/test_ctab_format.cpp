#include <gtest/gtest.h>
#include <zlib.h>

#include "ctab/formats/c64_format.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/table_io.h"

#include "test_support.h"

namespace ctab {
namespace {

std::string decodeError(const Bytes& bytes) {
  auto doc = decodeCtab(bytes, "t.ctab");
  return doc.ok() ? "" : doc.error().message;
}

void restampCrc(Bytes& bytes) {
  const std::size_t body = bytes.size() - 4;
  const auto crc = static_cast<std::uint32_t>(::crc32(0, bytes.data(), static_cast<uInt>(body)));
  for (int i = 0; i < 4; ++i)
    bytes[body + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
}

TableDocument sampleDocument(std::uint32_t seed) {
  std::mt19937 rng(seed);
  TableDocument doc;
  doc.table = test::randomTable(rng, 7, true);
  doc.metadata = {{"venue", "RoboCup 2026, field B"},
                  {"lighting", "LED, 1200 lx"},
                  {"camera", "upper"},
                  {"author", "Zoë"},
                  {"notes", "line 1\nline 2 \"quoted\""}};
  return doc;
}

TEST(CtabFormat, RoundTripKeepsCellsClassesAndMetadata) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    TableDocument doc = sampleDocument(seed);
    if (seed == 3) doc.classes = ClassSet::fromList("a,b,c,d,e,f,g,h").value();
    if (seed == 4) doc.metadata.clear();
    auto back = decodeCtab(encodeCtab(doc), "t.ctab");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->table, doc.table);
    EXPECT_EQ(back->classes, doc.classes);
    EXPECT_EQ(back->metadata, doc.metadata);
  }
}

TEST(CtabFormat, StartsWithMagicAndVersion) {
  const Bytes bytes = encodeCtab(TableDocument{});
  const Bytes magic = {0x89, 'C', 'T', 'A', 'B', 0x0D, 0x0A, 0x1A};
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), bytes.begin()));
  EXPECT_EQ(bytes[8] | (bytes[9] << 8), kCtabMajorVersion);
}

TEST(CtabFormat, RealTableIsAFewKilobytes) {
  CTAB_REQUIRE_SHARED("data/bhuman2009-nao/coltable.c64");
  auto c64 = readFileBytes((test::sharedDir() / "data/bhuman2009-nao/coltable.c64").string());
  ASSERT_TRUE(c64.ok());
  auto doc = decodeC64(c64.value(), "coltable.c64");
  ASSERT_TRUE(doc.ok());
  const Bytes bytes = encodeCtab(doc.value());
  EXPECT_LT(bytes.size(), 8u * 1024) << "a 262,144-cell table should pack to a few KiB";
  EXPECT_EQ(decodeCtab(bytes, "t.ctab")->table, doc->table);
}

TEST(CtabFormat, EveryDamagedByteIsCaught) {
  TableDocument doc = sampleDocument(9);
  doc.table = ColorTable();
  doc.table.paint(Ycbcr{100, 100, 100}, 3, PaintOp::Add, 1);  // small, so every byte is tried
  const Bytes good = encodeCtab(doc);
  ASSERT_LT(good.size(), 2000u);
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (std::uint8_t flip : {0x01, 0x80, 0xff}) {
      Bytes bad = good;
      bad[i] ^= flip;
      EXPECT_FALSE(decodeCtab(bad, "t.ctab").ok()) << "byte " << i << " ^ " << int(flip);
    }
  }
}

TEST(CtabFormat, EachBadInputHasItsOwnMessage) {
  const Bytes good = encodeCtab(sampleDocument(1));
  EXPECT_EQ(decodeError({}), "t.ctab: file is empty");
  EXPECT_EQ(decodeError({'c', 't', 'a', 'b', ' ', '1'}),
            "t.ctab: not a Colortable Studio table (wrong magic number)");
  EXPECT_NE(decodeError(Bytes(good.begin(), good.begin() + 12)).find("truncated"),
            std::string::npos);
  for (std::size_t keep : {std::size_t{16}, std::size_t{100}, good.size() - 1}) {
    EXPECT_NE(decodeError(Bytes(good.begin(), good.begin() + static_cast<long>(keep)))
                  .find("t.ctab: truncated: " + std::to_string(keep) + " of"),
              std::string::npos)
        << keep;
  }
  Bytes newer = good;
  newer[8] = 2;
  EXPECT_NE(decodeError(newer).find("format version 2.0 is newer than this program reads"),
            std::string::npos);
  Bytes damaged = good;
  damaged[good.size() / 2] ^= 0x10;
  EXPECT_NE(decodeError(damaged).find("damaged: CRC-32 mismatch"), std::string::npos);
  Bytes longer = good;
  longer.push_back(0);
  EXPECT_NE(decodeError(longer).find("damaged"), std::string::npos);
}

TEST(CtabFormat, MoreThanEightClassesIsRejectedEvenWithAValidCrc) {
  Bytes bytes = encodeCtab(TableDocument{});
  // The class section follows the 16-byte header: tag, length, then the class count.
  ASSERT_EQ(std::string(bytes.begin() + 16, bytes.begin() + 20), "CLAS");
  bytes[24] = 9;
  restampCrc(bytes);
  EXPECT_EQ(decodeError(bytes), "t.ctab: declares 9 classes; at most 8 fit in a cell's byte");
}

TEST(CtabFormat, CellsWithUndefinedClassBitsAreRejected) {
  TableDocument doc;
  doc.classes = ClassSet::fromList("a,b").value();
  doc.table.setCell(77, 0x04);
  EXPECT_NE(decodeError(encodeCtab(doc)).find("cells use class bits class2 but only 2 classes"),
            std::string::npos);
}

TEST(CtabFormat, UnknownSectionsOfANewerMinorVersionAreSkipped) {
  const TableDocument doc = sampleDocument(4);
  const Bytes good = encodeCtab(doc);
  // Insert a section "XTRA" of 3 bytes right after the header and fix the size and CRC.
  Bytes bytes(good.begin(), good.begin() + 16);
  for (char c : std::string("XTRA"))
    bytes.push_back(static_cast<std::uint8_t>(c));
  for (std::uint8_t b : {3, 0, 0, 0, 7, 7, 7})
    bytes.push_back(b);
  bytes.insert(bytes.end(), good.begin() + 16, good.end());
  bytes[10] = 5;  // minor version 5
  const auto size = static_cast<std::uint32_t>(bytes.size());
  for (int i = 0; i < 4; ++i)
    bytes[12 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(size >> (8 * i));
  restampCrc(bytes);
  auto back = decodeCtab(bytes, "t.ctab");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->table, doc.table);
}

}  // namespace
}  // namespace ctab

namespace ctab {
namespace {

TableSet topAndBottom() {
  std::mt19937 rng(31);
  TableSet set;
  set.metadata = {{"venue", "RoboCup 2027"}};
  set.tables.push_back({"top", test::randomTable(rng, 7, true), {{"camera", "top"}}});
  set.tables.push_back({"bottom", test::randomTable(rng, 7, true), {{"camera", "bottom"}}});
  set.tables.push_back({"bottom-night", test::randomTable(rng, 7, false), {}});
  return set;
}

// The sections of a .ctab, walked as a version 1.0 reader walks them (tag, length,
// body), independently of the decoder.
std::vector<std::pair<std::string, Bytes>> sectionsOf(const Bytes& file) {
  std::vector<std::pair<std::string, Bytes>> out;
  std::size_t at = 16;
  while (at + 8 <= file.size() - 4) {
    const std::string tag(file.begin() + static_cast<long>(at),
                          file.begin() + static_cast<long>(at) + 4);
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i)
      length |= static_cast<std::uint32_t>(file[at + 4 + static_cast<std::size_t>(i)]) << (8 * i);
    out.emplace_back(tag, Bytes(file.begin() + static_cast<long>(at + 8),
                                file.begin() + static_cast<long>(at + 8 + length)));
    at += 8 + length;
    if (tag == "END ") break;
  }
  return out;
}

TEST(CtabFormat, ASetOfTablesRoundTripsWithItsNamesAndMetadata) {
  const TableSet set = topAndBottom();
  const Bytes bytes = encodeCtabSet(set);
  auto back = decodeCtabSet(bytes, "robot.ctab");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->classes, set.classes);
  EXPECT_EQ(back->metadata, set.metadata);
  ASSERT_EQ(back->tables.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back->tables[i].name, set.tables[i].name);
    EXPECT_EQ(back->tables[i].table, set.tables[i].table);
    EXPECT_EQ(back->tables[i].metadata, set.tables[i].metadata);
  }
  EXPECT_EQ(back->names(), "top, bottom, bottom-night");
  // One table's document: the set's classes, its cells, both metadata.
  const TableDocument bottom = documentOf(back.value(), 1);
  EXPECT_EQ(bottom.table, set.tables[1].table);
  EXPECT_EQ(bottom.metadata.at("camera"), "bottom");
  EXPECT_EQ(bottom.metadata.at("venue"), "RoboCup 2027");
}

TEST(CtabFormat, AVersionOneReaderFindsTheFirstTableWhereItLooks) {
  const TableSet set = topAndBottom();
  const Bytes bytes = encodeCtabSet(set);
  EXPECT_EQ(bytes[8], 1);   // major 1: readers of 1.x read it
  EXPECT_EQ(bytes[10], 1);  // minor 1: named tables
  std::vector<std::string> tags;
  Bytes cell;
  for (const auto& [tag, body] : sectionsOf(bytes)) {
    tags.push_back(tag);
    if (tag == "CELL") cell = body;
  }
  EXPECT_EQ(tags,
            (std::vector<std::string>{"CLAS", "META", "CELL", "TNAM", "TABL", "TABL", "END "}));
  // The CELL section a 1.0 reader decodes (it skips TNAM and TABL) is the first table.
  ASSERT_GT(cell.size(), 8u);
  std::vector<ClassBits> cells(kTableCells);
  uLongf length = static_cast<uLongf>(cells.size());
  ASSERT_EQ(
      ::uncompress(cells.data(), &length, cell.data() + 8, static_cast<uLong>(cell.size() - 8)),
      Z_OK);
  EXPECT_EQ(ColorTable(std::move(cells)), set.tables[0].table);
  // And one unnamed table is written exactly as version 1.0.
  const Bytes single = encodeCtab(documentOf(set, 0));
  EXPECT_EQ(single[10], 0);
  for (const auto& [tag, body] : sectionsOf(single))
    EXPECT_TRUE(tag != "TNAM" && tag != "TABL") << tag;
  auto first = decodeCtab(bytes, "robot.ctab");
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->table, set.tables[0].table);
}

TEST(CtabFormat, BadTableSetsAreRefusedWithOneLine) {
  TableSet twins = topAndBottom();
  twins.tables[1].name = "top";
  auto dup = decodeCtabSet(encodeCtabSet(twins), "t.ctab");
  ASSERT_FALSE(dup.ok());
  EXPECT_EQ(dup.error().message, "t.ctab: damaged: two tables are called 'top'");
  TableSet unnamed = topAndBottom();
  unnamed.tables[2].name = "";
  auto noName = decodeCtabSet(encodeCtabSet(unnamed), "t.ctab");
  ASSERT_FALSE(noName.ok());
  EXPECT_NE(noName.error().message.find("needs a name"), std::string::npos);
  TableSet wideBits = topAndBottom();
  (void)wideBits.tables[2].table.setCell(9, 0x80);  // bit 7: no eighth class
  auto bits = decodeCtabSet(encodeCtabSet(wideBits), "t.ctab");
  ASSERT_FALSE(bits.ok());
  EXPECT_NE(bits.error().message.find("cells of table bottom-night use class bits"),
            std::string::npos)
      << bits.error().message;
}

// What ctab info, convert and segment pick with --table: one table of a set by name,
// the first without one, and a one-line error naming the file otherwise.
TEST(CtabFormat, ATableOfASetIsPickedByName) {
  test::ScratchDir dir;
  const TableSet set = topAndBottom();
  const std::string robot = dir.file("robot.ctab");
  ASSERT_TRUE(saveTableSet(robot, set).ok());
  auto read = loadTableSet(robot);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(tableNamed(read.value(), "", robot)->table, set.tables[0].table);
  EXPECT_EQ(tableNamed(read.value(), "bottom", robot)->table, set.tables[1].table);
  // loadTable() picks the same table.
  LoadOptions bottom;
  bottom.table = "bottom";
  EXPECT_EQ(loadTable(robot, bottom)->table, set.tables[1].table);
  const auto missing = tableNamed(read.value(), "side", robot);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            robot + ": has no table 'side' (its tables: top, bottom, bottom-night)");
  const auto single = tableNamed(setOf(documentOf(set, 0)), "top", "one.c64");
  ASSERT_FALSE(single.ok());
  EXPECT_EQ(single.error().message,
            "one.c64: holds one table; a table name (top) picks one of a .ctab's");
  // Class names given for a set name every table's bits, or the set is refused.
  LoadOptions renamed;
  renamed.classes = ClassSet::fromList("a,b,c,d,e,f,g").value();
  auto relabelled = loadTableSet(robot, renamed);
  ASSERT_TRUE(relabelled.ok()) << relabelled.error().message;
  EXPECT_EQ(relabelled->classes.at(0).name, "a");
  EXPECT_EQ(relabelled->tables.size(), 3u);
  LoadOptions tooFew;
  tooFew.classes = ClassSet::fromList("a").value();
  const auto refused = loadTableSet(robot, tooFew);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find(robot + ": cells use class bits"), std::string::npos)
      << refused.error().message;
}

// Issue 22: the calibrate mode's clicks are part of the document, in an SMPL section
// (minor version 2) that older readers skip; a file without clicks is as before.
TEST(CtabFormat, ClicksRoundTripInTheirOwnSection) {
  TableSet set;
  set.tables.push_back({"top", ColorTable(), {}, {}});
  set.tables.push_back({"bottom", ColorTable(), {}, {}});
  const Bytes plain = encodeCtabSet(set);
  EXPECT_EQ(plain[10], 1);  // named tables, no clicks: 1.1
  set.tables[1].clicks.push_back({"frames/a.png", 10.5, 20.25, 3, 0, {{100, 120, 140}, {101, 121, 141}}});
  set.tables[1].clicks.push_back({"frames/b.png", 1, 2, 5, -1, {{30, 128, 128}}});
  set.tables[0].clicks.push_back({"top.png", 7, 8, 0, 6, {}});
  const Bytes withClicks = encodeCtabSet(set);
  EXPECT_EQ(withClicks[10], 2);
  auto back = decodeCtabSet(withClicks, "t.ctab");
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->tables.size(), 2u);
  EXPECT_TRUE(back->tables[0].clicks == set.tables[0].clicks);
  EXPECT_TRUE(back->tables[1].clicks == set.tables[1].clicks);
  EXPECT_EQ(back->tables[1].clicks[1].classBit, -1);
  // documentOf carries a table's clicks; the first table is where a 1.0 reader looks.
  EXPECT_TRUE(documentOf(back.value(), 1).clicks == set.tables[1].clicks);
  // A click of a class the file does not have is damage, named.
  TableSet wrong = set;
  wrong.classes = ClassSet::fromList("orange").value();
  wrong.tables[0].clicks[0].classBit = 0;
  Bytes damaged = encodeCtabSet(wrong);
  const std::string json = "\"class\":\"orange\"";
  const std::string text(damaged.begin(), damaged.end());
  const auto at = text.find(json);
  ASSERT_NE(at, std::string::npos);
  damaged[at + 9] = 'X';  // "Xrange"
  restampCrc(damaged);
  auto refused = decodeCtabSet(damaged, "t.ctab");
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("t.ctab: damaged: click 0 (SMPL): class 'Xrange'"),
            std::string::npos)
      << refused.error().message;
}

}  // namespace
}  // namespace ctab
