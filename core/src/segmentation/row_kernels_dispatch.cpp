// Chooses the row kernels once, from what the CPU reports at run time.
#include <cstring>

#include "cpu_features.h"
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

const RowKernels kPortable{
    "C", false, ClassifyRow_YCbCr444_C, ClassifyRow_YUYV_C, ClassifyRow_YUYVMacro_C, EncodeRuns_C};

#if defined(CTAB_HAS_X86_KERNELS)
const RowKernels kBmi2{
    "BMI2",      true, ClassifyRow_YCbCr444_BMI2, ClassifyRow_YUYV_BMI2, ClassifyRow_YUYVMacro_BMI2,
    EncodeRuns_C};
// Classification stays scalar with PEXT in every x86 set: AVX2 and AVX-512 gathers
// of the cells were slower (docs/PERFORMANCE.md); the vector units find run starts.
const RowKernels kAvx2{"AVX2+BMI2",
                       true,
                       ClassifyRow_YCbCr444_BMI2,
                       ClassifyRow_YUYV_BMI2,
                       ClassifyRow_YUYVMacro_BMI2,
                       EncodeRuns_AVX2};
const RowKernels kAvx512{"AVX-512+BMI2",
                         true,
                         ClassifyRow_YCbCr444_BMI2,
                         ClassifyRow_YUYV_BMI2,
                         ClassifyRow_YUYVMacro_BMI2,
                         EncodeRuns_AVX512};

#endif

}  // namespace

const RowKernels& portableKernels() {
  return kPortable;
}

std::vector<const RowKernels*> supportedKernels() {
  std::vector<const RowKernels*> sets{&kPortable};
#if defined(CTAB_HAS_X86_KERNELS)
  const CpuFeatures& cpu = cpuFeatures();
  if (supportsRowKernelsBmi2(cpu)) sets.push_back(&kBmi2);
  if (supportsRowKernelsAvx2(cpu)) sets.push_back(&kAvx2);
  if (supportsRowKernelsAvx512(cpu)) sets.push_back(&kAvx512);
#endif
  return sets;
}

const RowKernels& bestKernels() {
  static const RowKernels* best = supportedKernels().back();
  return *best;
}

void reorderForPext(const ColorTable& table, std::vector<ClassBits>& out) {
  out.resize(kTableCells);
  const ClassBits* cells = table.data();
  // A transpose of Y and Cr for every Cb. Source line (Y, Cb) and destination line
  // (Cr, Cb) both fall in the L1 set that Cb picks (the table is 4 KiB a level), so
  // one Cb's 128 lines thrash a 12-way set whatever the order. Tiles of 4 x 4 lines,
  // swept across all Cb innermost, keep 8 lines a set and 32 KiB in all: in L1.
  constexpr int kTile = 4;
  for (int y0 = 0; y0 < kTableSide; y0 += kTile)
    for (int cr0 = 0; cr0 < kTableSide; cr0 += kTile)
      for (int cb = 0; cb < kTableSide; ++cb)
        for (int y = y0; y < y0 + kTile; ++y)
          for (int cr = cr0; cr < cr0 + kTile; ++cr)
            out[static_cast<std::size_t>(y | cb << 6 | cr << 12)] =
                cells[(y << 12) | (cb << 6) | cr];
}

void updateReorderedForPext(const ColorTable& table, std::vector<ClassBits>& laidOut,
                            std::vector<ClassBits>& out) {
  const ClassBits* cells = table.data();
  if (laidOut.size() != kTableCells || out.size() != kTableCells) {
    reorderForPext(table, out);
    laidOut.assign(cells, cells + kTableCells);
    return;
  }
  for (int y = 0; y < kTableSide; ++y)
    for (int cb = 0; cb < kTableSide; ++cb) {
      const std::size_t line = static_cast<std::size_t>((y << 12) | (cb << 6));
      if (std::memcmp(cells + line, &laidOut[line], kTableSide) == 0) continue;
      std::memcpy(&laidOut[line], cells + line, kTableSide);
      ClassBits* to = out.data() + (y | cb << 6);
      for (int cr = 0; cr < kTableSide; ++cr)
        to[cr << 12] = cells[line + cr];
    }
}

}  // namespace ctab::detail
