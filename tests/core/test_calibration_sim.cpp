// The simulated user of strokes-to-calibrate (issue 22): each method's stroke does what
// its description says on tiny cases worked by hand; the next stroke goes to the
// innermost pixel of the largest wrong region; the runs are deterministic.
#include <cmath>
#include <gtest/gtest.h>

#include "ctab/autocalibration.h"
#include "ctab/brush_sampling.h"
#include "ctab/calibration_sim.h"
#include "ctab/click_samples.h"
#include "ctab/image_io.h"

namespace ctab::test {
namespace {

// A frame of one colour.
YcbcrImage flat(int w, int h, Ycbcr c) {
  YcbcrImage image;
  image.width = w;
  image.height = h;
  for (int i = 0; i < w * h; ++i) image.pixels.insert(image.pixels.end(), {c.y, c.cb, c.cr});
  return image;
}

std::unique_ptr<CalibrationMethod> method(CalibrationStrategy s) {
  return makeCalibrationMethod(s, SimOptions{});
}

TEST(CalibrationSim, OurBrushesAddOrReplaceTheDabsColoursWithTheColourRadius) {
  const Ycbcr colour{100, 150, 80};
  const YcbcrImage image = flat(9, 9, colour);
  const CellCoord c = cellCoord(cellIndex(colour.y, colour.cb, colour.cr));
  for (CalibrationStrategy s :
       {CalibrationStrategy::Ambiguous, CalibrationStrategy::Plain, CalibrationStrategy::ModeFilter}) {
    auto m = method(s);
    m->stroke(image.view(), 4, 4, 0);  // orange
    m->stroke(image.view(), 4, 4, 3);  // then red on the same colours
    const ClassBits expected = s == CalibrationStrategy::Ambiguous ? ClassBits(0x09) : ClassBits(0x08);
    EXPECT_EQ(m->table().cell(c), expected) << strategyName(s);
    EXPECT_EQ(m->table().cell(CellCoord{c.y + 1, c.cb - 1, c.cr + 1}), expected);  // radius 1
    EXPECT_EQ(m->table().cell(CellCoord{c.y + 2, c.cb, c.cr}), ClassBits(0));
    m->stroke(image.view(), 4, 4, kNoClass);  // the eraser
    EXPECT_EQ(m->table().cell(c), ClassBits(0));
  }
  EXPECT_EQ(method(CalibrationStrategy::Ambiguous)->mode(), SegmentationMode::Ambiguous);
  EXPECT_EQ(method(CalibrationStrategy::Plain)->mode(), SegmentationMode::Plain);
  EXPECT_EQ(method(CalibrationStrategy::ModeFilter)->mode(), SegmentationMode::ModeFilter);
}

TEST(CalibrationSim, AutocalIsTheFirstTableOfTheDabsSamples) {
  YcbcrImage image = flat(12, 12, Ycbcr{100, 150, 80});
  for (int i = 0; i < 36; ++i) {  // the left half another colour
    const int x = i % 6, y = i / 6;
    std::uint8_t* p = &image.pixels[std::size_t(y * 12 + x) * 3];
    p[0] = 160, p[1] = 90, p[2] = 140;
  }
  auto m = method(CalibrationStrategy::Autocal);
  m->stroke(image.view(), 9, 9, 5);
  m->stroke(image.view(), 2, 2, 6);
  std::vector<ColourSample> samples;
  DabOptions dab;
  for (auto [x, y, cls] : {std::tuple{9, 9, 5}, std::tuple{2, 2, 6}}) {
    const auto s = colourSamplesOf(image.view(), selectDab(image.view(), x + 0.5, y + 0.5, dab), cls);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  EXPECT_TRUE(m->table() == autocalibrate(samples, AutocalOptions{}));
  EXPECT_EQ(m->table().classify(100, 150, 80), ClassBits(1u << 5));
}

TEST(CalibrationSim, SslVisionScoresCellsByDistanceAndHue) {
  // A sample at Y 100, Cb 167, Cr 127 (hue along +Cb). maxDistance 3000: at the same
  // hue the reach is sqrt(3000 + 1500), about 67 u; a cell of the opposite hue is out.
  const YcbcrImage image = flat(3, 3, Ycbcr{100, 167, 127});
  auto m = method(CalibrationStrategy::SslVision);
  m->stroke(image.view(), 1, 1, 2);
  // The cell whose lower corner is (100, 168, 128): same hue, a few units away.
  EXPECT_EQ(m->table().cell(CellCoord{25, 42, 32}), ClassBits(1u << 2));
  // Same hue, Y 60 u away (corner Y 160): 3600 - 1500 = 2100 < 3000, in.
  EXPECT_EQ(m->table().cell(CellCoord{40, 42, 32}), ClassBits(1u << 2));
  // Same hue, Y 72 u away (corner Y 172): 5184 - 1500 > 3000, out.
  EXPECT_EQ(m->table().cell(CellCoord{43, 42, 32}), ClassBits(0));
  // The opposite hue (Cb below 127), near in Y: a penalty, out.
  EXPECT_EQ(m->table().cell(CellCoord{25, 28, 32}), ClassBits(0));
  // A sample on the grey axis has no hue and never wins.
  auto grey = method(CalibrationStrategy::SslVision);
  grey->stroke(flat(3, 3, Ycbcr{100, 127, 127}).view(), 1, 1, 2);
  EXPECT_TRUE(grey->table() == ColorTable());
}

TEST(CalibrationSim, RunswiftSumsEllipsoidsAndTakesTheArgmax) {
  const YcbcrImage a = flat(3, 3, Ycbcr{100, 100, 100}), b = flat(3, 3, Ycbcr{100, 132, 100});
  auto m = method(CalibrationStrategy::Runswift);
  m->stroke(a.view(), 1, 1, 1);  // cell (25, 25, 25)
  EXPECT_EQ(m->table().cell(CellCoord{25, 25, 25}), ClassBits(1u << 1));
  EXPECT_EQ(m->table().cell(CellCoord{30, 25, 25}), ClassBits(1u << 1));  // 5 in Y: q = 1
  EXPECT_EQ(m->table().cell(CellCoord{31, 25, 25}), ClassBits(0));        // beyond the bump
  EXPECT_EQ(m->table().cell(CellCoord{25, 35, 25}), ClassBits(1u << 1));  // 10 in Cb
  EXPECT_EQ(m->table().cell(CellCoord{25, 36, 25}), ClassBits(0));
  // Another class 8 cells away in Cb: the cells nearer it are its (argmax).
  m->stroke(b.view(), 1, 1, 4);  // cell (25, 33, 25)
  EXPECT_EQ(m->table().cell(CellCoord{25, 28, 25}), ClassBits(1u << 1));
  EXPECT_EQ(m->table().cell(CellCoord{25, 30, 25}), ClassBits(1u << 4));
}

TEST(CalibrationSim, Bhuman2009ReplacesACubeOfTwoCells) {
  const YcbcrImage image = flat(3, 3, Ycbcr{100, 100, 100});
  auto m = method(CalibrationStrategy::Bhuman2009);
  m->stroke(image.view(), 1, 1, 0);
  m->stroke(image.view(), 1, 1, 4);  // replace, not add
  EXPECT_EQ(m->table().cell(CellCoord{27, 23, 27}), ClassBits(1u << 4));
  EXPECT_EQ(m->table().cell(CellCoord{28, 25, 25}), ClassBits(0));
  EXPECT_EQ(computeStats(m->table()).none, std::uint32_t(kTableCells - 125));
}

TEST(CalibrationSim, TheNextStrokeIsTheInnermostPixelOfTheLargestWrongRegion) {
  // Truth: a 5x5 block of green (bit 5) and a 2x2 block of orange; nothing predicted.
  ClassImage truth(12, 8), predicted(12, 8);
  for (int y = 1; y <= 5; ++y)
    for (int x = 1; x <= 5; ++x) truth.at(x, y) = 32;
  for (int y = 5; y <= 6; ++y)
    for (int x = 9; x <= 10; ++x) truth.at(x, y) = 1;
  const YcbcrImage image = flat(12, 8, Ycbcr{0, 0, 0});
  std::vector<LabelledView> frames{{image.view(), truth}};
  auto next = largestWrongRegion(frames, {predicted});
  ASSERT_TRUE(next);
  EXPECT_EQ(next->classBit, 5);
  EXPECT_EQ(next->regionPixels, 25u);
  EXPECT_EQ(next->x, 3);  // the centre of the block: 3 from every edge
  EXPECT_EQ(next->y, 3);
  // Once stroked there, the next-innermost pixel (the first in row order of equals).
  next = largestWrongRegion(frames, {predicted}, {{0, 3 * 12 + 3}});
  ASSERT_TRUE(next);
  EXPECT_EQ(next->x, 2);
  EXPECT_EQ(next->y, 2);
  // A none pixel given a class is wrong too, to be stroked as none.
  predicted.at(0, 7) = 4;
  truth = ClassImage(12, 8);
  frames = {{image.view(), truth}};
  next = largestWrongRegion(frames, {predicted});
  ASSERT_TRUE(next);
  EXPECT_EQ(next->classBit, kNoClass);
  EXPECT_EQ(next->regionPixels, 1u);
}

TEST(CalibrationSim, RunsAreDeterministicAndReachTheirGoalOnTheSampleFrames) {
  std::vector<LoadedImage> images;
  std::vector<LabelledView> frames;
  const std::string dir = std::string(CTAB_SOURCE_DIR) + "/sample_images/";
  for (const char* name : {"scene_001", "scene_002"}) {
    images.push_back(loadImageFile(dir + name + ".png").value());
    auto truth = loadLabelImage(dir + "truth/" + name + ".pgm");
    ASSERT_TRUE(truth.ok());
    frames.push_back({images.back().view, truth.value()});
  }
  const SimRun a = simulateCalibration(CalibrationStrategy::Autocal, frames, {}, SimOptions{}, 0.7, 25);
  const SimRun b = simulateCalibration(CalibrationStrategy::Autocal, frames, {}, SimOptions{}, 0.7, 25);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i)
    EXPECT_EQ(a.steps[i].training.meanIou, b.steps[i].training.meanIou);
  EXPECT_TRUE(a.table == b.table);
  ASSERT_TRUE(a.strokesToGoal);
  EXPECT_GE(a.finalIou(), 0.7);
  EXPECT_EQ(a.steps.front().training.meanIou, 0.0);  // from an empty table
  // Each step's IoU is the table's by ctab eval's code.
  EXPECT_DOUBLE_EQ(scoreTable(a.table, SegmentationMode::Ambiguous, frames).meanIou, a.finalIou());
}

}  // namespace
}  // namespace ctab::test
