// The editor's calibration clicks in the core (issue 22): their colours as samples,
// the marker a right-click removes, and Accept's merge into the table, each against
// cases worked by hand.
#include <gtest/gtest.h>

#include "ctab/click_samples.h"

namespace ctab::test {
namespace {

CalibrationClick clickOn(const std::string& frame, double x, double y, int classBit,
                         std::vector<Ycbcr> colours = {}) {
  CalibrationClick c;
  c.frame = frame;
  c.x = x;
  c.y = y;
  c.classBit = classBit;
  c.colours = std::move(colours);
  return c;
}

TEST(ClickSamples, EveryColourOfEveryClickIsASampleOfItsClass) {
  const std::vector<CalibrationClick> clicks = {
      clickOn("a.png", 1, 1, 0, {{10, 20, 30}, {11, 21, 31}}),
      clickOn("b.png", 2, 2, kNoClass, {{200, 128, 128}})};
  const std::vector<ColourSample> samples = samplesOfClicks(clicks);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0].classBit, 0);
  EXPECT_EQ(samples[1].colour.cb, 21);
  EXPECT_EQ(samples[2].classBit, kNoClass);
  EXPECT_EQ(samples[2].colour.y, 200);
}

TEST(ClickSamples, TheNearestClickOnTheFrameWithinReach) {
  const std::vector<CalibrationClick> clicks = {
      clickOn("a.png", 10, 10, 0), clickOn("b.png", 12, 10, 1), clickOn("a.png", 14, 10, 2)};
  // (13, 10): b.png's click is nearer but on another frame; a.png's at 14 wins over 10.
  EXPECT_EQ(nearestClick(clicks, "a.png", 13, 10, 5), std::optional<std::size_t>(2));
  EXPECT_EQ(nearestClick(clicks, "a.png", 11, 10, 5), std::optional<std::size_t>(0));
  EXPECT_EQ(nearestClick(clicks, "b.png", 12, 13, 3), std::optional<std::size_t>(1));
  EXPECT_FALSE(nearestClick(clicks, "b.png", 12, 13, 2.9));  // just out of reach
  EXPECT_FALSE(nearestClick(clicks, "c.png", 10, 10, 100));
}

TEST(ClickSamples, AMergeKeepsTheTablesCellsOnlyWhereTheCalibrationLeavesNone) {
  std::vector<ClassBits> calibrated(std::size_t(kTableCells), 0), own(std::size_t(kTableCells), 0);
  calibrated[5] = 0b001;  // calibrated over an empty cell
  calibrated[6] = 0b010;  // calibrated over the table's own class: the calibration wins
  own[6] = 0b100;
  own[7] = 0b1000;  // left empty by the calibration: the table's stays
  const ColorTable merged = mergeCalibration(ColorTable(calibrated), ColorTable(own));
  EXPECT_EQ(merged.cell(5), 0b001);
  EXPECT_EQ(merged.cell(6), 0b010);
  EXPECT_EQ(merged.cell(7), 0b1000);
  EXPECT_EQ(merged.cell(8), 0);
  EXPECT_EQ(computeStats(merged).none, kTableCells - 3);
}

}  // namespace
}  // namespace ctab::test
