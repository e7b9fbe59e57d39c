// 8-bit sRGB codes back to linear values: the inverse of image/srgb.h's encoding, so that what
// the window shows (sRGB codes read back from the screen) is saved as a PNG tagged sRGB, with
// the same codes, like every other picture the project writes.
#pragma once

#include <cstdint>

#include "core/srgb_curve.h"

namespace raycast {

// The IEC 61966-2-1 decoding curve at code / 255.
inline float linearFromSrgb8(std::uint8_t code) { return static_cast<float>(linearFromSrgb(code / 255.0)); }

}  // namespace raycast
