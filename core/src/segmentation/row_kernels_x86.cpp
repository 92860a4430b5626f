// x86 row kernels. Each function carries its own target attribute, so this file
// builds without -m flags and the dispatcher calls a kernel only on a CPU that has
// its instructions.
#include "row_kernels.h"

#if defined(CTAB_HAS_X86_KERNELS)
#include <cstring>
#include <immintrin.h>

namespace ctab::detail {
namespace {

inline std::uint32_t load32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace

// Byte-swapped, `Y Cb Cr x` puts Y in the top byte and Cr in the second lowest, so one
// PEXT of the six high bits of each yields the table index [Y][Cb][Cr] directly.
__attribute__((target("bmi2"))) void ClassifyRow_YCbCr444_BMI2(const std::uint8_t* src,
                                                               const ClassBits* table,
                                                               ClassBits* dst, int width) {
  int x = 0;
  // A 4-byte load at the last pixel would read past the row: that pixel goes the C way.
  // Unrolled: the loop's own instructions were a third of the work per pixel.
#pragma GCC unroll 8
  for (; x + 1 < width; ++x, src += 3)
    dst[x] = table[_pext_u32(__builtin_bswap32(load32(src)), 0xFCFCFC00u)];
  if (x < width) dst[x] = table[cellIndex(src[0], src[1], src[2])];
}

// `Y0 Cb Y1 Cr` byte-swapped is Y0 Cb Y1 Cr from the top byte down: PEXT of Y0, Cb and
// Cr gives the first pixel's index; the second differs only in its Y bits.
__attribute__((target("bmi2"))) void ClassifyRow_YUYV_BMI2(const std::uint8_t* src,
                                                           const ClassBits* table, ClassBits* dst,
                                                           int width) {
  for (int x = 0; x < width; x += 2, src += 4) {
    const std::uint32_t index0 = _pext_u32(__builtin_bswap32(load32(src)), 0xFCFC00FCu);
    const std::uint32_t index1 =
        (index0 & 0xFFFu) | (static_cast<std::uint32_t>(src[2] >> 2) << 12);
    dst[x] = table[index0];
    dst[x + 1] = table[index1];
  }
}

__attribute__((target("bmi2"))) void ClassifyRow_YUYVMacro_BMI2(const std::uint8_t* src,
                                                                const ClassBits* table,
                                                                ClassBits* dst, int width) {
  for (int x = 0; x < width; ++x, src += 4)
    dst[x] = table[_pext_u32(__builtin_bswap32(load32(src)), 0xFCFC00FCu)];
}

// Run starts are where a class differs from its left neighbour, found 32 pixels at a
// time. The last chunk of a row is taken again at width-32, masked to the pixels not
// yet seen, so no scalar tail is left (it was a tenth of the time at 640 wide).
namespace {

// Calls collect(x, wanted) for chunks [x, x+32) with x >= 1 that cover 1..width-1.
template <typename Collect>
inline void forEachChunk(int width, Collect&& collect, std::uint32_t& firstScalar) {
  int x = 1;
  for (; x + 32 <= width; x += 32)
    collect(x, ~0u);
  firstScalar = static_cast<std::uint32_t>(width);
  if (x >= width) return;
  if (width >= 33) {
    const int last = width - 32;
    collect(last, ~((1u << (x - last)) - 1u));
  } else {
    firstScalar = static_cast<std::uint32_t>(x);  // rows narrower than a chunk
  }
}

struct Avx2RunWriter {
  const ClassBits* classes;
  std::uint16_t y;
  Run* out;
  std::uint32_t n = 0;
  int start = 0;

  void emit(int end) {
    const ClassBits cls = classes[start];
    out[n] = Run{static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(end), y, cls, 0};
    n += cls != 0;  // branch-free: runs of none are overwritten by the next
    start = end;
  }
  __attribute__((target("avx2,bmi"))) void collect(int x, std::uint32_t wanted) {
    const __m256i cur = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x));
    const __m256i left = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x - 1));
    std::uint32_t starts =
        ~static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(cur, left))) & wanted;
    while (starts) {
      emit(x + static_cast<int>(_tzcnt_u32(starts)));
      starts = _blsr_u32(starts);
    }
  }
};

struct Avx512StartCollector {
  const ClassBits* classes;
  std::uint16_t* starts;
  std::uint32_t count = 0;

  __attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi2,popcnt"))) void collect(
      int x, std::uint32_t wanted) {
    const __m512i lane =
        _mm512_set_epi16(31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17, 16, 15, 14, 13,
                         12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
    const __m256i cur = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x));
    const __m256i left = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x - 1));
    const __mmask32 differ = _mm256_cmpneq_epi8_mask(cur, left) & wanted;
    const __m512i xs = _mm512_add_epi16(lane, _mm512_set1_epi16(static_cast<short>(x)));
    _mm512_storeu_si512(starts + count, _mm512_maskz_compress_epi16(differ, xs));
    count += static_cast<std::uint32_t>(_mm_popcnt_u32(differ));
  }
};

}  // namespace

__attribute__((target("avx2,bmi"))) std::uint32_t EncodeRuns_AVX2(const ClassBits* classes,
                                                                  int width, std::uint16_t y,
                                                                  Run* out, std::uint16_t*) {
  Avx2RunWriter writer{classes, y, out};
  std::uint32_t scalarFrom;
  forEachChunk(
      width, [&](int x, std::uint32_t wanted) { writer.collect(x, wanted); }, scalarFrom);
  for (int x = static_cast<int>(scalarFrom); x < width; ++x)
    if (classes[x] != classes[x - 1]) writer.emit(x);
  writer.emit(width);
  return writer.n;
}

// With AVX-512 the run starts of 32 pixels are compressed into a list in registers,
// without a branch per start; the runs are then read off that list.
__attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi2,bmi,bmi2,popcnt"))) std::uint32_t
EncodeRuns_AVX512(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                  std::uint16_t* starts) {
  Avx512StartCollector collector{classes, starts};
  collector.starts[collector.count++] = 0;
  std::uint32_t scalarFrom;
  forEachChunk(
      width, [&](int x, std::uint32_t wanted) { collector.collect(x, wanted); }, scalarFrom);
  std::uint32_t count = collector.count;
  for (int x = static_cast<int>(scalarFrom); x < width; ++x)
    if (classes[x] != classes[x - 1]) starts[count++] = static_cast<std::uint16_t>(x);
  starts[count] = static_cast<std::uint16_t>(width);
  // Each run is written as one 64-bit word (x0, x1, y, class, 0 from the lowest bits).
  static_assert(sizeof(Run) == 8, "a run is written as one 64-bit word");
  const std::uint64_t row = static_cast<std::uint64_t>(y) << 32;
  std::uint32_t n = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint64_t s = starts[k], e = starts[k + 1];
    const std::uint64_t cls = classes[s];
    const std::uint64_t word = s | (e << 16) | row | (cls << 48);
    std::memcpy(out + n, &word, sizeof word);
    n += cls != 0;
  }
  return n;
}

}  // namespace ctab::detail
#endif
