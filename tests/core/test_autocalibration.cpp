// A first table from clicks (issue 22) against a slow, obviously right reference:
// every cell's nearest sample of each class by brute force, the reject distance and
// the margin applied as the definition says; ties worked by hand; teach quality on a
// case worked by hand.
#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "ctab/autocalibration.h"

namespace ctab::test {
namespace {

ColourSample sampleAt(int y, int cb, int cr, int cls) {
  // The colour at the cell's lower corner: the cell is (y, cb, cr).
  return {Ycbcr{std::uint8_t(y * 4), std::uint8_t(cb * 4), std::uint8_t(cr * 4)}, cls};
}

ColorTable slowAutocalibrate(const std::vector<ColourSample>& samples, const AutocalOptions& o) {
  std::vector<ClassBits> cells(std::size_t(kTableCells), 0);
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const CellCoord cell = cellCoord(i);
    std::array<double, kMaxClasses + 1> nearest;  // the last: the none samples
    nearest.fill(1e300);
    for (const ColourSample& s : samples) {
      const CellCoord at = cellCoord(cellIndex(s.colour.y, s.colour.cb, s.colour.cr));
      const std::size_t slot = s.classBit == kNoClass ? kMaxClasses : std::size_t(s.classBit);
      nearest[slot] = std::min(nearest[slot], cellDistance(cell, at, o.yWeight));
    }
    const double best = *std::min_element(nearest.begin(), nearest.end());
    if (best > o.distance + 1e-9) continue;
    ClassBits bits = 0;
    for (int c = 0; c < kMaxClasses; ++c)
      if (nearest[std::size_t(c)] <= best + o.margin + 1e-9) bits |= ClassBits(1u << c);
    cells[i] = bits;
  }
  return ColorTable(std::move(cells));
}

TEST(Autocalibration, MatchesNearestSampleByBruteForceOnRandomSamples) {
  std::mt19937 rng(22);
  std::uniform_int_distribution<int> cell(0, 63), cls(0, 7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 6; ++round) {
    std::vector<ColourSample> samples;
    const int n = 1 + int(rng() % 25);
    // Clustered, as clicks on objects are, with a few strays.
    for (int i = 0; i < n; ++i) {
      // Classes, and now and then none (a colour taught to stay unclassified).
      const int y = cell(rng), cb = cell(rng), cr = cell(rng),
                c = rng() % 5 == 0 ? kNoClass : cls(rng) % (2 + round);
      samples.push_back(sampleAt(y, cb, cr, c));
      for (int k = 0; k < 3; ++k)
        samples.push_back(sampleAt(std::clamp(y + int(rng() % 5) - 2, 0, 63),
                                   std::clamp(cb + int(rng() % 3) - 1, 0, 63), cr, c));
    }
    const AutocalOptions options{2 + unit(rng) * 14, round % 3 == 0 ? 0.0 : unit(rng) * 2,
                                 0.25 + unit(rng) * 1.5};
    const ColorTable fast = autocalibrate(samples, options);
    const ColorTable slow = slowAutocalibrate(samples, options);
    std::size_t wrong = 0;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i)
      wrong += fast.cell(i) != slow.cell(i);
    EXPECT_EQ(wrong, 0u) << "round " << round << " D " << options.distance << " M "
                         << options.margin << " W " << options.yWeight;
  }
}

TEST(Autocalibration, MatchesBruteForceWithSamplesSpreadOverTheWholeCube) {
  // The worst case's shape: every class's box is the whole cube and the distances
  // dense, with reaches longer than the cube (the transforms' windows clamped).
  std::mt19937 rng(31);
  std::uniform_int_distribution<int> cell(0, 63);
  std::vector<ColourSample> samples;
  for (int i = 0; i < 240; ++i)
    samples.push_back(sampleAt(cell(rng), cell(rng), cell(rng), i % 9 == 8 ? kNoClass : i % 8));
  for (const AutocalOptions& options :
       {AutocalOptions{10, 0.5, 0.25}, AutocalOptions{37.3, 2.2, 0.71},
        AutocalOptions{64, 6, 1.3}}) {
    const ColorTable fast = autocalibrate(samples, options);
    const ColorTable slow = slowAutocalibrate(samples, options);
    std::size_t wrong = 0;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i)
      wrong += fast.cell(i) != slow.cell(i);
    EXPECT_EQ(wrong, 0u) << "D " << options.distance << " M " << options.margin << " W "
                         << options.yWeight;
  }
}

