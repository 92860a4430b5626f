// The editor's calibration clicks in the core (issue 22): their colours as samples,
// the marker a right-click removes, and Accept's merge into the table, each against
// cases worked by hand.
#include <gtest/gtest.h>
#include <random>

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

// The preview before a click: the pixels it tints are exactly those whose class a
// rebuild with the click changes, in the calibration alone and merged into a table.
TEST(ClickSamples, AClicksEffectIsThePixelsARebuildChanges) {
  std::mt19937 rng(2929);
  YcbcrImage frame{64, 48, {}};
  for (int i = 0; i < 64 * 48; ++i) {  // a few colour patches, as a scene has
    const int patch = (i % 64) / 16 + 4 * ((i / 64) / 24);
    frame.pixels.push_back(std::uint8_t(40 + patch * 20 + int(rng() % 8)));
    frame.pixels.push_back(std::uint8_t(60 + (patch * 37) % 120 + int(rng() % 8)));
    frame.pixels.push_back(std::uint8_t(80 + (patch * 53) % 120 + int(rng() % 8)));
  }
  const ImageView view = frame.view();
  ColorTable table;
  table.paint(Ycbcr{120, 100, 140}, 6, PaintOp::SetExclusive, ClassBits(0x10));
  for (int round = 0; round < 12; ++round) {
    std::vector<ColourSample> samples, click;
    for (int i = 0; i < 20; ++i) {
      const int x = int(rng() % 64), y = int(rng() % 48);
      std::uint8_t p[3];
      pixelAt(view, x, y, p);
      samples.push_back({Ycbcr{p[0], p[1], p[2]}, int(rng() % 3)});
    }
    const int cls = round % 4 == 3 ? kNoClass : int(rng() % 3);
    for (int k = 0; k < 6; ++k) {
      std::uint8_t p[3];
      pixelAt(view, int(rng() % 64), int(rng() % 48), p);
      click.push_back({Ycbcr{p[0], p[1], p[2]}, cls});
    }
    const AutocalOptions options;
    const Autocalibration calibration(samples, options);
    std::vector<ColourSample> all = samples;
    all.insert(all.end(), click.begin(), click.end());
    const bool merge = round % 2 == 1;
    const ColorTable shown = merge ? mergeCalibration(calibration.table(), table) : calibration.table();
    const ColorTable after = merge ? mergeCalibration(autocalibrate(all, options), table)
                                   : autocalibrate(all, options);
    const ClickEffect effect = clickEffect(calibration, merge ? &table : nullptr, click, view);
    std::size_t cells = 0;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) cells += shown.cell(i) != after.cell(i);
    EXPECT_EQ(effect.cells.size(), cells) << "round " << round;
    PixelMask expected(0, 0, 64, 48);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        std::uint8_t p[3];
        pixelAt(view, x, y, p);
        if (shown.classify(p[0], p[1], p[2]) != after.classify(p[0], p[1], p[2])) expected.insert(x, y);
      }
    EXPECT_TRUE(effect.pixels == expected) << "round " << round;
    EXPECT_EQ(effect.framePixels, std::size_t(64 * 48));
  }
}

// A click finds its frame by path, else (a moved folder) by name among the open ones.
TEST(ClickSamples, AClickIsOnItsFrameByPathElseByName) {
  const std::vector<std::string> open = {"/b/x/f.png", "/b/y/f.png", "/b/g.png"};
  EXPECT_TRUE(clickIsOn("/b/g.png", "/b/g.png", open));
  EXPECT_TRUE(clickIsOn("/a/f.png", "/b/x/f.png", open));   // moved: the first of its name
  EXPECT_FALSE(clickIsOn("/a/f.png", "/b/y/f.png", open));  // one frame per click
  EXPECT_FALSE(clickIsOn("/b/y/f.png", "/b/x/f.png", open));  // its own frame is open
  EXPECT_FALSE(clickIsOn("/a/h.png", "/b/g.png", open));
  EXPECT_TRUE(clickFrameIsOpen("/a/f.png", open));
  EXPECT_FALSE(clickFrameIsOpen("/a/h.png", open));
  const std::vector<CalibrationClick> clicks = {clickOn("/a/f.png", 10, 10, 0),
                                                clickOn("/b/y/f.png", 11, 11, 0)};
  EXPECT_EQ(nearestClick(clicks, "/b/x/f.png", 12, 12, 5, open), std::optional<std::size_t>(0));
  EXPECT_EQ(nearestClick(clicks, "/b/y/f.png", 12, 12, 5, open), std::optional<std::size_t>(1));
}

}  // namespace
}  // namespace ctab::test
