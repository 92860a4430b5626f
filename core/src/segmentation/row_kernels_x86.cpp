// x86 row kernels. Each function carries its own target attribute, so this file
// builds without -m flags and the dispatcher calls a kernel only on a CPU that has
// its instructions.
#include "row_kernels.h"
#include "unaligned_loads.h"

#if defined(CTAB_HAS_X86_KERNELS)
#include <cstring>
#include <immintrin.h>

namespace ctab::detail {

// The table is reordered to [Cr][Cb][Y] (reorderForPext), so that one PEXT of the
// little-endian word `Y Cb Cr x` keeps the six high bits of each channel and packs
// them into the index Y | Cb << 6 | Cr << 12 directly. Unrolled: the loop's own
// instructions were a third of the work per pixel.
__attribute__((target("bmi2"))) void ClassifyRow_YCbCr444_BMI2(const std::uint8_t* src,
                                                               const ClassBits* table,
                                                               ClassBits* dst, int width) {
  int x = 0;
  // One 8-byte load serves two pixels (one load fewer per pair was 11% of the time).
  // It reads 2 bytes beyond the pair, so the last pixels go one at a time.
#pragma GCC unroll 4
  for (; x + 3 <= width; x += 2, src += 6) {
    const std::uint64_t pair = load64(src);
    dst[x] = table[_pext_u64(pair, 0x0000000000FCFCFCull)];
    dst[x + 1] = table[_pext_u64(pair, 0x0000FCFCFC000000ull)];
  }
  for (; x < width; ++x, src += 3)
    dst[x] = table[(src[0] >> 2) | (src[1] >> 2) << 6 | (src[2] >> 2) << 12];
}

// `Y0 Cb Y1 Cr`: PEXT of Y0, Cb and Cr gives the first pixel's index; the second
// pixel's differs only in its six Y bits.
__attribute__((target("bmi2"))) void ClassifyRow_YUYV_BMI2(const std::uint8_t* src,
                                                           const ClassBits* table, ClassBits* dst,
                                                           int width) {
#pragma GCC unroll 4
  for (int x = 0; x < width; x += 2, src += 4) {
    const std::uint32_t index0 = _pext_u32(load32(src), 0xFC00FCFCu);
    dst[x] = table[index0];
    dst[x + 1] = table[(index0 & ~0x3Fu) | (src[2] >> 2)];
  }
}

__attribute__((target("bmi2"))) void ClassifyRow_YUYVMacro_BMI2(const std::uint8_t* src,
                                                                const ClassBits* table,
                                                                ClassBits* dst, int width) {
#pragma GCC unroll 8
  for (int x = 0; x < width; ++x, src += 4)
    dst[x] = table[_pext_u32(load32(src), 0xFC00FCFCu)];
}

// Run starts are where a class differs from its left neighbour, found 32 pixels at a
// time. The last chunk of a row is taken again at width-32, masked to the pixels not
// yet seen, so no scalar tail is left (it was a tenth of the time at 640 wide).
namespace {

// Bit i set when pixel x+i starts a run, for the chunk [x, x+32), x >= 1.
__attribute__((target("avx2"), always_inline)) inline std::uint32_t runStartsAvx2(
    const ClassBits* classes, int x) {
  const __m256i cur = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x));
  const __m256i left = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x - 1));
  return ~static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(cur, left)));
}

// The mask of the last, overlapping chunk: only pixels from `seen` on are new.
inline std::uint32_t unseenFrom(int chunk, int seen) {
  return ~((1u << (seen - chunk)) - 1u);
}

// Writes the x of each run start in [x, x+32) (those in `wanted`) to out and its class
// to cls, in order, and returns how many. Writes 64 bytes at out and 32 at cls
// whatever the count.
__attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi2,popcnt"),
               always_inline)) inline std::uint32_t
compressRunStarts(const ClassBits* classes, int x, std::uint32_t wanted, __m512i lane,
                  std::uint16_t* out, ClassBits* cls) {
  const __m256i cur = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x));
  const __m256i left = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(classes + x - 1));
  const __mmask32 differ = _mm256_cmpneq_epi8_mask(cur, left) & wanted;
  const __m512i xs = _mm512_add_epi16(lane, _mm512_set1_epi16(static_cast<short>(x)));
  _mm512_storeu_si512(out, _mm512_maskz_compress_epi16(differ, xs));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(cls), _mm256_maskz_compress_epi8(differ, cur));
  return static_cast<std::uint32_t>(_mm_popcnt_u32(differ));
}

}  // namespace