TEST(Autocalibration, TiesWithinTheMarginAreSetsAndFarCellsStayEmpty) {
  // Orange at Cb 20, green at Cb 30, same Y and Cr: the cell halfway is equally near.
  const std::vector<ColourSample> samples{sampleAt(30, 20, 40, 0), sampleAt(30, 30, 40, 5)};
  AutocalOptions exact{8, 0, 1};
  ColorTable t = autocalibrate(samples, exact);
  EXPECT_EQ(t.cell(CellCoord{30, 25, 40}), ClassBits(0x21));  // 5 and 5 cells: a tie
  EXPECT_EQ(t.cell(CellCoord{30, 24, 40}), ClassBits(0x01));  // 4 against 6
  EXPECT_EQ(t.cell(CellCoord{30, 26, 40}), ClassBits(0x20));
  EXPECT_EQ(t.cell(CellCoord{30, 12, 40}), ClassBits(0x01));  // 8 cells: at the reach
  EXPECT_EQ(t.cell(CellCoord{30, 11, 40}), ClassBits(0));     // 9: rejected
  // A margin of 2 makes 24 (4 against 6) a set too, and 23 (3 against 7) not.
  AutocalOptions wide{8, 2, 1};
  t = autocalibrate(samples, wide);
  EXPECT_EQ(t.cell(CellCoord{30, 24, 40}), ClassBits(0x21));
  EXPECT_EQ(t.cell(CellCoord{30, 23, 40}), ClassBits(0x01));
  // The weight on Y: 6 levels of Y at W = 0.5 are 3 cells away.
  AutocalOptions weighted{3, 0, 0.5};
  t = autocalibrate({sampleAt(30, 20, 40, 0)}, weighted);
  EXPECT_EQ(t.cell(CellCoord{36, 20, 40}), ClassBits(0x01));
  EXPECT_EQ(t.cell(CellCoord{37, 20, 40}), ClassBits(0));
  EXPECT_EQ(t.cell(CellCoord{30, 24, 40}), ClassBits(0));
  EXPECT_TRUE(autocalibrate({}, exact) == ColorTable());
}

TEST(Autocalibration, NoneSamplesKeepTheirCellsEmpty) {
  // Orange at Cb 20, none at Cb 26: the cells nearer the none sample stay empty.
  const std::vector<ColourSample> samples{sampleAt(30, 20, 40, 0), sampleAt(30, 26, 40, kNoClass)};
  const ColorTable t = autocalibrate(samples, AutocalOptions{8, 0, 1});
  EXPECT_EQ(t.cell(CellCoord{30, 22, 40}), ClassBits(0x01));
  EXPECT_EQ(t.cell(CellCoord{30, 23, 40}), ClassBits(0x01));  // a tie: the class keeps it
  EXPECT_EQ(t.cell(CellCoord{30, 24, 40}), ClassBits(0));
  EXPECT_EQ(t.cell(CellCoord{30, 26, 40}), ClassBits(0));
  EXPECT_EQ(t.cell(CellCoord{30, 16, 40}), ClassBits(0x01));
}

TEST(Autocalibration, TeachQualityIsTheShareOfSamplesLeftAlone) {
  // Orange: three samples, one of them in the same cell as a white sample. White: that
  // one sample. So orange 67 (collides with white), white 0 (collides with orange).
  std::vector<ColourSample> samples{sampleAt(30, 20, 40, 0), sampleAt(31, 20, 40, 0),
                                    sampleAt(50, 32, 32, 0), sampleAt(50, 32, 32, 6)};
  const ColorTable table = autocalibrate(samples, AutocalOptions{4, 0, 1});
  const auto q = teachQualities(samples, table);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q[0].classBit, 0);
  EXPECT_EQ(q[0].samples, 3);
  EXPECT_EQ(q[0].quality, 67);
  EXPECT_EQ(q[0].collidesWith, 6);
  EXPECT_EQ(q[1].classBit, 6);
  EXPECT_EQ(q[1].quality, 0);
  EXPECT_EQ(q[1].collidesWith, 0);
  EXPECT_EQ(describeTeachQualities(q, ClassSet::defaults()),
            "orange 67 (collides with white), white 0 (collides with orange)");
}

