#include <gtest/gtest.h>

#include "ctab/class_set.h"

namespace ctab {
namespace {

TEST(ClassSet, DefaultsAreThePapersClassesInBitOrder) {
  const ClassSet set = ClassSet::defaults();
  const std::vector<std::string> expected = {"orange", "yellow", "skyblue", "red",
                                             "blue",   "green",  "white"};
  ASSERT_EQ(set.size(), 7);
  for (int i = 0; i < set.size(); ++i)
    EXPECT_EQ(set.at(i).name, expected[i]) << i;
  EXPECT_EQ(set.validBits(), 0x7f);
}

TEST(ClassSet, BhumanSetMapsValueCToBitCMinusOne) {
  const ClassSet set = ClassSet::bhuman();
  ASSERT_EQ(set.size(), 8);
  EXPECT_EQ(*set.indexOf("orange"), 0);  // B-Human value 1
  EXPECT_EQ(*set.indexOf("blue"), 2);    // value 3, the sky-blue goal
  EXPECT_EQ(*set.indexOf("green"), 4);   // value 5
  EXPECT_EQ(*set.indexOf("robotBlue"), 7);
}

TEST(ClassSet, DescribeAndParseAmbiguousSets) {
  const ClassSet set = ClassSet::defaults();
  EXPECT_EQ(set.describe(0), "none");
  EXPECT_EQ(set.describe(0x01), "orange");
  EXPECT_EQ(set.describe(0x09), "orange|red");
  EXPECT_EQ(set.describe(0x80), "class7");
  EXPECT_EQ(set.parse("red|orange").value(), 0x09);
  EXPECT_EQ(set.parse(" orange | red ").value(), 0x09);
  EXPECT_EQ(set.parse("none").value(), 0);
  for (int bits = 0; bits < 128; ++bits)
    EXPECT_EQ(set.parse(set.describe(static_cast<ClassBits>(bits))).value(), bits);
  EXPECT_FALSE(set.parse("purple").ok());
  EXPECT_NE(set.parse("red|purple").error().message.find("purple"), std::string::npos);
}

TEST(ClassSet, RejectsBadNamesDuplicatesAndANinthClass) {
  EXPECT_FALSE(ClassSet::fromNames({"a", "a"}).ok());
  EXPECT_FALSE(ClassSet::fromNames({"red|orange"}).ok());
  EXPECT_FALSE(ClassSet::fromNames({""}).ok());
  EXPECT_FALSE(ClassSet::fromNames({"none"}).ok());
  EXPECT_FALSE(ClassSet::fromNames({std::string(33, 'x')}).ok());
  auto nine = ClassSet::fromList("a,b,c,d,e,f,g,h,i");
  ASSERT_FALSE(nine.ok());
  EXPECT_NE(nine.error().message.find("at most 8"), std::string::npos);
  ClassSet eight = ClassSet::fromList("a,b,c,d,e,f,g,h").value();
  EXPECT_EQ(eight.size(), 8);
  EXPECT_EQ(eight.validBits(), 0xff);
  EXPECT_FALSE(eight.add({"i", {}}).ok());
}

TEST(ClassSet, FromListTrimsAndKeepsOrder) {
  const ClassSet set = ClassSet::fromList("ball, field ,line").value();
  ASSERT_EQ(set.size(), 3);
  EXPECT_EQ(set.at(1).name, "field");
  // Unknown names get distinct palette colours, known names their usual ones.
  EXPECT_NE(set.at(0).color, set.at(1).color);
  EXPECT_EQ(ClassSet::fromList("orange").value().at(0).color, (Rgb{255, 128, 0}));
}

TEST(ClassSet, DisplayColourOfAnAmbiguousSetIsTheMembersMean) {
  const ClassSet set = ClassSet::fromNames({"white", "black"}).value();
  EXPECT_EQ(set.displayColor(0), (Rgb{0, 0, 0}));
  EXPECT_EQ(set.displayColor(1), (Rgb{255, 255, 255}));
  EXPECT_EQ(set.displayColor(3), (Rgb{147, 147, 147}));  // (255 + 40) / 2
}

TEST(ClassSet, HexColours) {
  EXPECT_EQ(toHex({255, 128, 0}), "#ff8000");
  EXPECT_EQ(parseHexColor("#FF8000"), (Rgb{255, 128, 0}));
  EXPECT_EQ(parseHexColor("00ff10"), (Rgb{0, 255, 16}));
  EXPECT_FALSE(parseHexColor("#ff80"));
  EXPECT_FALSE(parseHexColor("#gg8000"));
}

}  // namespace
}  // namespace ctab