__attribute__((target("avx2,bmi"))) std::uint32_t EncodeRuns_AVX2(const ClassBits* classes,
                                                                  int width, std::uint16_t y,
                                                                  Run* out, std::uint16_t*) {
  std::uint32_t n = 0;
  int start = 0;
  auto emit = [&](int end) {
    const ClassBits cls = classes[start];
    out[n] = Run{static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(end), y, cls, 0};
    n += cls != 0;  // branch-free: runs of none are overwritten by the next
    start = end;
  };
  int x = 1;
  for (; x + 32 <= width; x += 32)
    for (std::uint32_t m = runStartsAvx2(classes, x); m; m &= m - 1)
      emit(x + __builtin_ctz(m));
  if (x < width && width >= 33) {
    const int last = width - 32;
    for (std::uint32_t m = runStartsAvx2(classes, last) & unseenFrom(last, x); m; m &= m - 1)
      emit(last + __builtin_ctz(m));
  } else {
    for (; x < width; ++x)
      if (classes[x] != classes[x - 1]) emit(x);
  }
  emit(width);
  return n;
}

// With AVX-512 the run starts of 32 pixels and their classes are compressed into two
// lists; the runs are then built from those lists eight at a time (x0, x1, y and class
// widened into 64-bit lanes) and the runs of none compressed away, without a branch
// or a load per run (the scalar loop was a third of the encoder in speckle).
__attribute__((target("avx512f,avx512bw,avx512vl,avx512vbmi2,bmi,bmi2,popcnt"))) std::uint32_t
EncodeRuns_AVX512(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                  std::uint16_t* starts) {
  const __m512i lane = _mm512_set_epi16(31, 30, 29, 28, 27, 26, 25, 24, 23, 22, 21, 20, 19, 18, 17,
                                        16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  // The classes' list lies behind the starts' (encodeScratchSize has room for both).
  auto* startClass = reinterpret_cast<ClassBits*>(starts + width + 64);
  std::uint32_t count = 0;
  starts[count] = 0;
  startClass[count++] = classes[0];
  int x = 1;
  for (; x + 32 <= width; x += 32)
    count += compressRunStarts(classes, x, ~0u, lane, starts + count, startClass + count);
  if (x < width && width >= 33) {
    count += compressRunStarts(classes, width - 32, unseenFrom(width - 32, x), lane, starts + count,
                               startClass + count);
  } else {
    for (; x < width; ++x)
      if (classes[x] != classes[x - 1]) {
        starts[count] = static_cast<std::uint16_t>(x);
        startClass[count++] = classes[x];
      }
  }
  starts[count] = static_cast<std::uint16_t>(width);
  // Each run is one 64-bit word (x0, x1, y, class, 0 from the lowest bits).
  static_assert(sizeof(Run) == 8, "a run is written as one 64-bit word");
  const std::uint64_t row = static_cast<std::uint64_t>(y) << 32;
  const __m512i rowLanes = _mm512_set1_epi64(static_cast<long long>(row));
  std::uint32_t n = 0, k = 0;
  // Eight runs at a time: n <= k, so the 64-byte store stays inside the row's room.
  // The zero-masked forms throughout: GCC 12 warns of the undefined vector inside the
  // plain ones.
  constexpr __mmask8 kAll = 0xff;
  for (; k + 8 <= count; k += 8) {
    const __m512i x0 = _mm512_maskz_cvtepu16_epi64(
        kAll, _mm_loadu_si128(reinterpret_cast<const __m128i*>(starts + k)));
    const __m512i x1 = _mm512_maskz_cvtepu16_epi64(
        kAll, _mm_loadu_si128(reinterpret_cast<const __m128i*>(starts + k + 1)));
    const __m512i cls = _mm512_maskz_cvtepu8_epi64(
        kAll, _mm_loadl_epi64(reinterpret_cast<const __m128i*>(startClass + k)));
    const __m512i word =
        _mm512_or_si512(_mm512_or_si512(x0, _mm512_maskz_slli_epi64(kAll, x1, 16)),
                        _mm512_or_si512(rowLanes, _mm512_maskz_slli_epi64(kAll, cls, 48)));
    const __mmask8 kept = _mm512_test_epi64_mask(cls, cls);
    _mm512_storeu_si512(out + n, _mm512_maskz_compress_epi64(kept, word));
    n += static_cast<std::uint32_t>(_mm_popcnt_u32(kept));
  }
  for (; k < count; ++k) {
    const std::uint64_t s = starts[k], e = starts[k + 1];
    const std::uint64_t cls = startClass[k];
    const std::uint64_t word = s | (e << 16) | row | (cls << 48);
    std::memcpy(out + n, &word, sizeof word);
    n += cls != 0;
  }
  return n;
}

}  // namespace ctab::detail
#endif
