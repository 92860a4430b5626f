// colourRowToYcbcr for pixels of four bytes (a display's BGRX, a decoder's BGRA or
// RGBA) in AVX2: a live 1280x960 frame in well under a millisecond where the tables
// take 4-5 ms.
//
// Why single-precision floats give the exact result: the conversion's sums, reduced by
// their common factors, are integers of at most 23 bits,
//   Y  = (299 R + 587 G + 114 B + 500) / 1000
//   Cb = (15625 B - 5273 R - 10352 G + 4015625) / 31250
//   Cr = (15625 R - 13084 G - 2541 B + 4015625) / 31250
// (the tables' millionths over 1000 and over 32), so every product and sum is exact in
// a float, and a correctly rounded division followed by truncation is the integer
// quotient: a quotient below an integer k at most 256 lies at least 1/31250 below it,
// more than half a float's spacing there (2^-17), so it never rounds up to k. Cb and
// Cr reach 256 only at the cube's corner and are clamped to 255 as the tables clamp.
#include "colour_row_kernels.h"

#if defined(__x86_64__)
#include <immintrin.h>

namespace ctab::detail {

namespace {

// ka a + kb b + kc c + k, exact: every term is an integer below 2^24.
__attribute__((target("avx2"), always_inline)) inline __m256 sum(__m256 a, float ka, __m256 b,
                                                                 float kb, __m256 c, float kc,
                                                                 __m256 k) {
  return _mm256_add_ps(
      _mm256_add_ps(_mm256_mul_ps(a, _mm256_set1_ps(ka)), _mm256_mul_ps(b, _mm256_set1_ps(kb))),
      _mm256_add_ps(_mm256_mul_ps(c, _mm256_set1_ps(kc)), k));
}

template <bool kBgr>
__attribute__((target("avx2"))) void quadRowToYcbcrAvx2(const std::uint8_t* src, int pixels,
                                                        std::uint8_t* out) {
  const __m256i low = _mm256_set1_epi32(0xFF);
  const __m256 y1000 = _mm256_set1_ps(1000.0f), c31250 = _mm256_set1_ps(31250.0f);
  const __m256 half = _mm256_set1_ps(500.0f), offset = _mm256_set1_ps(4015625.0f);
  const __m256i most = _mm256_set1_epi32(255);
  // Each 128-bit lane's four (Y, Cb, Cr, 0) words to twelve bytes, then four unused.
  const __m256i pack = _mm256_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1, 0,
                                        1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  int i = 0;
  // Each step stores 16 bytes at 3i + 12, four past its 24: keep them inside the row.
  for (; i + 10 <= pixels; i += 8, src += 32, out += 24) {
    const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(src));
    const __m256i first = _mm256_and_si256(v, low);
    const __m256i second = _mm256_and_si256(_mm256_srli_epi32(v, 8), low);
    const __m256i third = _mm256_and_si256(_mm256_srli_epi32(v, 16), low);
    const __m256 r = _mm256_cvtepi32_ps(kBgr ? third : first);
    const __m256 g = _mm256_cvtepi32_ps(second);
    const __m256 b = _mm256_cvtepi32_ps(kBgr ? first : third);
    const __m256i y =
        _mm256_cvttps_epi32(_mm256_div_ps(sum(r, 299.f, g, 587.f, b, 114.f, half), y1000));
    const __m256i cb =
        _mm256_min_epi32(_mm256_cvttps_epi32(_mm256_div_ps(
                             sum(b, 15625.f, r, -5273.f, g, -10352.f, offset), c31250)),
                         most);
    const __m256i cr =
        _mm256_min_epi32(_mm256_cvttps_epi32(_mm256_div_ps(
                             sum(r, 15625.f, g, -13084.f, b, -2541.f, offset), c31250)),
                         most);
    const __m256i words =
        _mm256_or_si256(y, _mm256_or_si256(_mm256_slli_epi32(cb, 8), _mm256_slli_epi32(cr, 16)));
    const __m256i packed = _mm256_shuffle_epi8(words, pack);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm256_castsi256_si128(packed));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 12), _mm256_extracti128_si256(packed, 1));
  }
  colourRowToYcbcrTables(src, pixels - i, 4, kBgr ? ChannelOrder::Bgr : ChannelOrder::Rgb, out);
}

}  // namespace

__attribute__((target("ssse3"))) void tripleRowToQuadSsse3(const std::uint8_t* src, int pixels,
                                                           bool swapRedBlue, std::uint8_t* out) {
  // Four pixels of three bytes to four of four, the fourth 255; B and R swapped or not.
  const __m128i spread = swapRedBlue
                             ? _mm_setr_epi8(2, 1, 0, -1, 5, 4, 3, -1, 8, 7, 6, -1, 11, 10, 9, -1)
                             : _mm_setr_epi8(0, 1, 2, -1, 3, 4, 5, -1, 6, 7, 8, -1, 9, 10, 11, -1);
  const __m128i opaque = _mm_set1_epi32(int(0xFF000000u));
  int i = 0;
  // Each load takes 16 bytes for the 12 it uses: the last one stays inside the row.
  for (; i + 6 <= pixels; i += 4, src += 12, out += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                     _mm_or_si128(_mm_shuffle_epi8(v, spread), opaque));
  }
  for (; i < pixels; ++i, src += 3, out += 4) {
    out[0] = src[swapRedBlue ? 2 : 0];
    out[1] = src[1];
    out[2] = src[swapRedBlue ? 0 : 2];
    out[3] = 255;
  }
}

void quadRowToYcbcrAvx2(const std::uint8_t* src, int pixels, ChannelOrder order,
                        std::uint8_t* out) {
  if (order == ChannelOrder::Bgr)
    quadRowToYcbcrAvx2<true>(src, pixels, out);
  else
    quadRowToYcbcrAvx2<false>(src, pixels, out);
}

}  // namespace ctab::detail

#endif
