// The kernels behind colourRowToYcbcr: the portable tables, and a vector path for
// four-byte pixels that colourRowToYcbcr picks when the CPU has it; and the widening of
// a decoder's three-byte pixels to the four a display and that path take. Every kernel gives
// the tables' bytes exactly (tests/core/test_colour_row.cpp checks all 16.7 million
// colours).
#pragma once

#include <cstdint>

#include "ctab/image.h"

namespace ctab::detail {

/// @brief The portable conversion: nine table lookups a pixel.
void colourRowToYcbcrTables(const std::uint8_t* src, int pixels, int channels, ChannelOrder order,
                            std::uint8_t* out);

#if defined(__x86_64__)
/// @brief Three-byte pixels to four (the fourth 255), the first and third swapped or
/// not; needs cpuFeatures().ssse3.
void tripleRowToQuadSsse3(const std::uint8_t* src, int pixels, bool swapRedBlue, std::uint8_t* out);
/// @brief Four-byte pixels (the fourth unused) in AVX2; needs cpuFeatures().avx2.
void quadRowToYcbcrAvx2(const std::uint8_t* src, int pixels, ChannelOrder order, std::uint8_t* out);
#endif

}  // namespace ctab::detail
