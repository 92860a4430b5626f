// The camera lighting model (issue 31): how a frame looks under other light, for
// sweeps that judge a table over a range of light and for tables made for a range.
//
// The model, per pixel of 8-bit RGB (the values taken as proportional to the light,
// as a linear sensor's are; a frame's YCbCr is taken to RGB by the inverse BT.601
// equations first and back by rgbToYcbcr after):
//   out_c = min(255, round(v_c * exposure * wb_c * u(x)))
// - exposure: one gain for every channel, clipping at the sensor's white (255);
// - white balance: a shift in kelvin of the light against the 6500 K the camera is
//   balanced for, as the per-channel ratios wb_c of the Planckian radiator's linear
//   sRGB colour at 6500 + shift to its colour at 6500 K (chromaticity by Kim et al.'s
//   cubic spline of the Planckian locus, 1667-25000 K; CIE 1931 xy to linear sRGB),
//   normalised so that green's gain is 1: +600 K is bluer light, -600 K warmer;
// - uneven light: u(x) runs linearly from 1 - gradient at the left edge to
//   1 + gradient at the right (1 everywhere without one).
// At the original light (exposure 1, no shift, no gradient) a frame is unchanged, byte
// for byte, whatever its format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ctab/image.h"
#include "ctab/result.h"

namespace ctab {

struct Lighting {
  double exposure = 1.0;      ///< gain on every channel; 1 is the original light
  double whiteBalance = 0.0;  ///< kelvin: + bluer light than the camera balances for
  double gradient = 0.0;      ///< 0 to below 1: uneven light from left to right

  bool original() const { return exposure == 1.0 && whiteBalance == 0.0 && gradient == 0.0; }
  /// @brief "exposure 0.8, white balance +600 K" for messages and file names.
  std::string describe() const;
};

/// @brief Exposure in (0, 8], white balance in [-4500, 15000] K (the locus model's
/// range around 6500 K), gradient in [0, 1).
Status validate(const Lighting& lighting);

struct ChannelGains {
  double r = 1, g = 1, b = 1;
};

/// @brief The white balance's per-channel gains for a shift in kelvin (green's is 1).
ChannelGains whiteBalanceGains(double shiftKelvin);

/// @brief Relights packed RGB pixels in place: `channels` bytes a pixel (3 or 4, the
/// fourth kept), the first three in `order`, rows `stride` bytes apart.
void relightRgb(std::uint8_t* pixels, int width, int height, int stride, int channels,
                ChannelOrder order, const Lighting& lighting);

/// @brief A frame of any YCbCr format relit, as packed rows of the same format
/// (rowBytes(format, width) each). YUYV's two pixels of a pair are relit apart and
/// share the mean of their chromas; a macro-pixel view relights both of its Ys.
std::vector<std::uint8_t> relightFrame(const ImageView& frame, const Lighting& lighting);

}  // namespace ctab
