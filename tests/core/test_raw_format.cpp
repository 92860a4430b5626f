#include <gtest/gtest.h>

#include "ctab/formats/raw_format.h"

#include "test_support.h"

namespace ctab {
namespace {

TEST(RawFormat, RoundTripKeepsEveryCell) {
  std::mt19937 rng(8);
  const ColorTable table = test::randomTable(rng, 8, true);
  const Bytes bytes = encodeRaw(table);
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(kTableCells));
  auto back = decodeRaw(bytes, "t.raw", ClassSet::fromList("a,b,c,d,e,f,g,h").value());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->table, table);
  EXPECT_EQ(back->classes.at(7).name, "h");
}

TEST(RawFormat, WrongSizeAndUnnamedBitsAreErrors) {
  EXPECT_EQ(decodeRaw({}, "t.raw", ClassSet::defaults()).error().message, "t.raw: file is empty");
  EXPECT_EQ(decodeRaw(Bytes(1000), "t.raw", ClassSet::defaults()).error().message,
            "t.raw: is 1000 bytes; a raw table has exactly 262144 (one byte per cell)");
  Bytes bytes(kTableCells, 0);
  bytes[3] = 0x80;
  const auto err = decodeRaw(bytes, "t.raw", ClassSet::defaults()).error().message;
  EXPECT_NE(err.find("class7"), std::string::npos);
  EXPECT_NE(err.find("--classes"), std::string::npos);
}

}  // namespace
}  // namespace ctab
