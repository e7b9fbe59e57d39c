// Where in a pixel each sample goes. One sample is the pixel centre, exactly as the notes'
// formula; several are stratified: a jittered grid when the count is a square, otherwise
// Latin hypercube (n-rooks) samples, which are stratified along both axes for any count.
// Positions depend only on the pixel and sample index (a hash, no shared generator state), so
// the picture is the same for any thread count and tile order.
#pragma once

#include <cstdint>

namespace raycast {

struct PixelOffset {
    double x, y;  // in [0, 1) across the pixel, from its top-left corner
};

// `pixel` is the pixel's index in the image (row * width + column).
PixelOffset samplePosition(std::uint64_t pixel, int sample, int samplesPerPixel);

}  // namespace raycast
