// The portable row kernels: the reference that every fast path must equal.
#include "row_kernels.h"

namespace ctab::detail {

void ClassifyRow_YCbCr444_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                            int width) {
  for (int x = 0; x < width; ++x, src += 3)
    dst[x] = table[cellIndex(src[0], src[1], src[2])];
}

void ClassifyRow_YUYV_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                        int width) {
  for (int x = 0; x < width; x += 2, src += 4) {
    dst[x] = table[cellIndex(src[0], src[1], src[3])];
    dst[x + 1] = table[cellIndex(src[2], src[1], src[3])];
  }
}

void ClassifyRow_YUYVMacro_C(const std::uint8_t* src, const ClassBits* table, ClassBits* dst,
                             int width) {
  for (int x = 0; x < width; ++x, src += 4)
    dst[x] = table[cellIndex(src[0], src[1], src[3])];
}

std::uint32_t EncodeRuns_C(const ClassBits* classes, int width, std::uint16_t y, Run* out,
                           std::uint16_t*) {
  std::uint32_t n = 0;
  int start = 0;
  for (int x = 1; x <= width; ++x) {
    if (x < width && classes[x] == classes[start]) continue;
    if (classes[start] != 0)
      out[n++] = Run{static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(x), y,
                     classes[start], 0};
    start = x;
  }
  return n;
}

}  // namespace ctab::detail
