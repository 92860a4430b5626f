// Each fast path is chosen only on a CPU with every feature its code is compiled for
// (issue 21: three checks with slightly different feature sets had three homes). Per
// feature set: all its features make it true, each one missing makes it false, and
// the others do not matter.
#include <functional>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "segmentation/cpu_features.h"

namespace ctab::detail {
namespace {

using Field = bool CpuFeatures::*;
struct FeatureSet {
  std::string name;
  std::function<bool(const CpuFeatures&)> supports;
  std::vector<Field> needs;
};

const std::vector<Field> kAll = {&CpuFeatures::ssse3,    &CpuFeatures::bmi1,     &CpuFeatures::bmi2,
                                 &CpuFeatures::avx2,     &CpuFeatures::avx512f,
                                 &CpuFeatures::avx512bw, &CpuFeatures::avx512vl,
                                 &CpuFeatures::avx512vbmi2};

void expectNeedsExactly(const FeatureSet& set) {
  CpuFeatures exact;
  for (Field f : set.needs) exact.*f = true;
  EXPECT_TRUE(set.supports(exact)) << set.name << " with its features";
  for (Field f : set.needs) {
    CpuFeatures missing = exact;
    missing.*f = false;
    CpuFeatures missingOfAll;
    for (Field g : kAll) missingOfAll.*g = g != f;
    EXPECT_FALSE(set.supports(missing)) << set.name << " without one of its features";
    EXPECT_FALSE(set.supports(missingOfAll)) << set.name << " with all but one of its features";
  }
  EXPECT_FALSE(set.supports(CpuFeatures{})) << set.name << " on a CPU with none";
}

TEST(CpuFeatures, RowKernelsBmi2NeedBmi2) {
  expectNeedsExactly({"row kernels BMI2", supportsRowKernelsBmi2, {&CpuFeatures::bmi2}});
}

TEST(CpuFeatures, RowKernelsAvx2NeedAvx2AndBmi2) {
  expectNeedsExactly(
      {"row kernels AVX2", supportsRowKernelsAvx2, {&CpuFeatures::avx2, &CpuFeatures::bmi2}});
}

TEST(CpuFeatures, RowKernelsAvx512NeedTheFourAvx512PartsOnTopOfAvx2) {
  expectNeedsExactly({"row kernels AVX-512",
                      supportsRowKernelsAvx512,
                      {&CpuFeatures::avx2, &CpuFeatures::bmi2, &CpuFeatures::avx512f,
                       &CpuFeatures::avx512bw, &CpuFeatures::avx512vl, &CpuFeatures::avx512vbmi2}});
}

TEST(CpuFeatures, TheLabelSweepNeedsAvx2Bmi1AndBmi2) {
  expectNeedsExactly({"label sweep",
                      supportsLabelSweepAvx2,
                      {&CpuFeatures::avx2, &CpuFeatures::bmi1, &CpuFeatures::bmi2}});
}

TEST(CpuFeatures, TheBlobRecordsNeedAvx2) {
  expectNeedsExactly({"blob records", supportsBlobRecordsAvx2, {&CpuFeatures::avx2}});
}

TEST(CpuFeatures, TheColourConversionNeedsAvx2AndTheWideningSsse3) {
  expectNeedsExactly({"colour rows", supportsColourRowAvx2, {&CpuFeatures::avx2}});
  expectNeedsExactly({"pixel widening", supportsPixelWideningSsse3, {&CpuFeatures::ssse3}});
}

TEST(CpuFeatures, DetectionIsConsistent) {
  // The detected set is internally plausible: AVX-512 parts come with AVX2.
  const CpuFeatures& f = cpuFeatures();
  if (f.avx512f) {
    EXPECT_TRUE(f.avx2);
  }
  if (f.avx2) {
    EXPECT_TRUE(f.ssse3);
  }
  EXPECT_EQ(&f, &cpuFeatures());  // detected once
}

}  // namespace
}  // namespace ctab::detail
