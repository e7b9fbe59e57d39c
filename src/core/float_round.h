// Double-precision limits handed to float tests (the BVHs and the float triangle test keep
// their data in float): rounded so that the float test never rejects what the double one keeps.
#pragma once

#include <cmath>

namespace raycast {

// The smallest float not below t: a float test bounded by it never misses a hit below t.
inline float upperFloat(double t) {
    const float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? std::nextafter(f, INFINITY) : f;
}

}  // namespace raycast
