// Unaligned loads of 4 and 8 bytes (little-endian on every target that has fast
// paths), shared by the passes that read windows of pixels and of bit masks. A
// memcpy, which the compiler turns into one load, not a cast: that would break
// alignment and aliasing rules.
#pragma once

#include <cstdint>
#include <cstring>

namespace ctab::detail {

inline std::uint32_t load32(const void* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline std::uint64_t load64(const void* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace ctab::detail
