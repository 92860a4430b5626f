// The lighting sweep's spec (issue 31): its steps, the original light always among
// them, and one-line errors for specs that are not sweeps.
#include <gtest/gtest.h>

#include "ctab/lighting_sweep.h"

namespace ctab {
namespace {

TEST(LightingSweep, StepsCoverTheRangeAndAlwaysTheOriginalLight) {
  auto sweep = parseLightingSweep("exposure=0.6:1.4:0.1,white-balance=-1500:1500:500");
  ASSERT_TRUE(sweep.ok()) << sweep.error().message;
  EXPECT_EQ(sweep->exposures, (std::vector<double>{0.6, 0.7, 0.8, 0.9, 1, 1.1, 1.2, 1.3, 1.4}));
  EXPECT_EQ(sweep->whiteBalances, (std::vector<double>{-1500, -1000, -500, 0, 500, 1000, 1500}));
  EXPECT_EQ(sweep->steps().size(), 63u);
  int original = 0;
  for (const Lighting& l : sweep->steps())
    original += l.original();
  EXPECT_EQ(original, 1);
  // One axis: the other stays at the original light; a range that leaves the original
  // light out gets it added.
  auto dark = parseLightingSweep("exposure=0.5:0.8:0.15");
  ASSERT_TRUE(dark.ok());
  EXPECT_EQ(dark->exposures, (std::vector<double>{0.5, 0.65, 0.8, 1}));
  EXPECT_EQ(dark->whiteBalances, (std::vector<double>{0}));
  auto warm = parseLightingSweep("white-balance=-600:-600:100");
  ASSERT_TRUE(warm.ok());
  EXPECT_EQ(warm->whiteBalances, (std::vector<double>{-600, 0}));
  EXPECT_EQ(warm->exposures, (std::vector<double>{1}));
}

TEST(LightingSweep, SpecsThatAreNotSweepsSayWhy) {
  const std::pair<const char*, const char*> bad[] = {
      {"exposure=1.4:0.6:0.1", "the range is reversed"},
      {"exposure=0.6:1.4:0", "the step must be above 0"},
      {"exposure=0.6:1.4:-0.1", "the step must be above 0"},
      {"brightness=0.6:1.4:0.1", "unknown axis 'brightness'"},
      {"exposure=0.6:1.4", "not LO:HI:STEP"},
      {"exposure=a:1:0.1", "not LO:HI:STEP"},
      {"exposure=0.001:8:0.001", "more than 200"},
      {"exposure=0:1:0.5", "must be above 0"},
      {"white-balance=-9000:0:1000", "must be -4500 to 15000 K"},
      {"exposure=0.9:1.1:0.1,exposure=1:1:1", "given twice"},
      {"", "empty"},
  };
  for (const auto& [spec, why] : bad) {
    auto sweep = parseLightingSweep(spec);
    ASSERT_FALSE(sweep.ok()) << spec;
    EXPECT_NE(sweep.error().message.find(why), std::string::npos)
        << spec << ": " << sweep.error().message;
    EXPECT_EQ(sweep.error().message.find('\n'), std::string::npos);
  }
}

TEST(LightingRange, StepsSpanTheRangeAndBadRangesSayWhy) {
  auto range = parseLightingRange("exposure=0.6:1.4,white-balance=-1000:1000");
  ASSERT_TRUE(range.ok()) << range.error().message;
  const auto steps = range->steps(5);
  ASSERT_EQ(steps.size(), 25u);
  EXPECT_DOUBLE_EQ(steps.front().exposure, 0.6);
  EXPECT_DOUBLE_EQ(steps.front().whiteBalance, -1000);
  EXPECT_DOUBLE_EQ(steps.back().exposure, 1.4);
  EXPECT_DOUBLE_EQ(steps.back().whiteBalance, 1000);
  EXPECT_DOUBLE_EQ(steps[12].exposure, 1.0);  // the middle: the original light
  EXPECT_TRUE(steps[12].original());
  EXPECT_EQ(range->describe(), "exposure 0.6-1.4, white balance -1000 to +1000 K");
  // A zero range is the original light alone.
  auto zero = parseLightingRange("exposure=1:1,white-balance=0:0");
  ASSERT_TRUE(zero.ok());
  ASSERT_EQ(zero->steps(5).size(), 1u);
  EXPECT_TRUE(zero->steps(5)[0].original());
  for (const auto& [spec, why] :
       {std::pair<const char*, const char*>{"exposure=1.3:0.7", "reversed"},
        {"exposure=0.7", "not LO:HI"},
        {"tint=1:2", "unknown axis 'tint'"},
        {"exposure=0:1", "must be above 0"},
        {"", "empty"}}) {
    auto bad = parseLightingRange(spec);
    ASSERT_FALSE(bad.ok()) << spec;
    EXPECT_NE(bad.error().message.find(why), std::string::npos) << bad.error().message;
  }
}

}  // namespace
}  // namespace ctab
