// Row functions of the first pass, in the manner of libyuv: a plain C version of
// each that is always built and is the reference, and faster versions for CPUs that
// have the instructions, chosen at run time. Every fast kernel is tested byte for
// byte against the C one (tests/core/test_row_kernels.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "ctab/color_table.h"
#include "ctab/segmentation.h"

namespace ctab::detail {

/// Writes the table's class of each of `width` pixels of one row. `table` is the
/// ColorTable's cells, or their reordered copy for kernels with pextOrderTable.
using ClassifyRowFn = void (*)(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                               int width);

/// Run-length encodes one row of classes; writes the runs of classes other than none
/// to out (room for `width` runs) and returns how many. scratch has room for
/// encodeScratchSize(width) entries, for kernels that collect run starts (and their
/// classes) first.
using EncodeRunsFn = std::uint32_t (*)(const ClassBits* classes, int width, std::uint16_t y,
                                       Run* out, std::uint16_t* scratch);
constexpr std::size_t encodeScratchSize(int width) {
  return 2 * (static_cast<std::size_t>(width) + 64);
}

struct RowKernels {
  const char* name;
  /// The classify kernels index the table reordered by reorderForPext().
  bool pextOrderTable;
  ClassifyRowFn classifyYCbCr444;
  ClassifyRowFn classifyYUYV;       // width even
  ClassifyRowFn classifyYUYVMacro;  // one pixel per 4-byte macro-pixel
  EncodeRunsFn encodeRuns;

  ClassifyRowFn classifyFor(PixelFormat format) const;
};

void ClassifyRow_YCbCr444_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                            int width);
void ClassifyRow_YUYV_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst, int width);
void ClassifyRow_YUYVMacro_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                             int width);
std::uint32_t EncodeRuns_C(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                           std::uint16_t* scratch);

#if defined(__x86_64__) || defined(__i386__)
#define CTAB_HAS_X86_KERNELS 1
void ClassifyRow_YCbCr444_BMI2(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                               int width);
void ClassifyRow_YUYV_BMI2(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                           int width);
void ClassifyRow_YUYVMacro_BMI2(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                                int width);
std::uint32_t EncodeRuns_AVX2(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                              std::uint16_t* scratch);
std::uint32_t EncodeRuns_AVX512(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                                std::uint16_t* scratch);
#endif

/// The cells reordered to index Y | Cb << 6 | Cr << 12 (the order in which PEXT of a
/// little-endian `Y Cb Cr` or `Y0 Cb Y1 Cr` word gathers the six high bits).
void reorderForPext(const ColorTable& table, std::vector<ClassBits>& out);

/// reorderForPext() again after an edit: `laidOut` holds the cells that `out` was
/// made from (empty: none), and only the 64-cell lines of Cr that differ from the
/// table's are written anew; then `laidOut` holds the table's cells. A stroke changes
/// a few hundred lines of 4,096.
void updateReorderedForPext(const ColorTable& table, std::vector<ClassBits>& laidOut,
                            std::vector<ClassBits>& out);

/// The portable C kernels.
const RowKernels& portableKernels();
/// The fastest kernels this CPU runs.
const RowKernels& bestKernels();
/// Every kernel set this CPU runs, portable first (for the tests and benchmarks).
std::vector<const RowKernels*> supportedKernels();

inline const RowKernels& kernelsFor(KernelChoice choice) {
  return choice == KernelChoice::Portable ? portableKernels() : bestKernels();
}

}  // namespace ctab::detail
