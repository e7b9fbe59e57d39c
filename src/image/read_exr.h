// OpenEXR input for readImage (image/read_image.h), through the OpenEXR library.
#pragma once

#include <cstddef>
#include <cstdint>

#include "image/image.h"

namespace raycast {

// Whether the bytes start with OpenEXR's magic number (76 2f 31 01).
inline bool isExr(const std::uint8_t* data, std::size_t size) {
    return size >= 4 && data[0] == 0x76 && data[1] == 0x2f && data[2] == 0x31 && data[3] == 0x01;
}

// The default layer's colour (R, G, B, or luminance and chroma, as OpenEXR's RGBA interface
// reads them) as linear floats; other layers are ignored. Throws Error for a malformed file or
// one of more than maxPixels pixels.
Image decodeExr(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels);

}  // namespace raycast
