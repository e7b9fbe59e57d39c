// Linear floats to 8-bit codes: the sRGB transfer curve (IEC 61966-2-1) or plain quantisation.
// The 8-bit writers (PNG, TGA, PPM) share this; float writers (PFM) store linear values as they
// are.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/srgb_curve.h"
#include "image/image.h"
#include "image/write_image.h"

namespace raycast {

// srgbFromLinear (core/srgb_curve.h) is the reference curve, exact but slow; the 8-bit paths
// below use a table that reproduces it.

// round(255 * srgbFromLinear(x)) with x clipped to [0,1]; NaN gives 0.
std::uint8_t srgb8FromLinear(float linear);

// round(255 * x) with x clipped to [0,1], no transfer curve; NaN gives 0.
std::uint8_t quantise8(float linear);

// threshold[k] (k = 1..255): the smallest float whose sRGB code is at least k; [0] is 0. The code of
// x is the number of thresholds at or below it: how the GPU encodes (src/gpu/shaders/resolve.glsl).
std::array<float, 256> srgbCodeThresholds();

// `count` linear values to 8-bit codes through `encoding` (one row at a time for streaming writers).
void encode8Bit(const float* in, std::uint8_t* out, std::size_t count, Encoding encoding);

// The whole image as 8-bit RGB triples, rows from the top, through `encoding`.
std::vector<std::uint8_t> encode8Bit(const Image& image, Encoding encoding);

}  // namespace raycast
