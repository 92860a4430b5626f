#include <gtest/gtest.h>

#include "ctab/formats/cdt_format.h"

#include "test_support.h"

namespace ctab {
namespace {

std::string errorOf(const std::string& text) {
  auto parsed = parseCdt(text, "t.cdt");
  return parsed.ok() ? "" : parsed.error().message;
}

TEST(CdtFormat, RoundTripKeepsEveryRectangleClassAndMetadata) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> byte(0, 255), skip(0, 2);
  CdtDocument doc{ColorDetectionTable(ClassSet::fromList("ball,field,line-white").value()),
                  {{"venue", "Eindhoven 2026, field A"}, {"author", "me"}}};
  for (int c = 0; c < 3; ++c)
    for (int level = 0; level < kCdtLevels; ++level) {
      if (skip(rng) == 0) continue;
      int a = byte(rng), b = byte(rng), d = byte(rng), e = byte(rng);
      if (a > b) std::swap(a, b);
      if (d > e) std::swap(d, e);
      doc.cdt.setRect(c, level,
                      CdtRect{static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b),
                              static_cast<std::uint8_t>(d), static_cast<std::uint8_t>(e)});
    }
  // Equal neighbouring levels are written as one range line and read back as such.
  for (int level = 20; level <= 25; ++level)
    doc.cdt.setRect(0, level, CdtRect{1, 2, 3, 4});
  const std::string text = formatCdt(doc);
  EXPECT_NE(text.find("rect ball 20-25 1 2 3 4"), std::string::npos) << text;
  auto parsed = parseCdt(text, "t.cdt");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_TRUE(parsed->cdt == doc.cdt);
  EXPECT_EQ(parsed->metadata, doc.metadata);
}

TEST(CdtFormat, HandWrittenFileWithCommentsAndCrLf) {
  const std::string text =
      "# my table\r\ncdt 1\r\nclass orange #ff8000\r\n\r\n  rect orange 4-6 60 110 160 220 \r\n";
  auto parsed = parseCdt(text, "t.cdt");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(*parsed->cdt.rect(0, 5), (CdtRect{60, 110, 160, 220}));
  EXPECT_FALSE(parsed->cdt.rect(0, 7));
}

TEST(CdtFormat, MetadataKeysThatAppearInTheKeyword) {
  auto parsed = parseCdt("cdt 1\nmeta eta  two words \nmeta a b\n", "t.cdt");
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(parsed->metadata.at("eta"), "two words ");
  EXPECT_EQ(parsed->metadata.at("a"), "b");
}

TEST(CdtFormat, ErrorsNameTheFileTheLineAndTheProblem) {
  EXPECT_EQ(errorOf(""), "t.cdt: file is empty");
  EXPECT_NE(errorOf("hello\n").find("t.cdt:1: not a colour detection table"), std::string::npos);
  EXPECT_NE(errorOf("cdt 2\n").find("t.cdt:1: format version 2 is newer"), std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nrect orange 0 1 2 3 4\n").find("t.cdt:2: unknown class 'orange'"),
            std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nclass a #ff0000\nrect a 32 1 2 3 4\n").find("t.cdt:3: level '32'"),
            std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nclass a #ff0000\nrect a 3 1 256 3 4\n").find("t.cdt:3: bound '256'"),
            std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nclass a #ff0000\nrect a 3 9 2 3 4\n").find("minimum above"),
            std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nclass a #ff0000\nrect a 3 1 2 3 4\nrect a 1-4 1 2 3 4\n")
                .find("t.cdt:4: class 'a' has a second rectangle at level 3"),
            std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nclass a #zz0000\n").find("#rrggbb"), std::string::npos);
  std::string nine = "cdt 1\n";
  for (char c = 'a'; c <= 'i'; ++c)
    nine += std::string("class ") + c + " #000000\n";
  EXPECT_NE(errorOf(nine).find("t.cdt:10: more than 8 classes"), std::string::npos);
  EXPECT_NE(errorOf("cdt 1\nbogus\n").find("unknown keyword 'bogus'"), std::string::npos);
}

}  // namespace
}  // namespace ctab
