// The CPU features the fast paths need (the segmenter's, the colour conversion's), read once at run time, and which
// features each path is built for (the target attributes of its functions): one home,
// so that a kernel is never chosen on a CPU that lacks one of its instructions. The
// portable C path needs none.
#pragma once

namespace ctab::detail {

struct CpuFeatures {
  bool ssse3 = false, bmi1 = false, bmi2 = false, avx2 = false;
  bool avx512f = false, avx512bw = false, avx512vl = false, avx512vbmi2 = false;
};

/// @brief This CPU's features (all false off x86-64), detected once.
const CpuFeatures& cpuFeatures();

// Each fast path and the features its code is compiled with.

/// Row kernels: classification by PEXT (BMI2).
constexpr bool supportsRowKernelsBmi2(const CpuFeatures& f) { return f.bmi2; }
/// Row kernels: PEXT classification and the AVX2 run encoder.
constexpr bool supportsRowKernelsAvx2(const CpuFeatures& f) { return f.avx2 && f.bmi2; }
/// Row kernels: the AVX-512 run encoder (F, BW, VL and VBMI2's compress) on top.
constexpr bool supportsRowKernelsAvx512(const CpuFeatures& f) {
  return supportsRowKernelsAvx2(f) && f.avx512f && f.avx512bw && f.avx512vl && f.avx512vbmi2;
}
/// The labelling sweep's pixel rows: AVX2 compares, BMI1 TZCNT and BMI2 BZHI.
constexpr bool supportsLabelSweepAvx2(const CpuFeatures& f) { return f.avx2 && f.bmi1 && f.bmi2; }
/// The blob records: AVX2 loads, permutes and stores.
constexpr bool supportsBlobRecordsAvx2(const CpuFeatures& f) { return f.avx2; }
/// colourRowToYcbcr's four-byte pixels: AVX2 integer and float arithmetic.
constexpr bool supportsColourRowAvx2(const CpuFeatures& f) { return f.avx2; }
/// Live frames' three-byte pixels widened to four: SSSE3's byte shuffle.
constexpr bool supportsPixelWideningSsse3(const CpuFeatures& f) { return f.ssse3; }

}  // namespace ctab::detail
