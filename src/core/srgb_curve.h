// The sRGB transfer curve of IEC 61966-2-1 and its inverse, exact (one pow per value): the image
// writers' 8-bit tables are built from it (image/srgb.h), and colour tables given in sRGB (the
// element and chain colours of molecules) are decoded by it.
#pragma once

namespace raycast {

// The encoding curve for a linear value in [0,1].
double srgbFromLinear(double linear);
// Its inverse, the decoding curve, for an encoded value in [0,1].
double linearFromSrgb(double encoded);

}  // namespace raycast
