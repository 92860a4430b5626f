#include <gtest/gtest.h>
#include <zlib.h>

#include "ctab/formats/c64_format.h"
#include "ctab/formats/ctab_format.h"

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
