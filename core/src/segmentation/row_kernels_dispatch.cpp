// Chooses the row kernels once, from what the CPU reports at run time.
#include "row_kernels.h"

namespace ctab::detail {

ClassifyRowFn RowKernels::classifyFor(PixelFormat format) const {
  switch (format) {
    case PixelFormat::Ycbcr444:
      return classifyYCbCr444;
    case PixelFormat::Yuyv422:
      return classifyYUYV;
    case PixelFormat::YuyvMacroPixel:
      return classifyYUYVMacro;
  }
  return classifyYCbCr444;
}

namespace {

const RowKernels kPortable{"C", ClassifyRow_YCbCr444_C, ClassifyRow_YUYV_C, ClassifyRow_YUYVMacro_C,
                           EncodeRuns_C};

#if defined(CTAB_HAS_X86_KERNELS)
const RowKernels kBmi2{"BMI2", ClassifyRow_YCbCr444_BMI2, ClassifyRow_YUYV_BMI2,
                       ClassifyRow_YUYVMacro_BMI2, EncodeRuns_C};
// Classification stays scalar with PEXT in every x86 set: AVX2 and AVX-512 gathers
// of the cells were slower (docs/PERFORMANCE.md); the vector units find run starts.
const RowKernels kAvx2{"AVX2+BMI2", ClassifyRow_YCbCr444_BMI2, ClassifyRow_YUYV_BMI2,
                       ClassifyRow_YUYVMacro_BMI2, EncodeRuns_AVX2};
const RowKernels kAvx512{"AVX-512+BMI2", ClassifyRow_YCbCr444_BMI2, ClassifyRow_YUYV_BMI2,
                         ClassifyRow_YUYVMacro_BMI2, EncodeRuns_AVX512};

bool hasBmi2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("bmi2");
}
bool hasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2");
}
bool hasAvx512() {
  __builtin_cpu_init();
  return hasAvx2() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512vbmi2");
}
#endif

}  // namespace

const RowKernels& portableKernels() {
  return kPortable;
}

std::vector<const RowKernels*> supportedKernels() {
  std::vector<const RowKernels*> sets{&kPortable};
#if defined(CTAB_HAS_X86_KERNELS)
  if (hasBmi2()) sets.push_back(&kBmi2);
  if (hasAvx2()) sets.push_back(&kAvx2);
  if (hasAvx512()) sets.push_back(&kAvx512);
#endif
  return sets;
}

const RowKernels& bestKernels() {
  static const RowKernels* best = supportedKernels().back();
  return *best;
}

}  // namespace ctab::detail
