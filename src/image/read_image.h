// Reading images back, for golden-image tests: PNG, PFM, JPEG and OpenEXR, the format chosen by the
// content's signature, not the extension.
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
// Throws Error naming the path for an unreadable, malformed or unsupported file.
Image readImage(const std::string& path);

}  // namespace raycast
