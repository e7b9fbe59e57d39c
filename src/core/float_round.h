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

// A float at or below v (above v), by a relative margin of a few float ulps besides the
// rounding: the float bounds of a BVH over double-precision boxes, whose slab test runs on a
// ray whose origin and direction are rounded to float.
inline float outwardLower(double v) {
    const float f = std::nextafter(static_cast<float>(v), -INFINITY);
    return f - std::fabs(f) * 4.0e-7f;
}
inline float outwardUpper(double v) {
    const float f = std::nextafter(static_cast<float>(v), INFINITY);
    return f + std::fabs(f) * 4.0e-7f;
}

}  // namespace raycast
