#include <gtest/gtest.h>

#include "ctab/table_learning.h"

namespace ctab {
namespace {

constexpr ClassBits O = 1, R = 8, G = 32;

// An image of n pixels of one colour, labelled with the given sequence of labels.
void addColour(ColourStatistics& stats, std::uint8_t y, std::uint8_t cb, std::uint8_t cr,
               const std::vector<ClassBits>& labels) {
  YcbcrImage img;
  img.width = static_cast<int>(labels.size());
  img.height = 1;
  for (std::size_t i = 0; i < labels.size(); ++i)
    img.pixels.insert(img.pixels.end(), {y, cb, cr});
  ClassImage truth(img.width, 1);
  truth.pixels = labels;
  ASSERT_TRUE(stats.add(img.view(), truth).ok());
}

std::vector<ClassBits> repeat(ClassBits v, int n) {
  return std::vector<ClassBits>(static_cast<std::size_t>(n), v);
}

std::vector<ClassBits> concat(std::vector<ClassBits> a, const std::vector<ClassBits>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(TableLearning, DominantSharedAndRareColours) {
  ColourStatistics stats;
  addColour(stats, 100, 80, 200, concat(repeat(O, 9), repeat(R, 1)));   // 90% orange
  addColour(stats, 60, 110, 210, concat(repeat(O, 5), repeat(R, 5)));   // shared: orange|red
  addColour(stats, 30, 30, 30, repeat(G, 2));                           // rare: stays none
  addColour(stats, 200, 128, 128, concat(repeat(0, 9), repeat(G, 1)));  // mostly unlabelled
  addColour(stats, 150, 100, 100, concat(concat(repeat(O, 6), repeat(R, 3)), repeat(G, 1)));
  LearnOptions options;
  options.fill = 0;
  const ColorTable t = stats.learn(options);
  EXPECT_EQ(t.classify(100, 80, 200), O);
  EXPECT_EQ(t.classify(60, 110, 210), O | R);
  EXPECT_EQ(t.classify(30, 30, 30), 0);
  EXPECT_EQ(t.classify(200, 128, 128), 0);
  EXPECT_EQ(t.classify(150, 100, 100), O | R);  // 60% and 30%: green's 10% is not significant
  EXPECT_EQ(computeStats(t).none, static_cast<std::uint32_t>(kTableCells - 3));
  options.minCount = 1;
  EXPECT_EQ(stats.learn(options).classify(30, 30, 30), G);
}

TEST(TableLearning, FillReachesOnlyUnseenNeighbours) {
  ColourStatistics stats;
  addColour(stats, 100, 100, 100, repeat(G, 5));
  addColour(stats, 104, 100, 100, repeat(0, 5));  // seen, unlabelled: the next cell up in Y
  LearnOptions options;
  options.fill = 1;
  const ColorTable t = stats.learn(options);
  EXPECT_EQ(t.classify(96, 100, 100), G);   // unseen neighbour: filled
  EXPECT_EQ(t.classify(100, 104, 104), G);  // diagonal neighbour too
  EXPECT_EQ(t.classify(104, 100, 100), 0);  // seen as unlabelled: kept none
  EXPECT_EQ(t.classify(100, 108, 100), 0);  // two cells away: one round does not reach
  EXPECT_EQ(computeStats(t).exact[5],
            1u + 26u - 1u);  // the cell and its neighbours, less the seen one
  options.fill = 2;
  EXPECT_EQ(stats.learn(options).classify(100, 108, 100), G);
}

TEST(TableLearning, OptionsAndSizesAreChecked) {
  LearnOptions bad;
  bad.dominantShare = 0.1;
  EXPECT_FALSE(validate(bad).ok());
  bad = {};
  bad.minCount = 0;
  EXPECT_FALSE(validate(bad).ok());
  ColourStatistics stats;
  YcbcrImage img;
  img.width = 2;
  img.height = 1;
  img.pixels.assign(6, 0);
  EXPECT_FALSE(stats.add(img.view(), ClassImage(3, 1)).ok());
}

}  // namespace
}  // namespace ctab
