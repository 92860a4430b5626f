// The blob records with AVX2: the compiled scalar loop spent about 40 instructions a
// blob moving fields one at a time, a fifth of pass 6 in speckle (10,000 blobs a
// frame). Here one permute places the six integer fields and one division gives both
// centroid coordinates.
#include "blob_records.h"

#if defined(__x86_64__)
#include <cstddef>
#include <immintrin.h>

#define CTAB_BLOB_TARGET __attribute__((target("avx2")))

namespace ctab::detail {

static_assert(offsetof(LabelStats, area) == 0 && offsetof(LabelStats, negX0) == 8 &&
                  offsetof(LabelStats, twiceSumX) == 16 && offsetof(LabelStats, y0) == 32 &&
                  offsetof(LabelStats, y1) == 36 && offsetof(LabelStats, cls) == 40 &&
                  sizeof(LabelStats) == 48,
              "the loads below read the statistics as 16-byte thirds");
static_assert(offsetof(Blob, cls) == 0 && offsetof(Blob, area) == 4 && offsetof(Blob, x0) == 8 &&
                  offsetof(Blob, y0) == 12 && offsetof(Blob, x1) == 16 &&
                  offsetof(Blob, y1) == 20 && offsetof(Blob, cx) == 24 &&
                  offsetof(Blob, cy) == 32 && offsetof(Blob, runs) == 40,
              "the stores below write the blob as 32 + 16 + 4 bytes");


CTAB_BLOB_TARGET void mergeIntoRootsAvx2(LabelStats* stats, std::uint32_t* parent,
                                         std::uint32_t labels) {
  // Eight parents compared with their own labels at once; the rare non-roots (a few
  // in a hundred even in speckle) one by one.
  const __m256i step = _mm256_set1_epi32(8);
  __m256i own = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  std::uint32_t l = 0;
  for (; l + 8 <= labels; l += 8, own = _mm256_add_epi32(own, step)) {
    const __m256i p = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(parent + l));
    auto moved = ~static_cast<std::uint32_t>(
                     _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(p, own)))) &
                 0xFFu;
    for (; moved; moved &= moved - 1)
      addToRoot(stats, parent, l + static_cast<std::uint32_t>(__builtin_ctz(moved)));
  }
  for (; l < labels; ++l)
    if (parent[l] != l) addToRoot(stats, parent, l);
}

CTAB_BLOB_TARGET std::size_t writeBlobsAvx2(const LabelStats* stats, const std::uint32_t* parent,
                                            std::uint32_t labels, std::uint32_t minArea,
                                            Blob* out) {
  // Lanes of [area runs negX0 x1 | y0 y1 cls _] to the blob's [cls area x0 y0 x1 y1],
  // x0 negated, the class's padding bytes cleared; the last two lanes are the
  // centroid's slot, written after.
  const __m256i order = _mm256_setr_epi32(6, 0, 2, 4, 3, 5, 1, 1);
  const __m256i sign = _mm256_setr_epi32(1, 1, -1, 1, 1, 1, 1, 1);
  const __m256i classByte = _mm256_setr_epi32(0xFF, -1, -1, -1, -1, -1, -1, -1);
  // Sums are below 2^52 (area < 2^32, x < 2^16): as the mantissa of 2^52 they convert
  // exactly, so the quotients are the scalar loop's.
  const __m128i twoTo52Bits = _mm_set1_epi64x(0x4330000000000000);
  const __m128d twoTo52 = _mm_set1_pd(4503599627370496.0);
  std::size_t kept = 0;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const LabelStats& s = stats[l];
    if (parent[l] != l || s.area < minArea) continue;
    const auto* thirds = reinterpret_cast<const __m128i*>(&s);
    const __m256i fields = _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128(thirds)),
                                                   _mm_loadu_si128(thirds + 2), 1);
    const __m256i ints = _mm256_and_si256(
        _mm256_sign_epi32(_mm256_permutevar8x32_epi32(fields, order), sign), classByte);
    const __m128d sums = _mm_sub_pd(
        _mm_castsi128_pd(_mm_or_si128(_mm_loadu_si128(thirds + 1), twoTo52Bits)), twoTo52);
    const double area = s.area;
    Blob* b = out + kept++;
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(b), ints);
    _mm_storeu_pd(&b->cx, _mm_div_pd(sums, _mm_set_pd(area, 2.0 * area)));
    b->runs = s.runs;
  }
  return kept;
}

}  // namespace ctab::detail
#endif
