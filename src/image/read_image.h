// Reading images back, for golden-image tests and image maps: PNG, PFM, JPEG, OpenEXR, TGA and
// binary PPM/PGM, the format chosen by the content's signature, not the extension.
#pragma once

#include <string>

#include "image/image.h"

namespace raycast {

// PNG: 8- or 16-bit, grey, grey+alpha, RGB, RGBA or palette; alpha is dropped and grey is
// replicated to three channels. Values are the codes AS STORED divided by 255 (65535 for 16-bit):
// sRGB-encoded files are NOT linearised, and gAMA/sRGB chunks are ignored, so a file written
// with Encoding::Srgb reads back as its encoded values.
// PFM: colour "PF" and greyscale "Pf", either byte order, scaled by |scale|; linear floats.
// JPEG: baseline or progressive, grey or colour, as codes / 255 like PNG.
// EXR: the default layer's R, G, B (image/read_exr.h); linear floats.
// TGA and PPM/PGM ("P6"/"P5", any maxval): codes / maxval (255 for TGA) like PNG (image/read_stb.h).
// Throws Error naming the path for an unreadable, malformed or unsupported file.
Image readImage(const std::string& path);

// readImage's image, and whether its values are linear floats (PFM, EXR) rather than codes.
struct DecodedImage {
    Image image;
    bool  linear = false;
};
DecodedImage readImageFile(const std::string& path);

}  // namespace raycast
