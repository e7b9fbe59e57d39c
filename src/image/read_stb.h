// TGA and binary PPM/PGM input for readImage (image/read_image.h), through stb_image (Debian's
// libstb-dev), compiled here with those two formats only.
#pragma once

#include <cstddef>
#include <cstdint>

#include "image/image.h"

namespace raycast {

// Whether the bytes look like a netpbm "P5" or "P6" file, or a TGA header (no signature: the
// colour-map flag, the image type and the pixel depth must be ones TGA defines).
bool isPnmOrTga(const std::uint8_t* data, std::size_t size);

// The pixels as codes / maxval (255 for TGA), grey replicated to three channels, alpha dropped.
// Throws Error with stb_image's reason for a malformed file or one of more than maxPixels pixels.
Image decodePnmOrTga(const std::uint8_t* data, std::size_t size, std::uint64_t maxPixels);

}  // namespace raycast
