#include <gtest/gtest.h>

#include "ctab/evaluation.h"
#include "ctab/image_io.h"

#include "test_support.h"

namespace ctab {
namespace {

constexpr ClassBits O = 1, G = 32, W = 64;

ClassImage imageOf(const std::vector<std::vector<ClassBits>>& rows) {
  ClassImage img(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      img.at(x, y) = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
  return img;
}

TEST(Evaluation, PixelScoresPerClass) {
  const ClassImage truth = imageOf({{O, O, G, G}, {G, G, G, W}});
  const ClassImage predicted = imageOf({{O, 0, G, O}, {G, G, O | G, W}});
  Evaluation e;
  e.add(predicted, truth, {}, -1);
  const ClassScore& orange = e.perClass[0];
  EXPECT_EQ(orange.truePositives, 1u);
  EXPECT_EQ(orange.falsePositives, 1u);  // (3, 0) is green
  EXPECT_EQ(orange.falseNegatives, 1u);  // (1, 0) left none
  EXPECT_DOUBLE_EQ(orange.precision(), 0.5);
  EXPECT_DOUBLE_EQ(orange.iou(), 1.0 / 3);
  const ClassScore& green = e.perClass[5];
  EXPECT_EQ(green.truePositives, 3u);
  EXPECT_EQ(green.falseNegatives, 2u);  // an ambiguous prediction matches no class
  EXPECT_DOUBLE_EQ(green.recall(), 0.6);
  EXPECT_EQ(e.correct, 5u);
  EXPECT_EQ(e.pixels, 8u);
  EXPECT_DOUBLE_EQ(e.meanIou(), (1.0 / 3 + 3.0 / 5 + 1.0) / 3);
}

TEST(Evaluation, BallFoundWhenTheLargestBallBlobLiesOnIt) {
  ClassImage truth(20, 10), predicted(20, 10);
  for (int y = 2; y <= 4; ++y)
    for (int x = 5; x <= 7; ++x)
      truth.at(x, y) = O;  // centre (6, 3)
  Blob onBall;
  onBall.cls = O;
  onBall.area = 9;
  onBall.cx = 6.5;
  onBall.cy = 3;
  Blob smallElsewhere = onBall;
  smallElsewhere.area = 2;
  smallElsewhere.cx = 15;
  Evaluation e;
  e.add(predicted, truth, {smallElsewhere, onBall}, 0);
  EXPECT_EQ(e.ball.framesWithBall, 1);
  EXPECT_EQ(e.ball.found, 1);
  EXPECT_DOUBLE_EQ(e.ball.meanError(), 0.5);
  Blob bigElsewhere = smallElsewhere;
  bigElsewhere.area = 20;
  e.add(predicted, truth, {onBall, bigElsewhere}, 0);  // the detector would pick the wrong one
  EXPECT_EQ(e.ball.framesWithBall, 2);
  EXPECT_EQ(e.ball.found, 1);
  e.add(predicted, ClassImage(20, 10), {onBall}, 0);  // no ball in truth
  EXPECT_EQ(e.ball.falseAlarms, 1);
}

TEST(TruthMapping, ParsesValuesAndSuffixAndMapsImages) {
  const auto m =
      TruthMapping::parse("# TORSO-21\nsuffix _1 _0\n0 none\n127 white\n254 green\n255 green\n",
                          "t.map", ClassSet::defaults());
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->truthStem("segmentation_3_1"), "segmentation_3_0");
  EXPECT_EQ(m->truthStem("other"), "other");
  ClassImage labels = imageOf({{0, 127, 254, 255}});
  ASSERT_TRUE(m->apply(labels, "x.png").ok());
  EXPECT_EQ(labels, imageOf({{0, W, G, G}}));
  ClassImage odd = imageOf({{0, 13}});
  EXPECT_EQ(m->apply(odd, "x.png").error().message,
            "x.png: label value 13 at (1, 0) is not in the mapping");
}

TEST(TruthMapping, BadLinesNameFileAndLine) {
  const ClassSet classes = ClassSet::defaults();
  EXPECT_EQ(TruthMapping::parse("0 none\n300 white\n", "t.map", classes).error().message,
            "t.map:2: label value '300' is not 0..255");
  EXPECT_EQ(TruthMapping::parse("7 purple\n", "t.map", classes).error().message,
            "t.map:1: unknown class 'purple'");
  EXPECT_EQ(TruthMapping::parse("suffix _1\n", "t.map", classes).error().message,
            "t.map:1: expected 'suffix FROM TO'");
  EXPECT_EQ(TruthMapping::parse("# nothing\n", "t.map", classes).error().message,
            "t.map: maps no label values");
}

TEST(TruthLoading, FindsPgmOrPngAndReportsMissingTruth) {
  test::ScratchDir dir;
  ClassImage labels = imageOf({{O, G}, {W, 0}});
  ASSERT_TRUE(writePgm(dir.file("a.pgm"), labels).ok());
  auto a = loadTruth(dir.path().string(), "a", std::nullopt);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a.value(), labels);
  auto missing = loadTruth(dir.path().string(), "b", std::nullopt);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("b.pgm: no such truth file"), std::string::npos);
  test::writeBytes(dir.file("c.pgm"),
                   {'P', '5', '\n', '4', ' ', '4', '\n', '2', '5', '5', '\n', 1});
  EXPECT_NE(loadTruth(dir.path().string(), "c", std::nullopt).error().message.find("truncated PGM"),
            std::string::npos);
}

}  // namespace
}  // namespace ctab
