// 8-bit sRGB codes back to linear values: the inverse of image/srgb.h's encoding, so that what
// the window shows (sRGB codes read back from the screen) is saved as a PNG tagged sRGB, with
// the same codes, like every other picture the project writes.
#pragma once

#include <cmath>
#include <cstdint>

namespace raycast {

// The IEC 61966-2-1 decoding curve at code / 255.
inline float linearFromSrgb8(std::uint8_t code) {
    const double c = code / 255.0;
    return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

}  // namespace raycast
