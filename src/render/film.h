// Per-pixel sums of samples, for passes that accumulate (the viewer's progressive refinement):
// passes over consecutive sample ranges add into one film. Sums are floats in a huge-page buffer
// (a double film doubled the first touches of fresh memory, which cost more than the render
// itself).
#pragma once

#include "image/image.h"

namespace raycast {

struct Film {
    int width   = 0;
    int height  = 0;
    int samples = 0;       // samples summed into every pixel so far
    Image::Buffer sum;     // width * height * 3 floats, row-major from the top-left pixel; unset
                           // until the first pass (firstSample 0) writes it

    Film() = default;
    Film(int w, int h) : width(w), height(h), sum(static_cast<std::size_t>(w) * h * 3) {}
    Image resolve() const;  // sum / samples (black while samples is 0)
    Image release() &&;     // the same, dividing in place instead of copying
};

}  // namespace raycast