// The editor's preview before a click: what the click would change, from the kept
// distances, must be exactly the difference a rebuild with the click makes.
TEST(Autocalibration, ChangesWithAClickAreExactlyWhatARebuildChanges) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> cell(0, 63), cls(0, 7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int round = 0; round < 40; ++round) {
    std::vector<ColourSample> samples, click;
    const int n = int(rng() % 12);
    for (int i = 0; i < n; ++i) {
      const int c = rng() % 6 == 0 ? kNoClass : cls(rng) % 4;
      const int y = cell(rng), cb = cell(rng), cr = cell(rng);
      for (int k = 0; k < 4; ++k)
        samples.push_back(sampleAt(std::clamp(y + int(rng() % 5) - 2, 0, 63),
                                   std::clamp(cb + int(rng() % 3) - 1, 0, 63), cr, c));
    }
    // A click: a few pixels' colours of one class (or none), now and then near a sample.
    const int c = rng() % 5 == 0 ? kNoClass : cls(rng) % 4;
    const ColourSample near =
        samples.empty() ? sampleAt(30, 30, 30, 0) : samples[rng() % samples.size()];
    for (int k = 0; k < 1 + int(rng() % 6); ++k) {
      ColourSample s = round % 2 ? near : sampleAt(cell(rng), cell(rng), cell(rng), 0);
      s.colour.cb = std::uint8_t(std::clamp(int(s.colour.cb) + int(rng() % 9) - 4, 0, 255));
      s.classBit = c;
      click.push_back(s);
    }
    // Weights with and without exact squares in binary.
    const AutocalOptions options{2 + unit(rng) * 14, round % 3 == 0 ? 0.0 : unit(rng) * 2,
                                 round % 4 == 0 ? 0.25 : 0.1 + unit(rng) * 1.5};
    const Autocalibration kept(samples, options);
    ASSERT_TRUE(kept.table() == autocalibrate(samples, options));
    std::vector<ColourSample> all = samples;
    all.insert(all.end(), click.begin(), click.end());
    const ColorTable rebuilt = autocalibrate(all, options);
    ChangeList expected;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i)
      if (rebuilt.cell(i) != kept.table().cell(i))
        expected.push_back({i, kept.table().cell(i), rebuilt.cell(i)});
    const ChangeList changes = kept.changesWith(click);
    EXPECT_EQ(changes.size(), expected.size()) << "round " << round;
    EXPECT_TRUE(changes == expected) << "round " << round << " D " << options.distance << " M "
                                     << options.margin << " W " << options.yWeight;
  }
}

TEST(Autocalibration, OptionsAreChecked) {
  EXPECT_TRUE(validate(AutocalOptions{}).ok());
  EXPECT_FALSE(validate(AutocalOptions{0, 0, 1}).ok());
  EXPECT_FALSE(validate(AutocalOptions{5, -1, 1}).ok());
  EXPECT_FALSE(validate(AutocalOptions{5, 0, 0}).ok());
}

TEST(Autocalibration, SamplesUnderARangeOfLightAreEachColourRelitAtEveryStep) {
  const std::vector<ColourSample> samples = {sampleAt(30, 20, 40, 1),
                                             sampleAt(50, 32, 32, kNoClass)};
  Lighting dark, blue;
  dark.exposure = 0.7;
  blue.whiteBalance = 800;
  blue.gradient = 0.5;  // a sample has no place in the frame: ignored
  const auto relit = samplesUnderLighting(samples, {Lighting{}, dark, blue});
  ASSERT_EQ(relit.size(), 6u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(relit[i].colour.y, samples[i].colour.y);  // the original light: itself
    EXPECT_EQ(relit[i].classBit, samples[i].classBit);
    Lighting uniform = blue;
    uniform.gradient = 0;
    for (const auto& [at, lighting] :
         {std::pair<std::size_t, Lighting>{2 + i, dark}, {4 + i, uniform}}) {
      const std::uint8_t pixel[3] = {samples[i].colour.y, samples[i].colour.cb,
                                     samples[i].colour.cr};
      const auto want = relightFrame({PixelFormat::Ycbcr444, pixel, 1, 1, 3}, lighting);
      EXPECT_EQ(relit[at].colour.y, want[0]);
      EXPECT_EQ(relit[at].colour.cb, want[1]);
      EXPECT_EQ(relit[at].colour.cr, want[2]);
      EXPECT_EQ(relit[at].classBit, samples[i].classBit);
    }
  }
  EXPECT_LT(relit[2].colour.y, samples[0].colour.y);  // darker
}

}  // namespace
}  // namespace ctab::test
