// Double-precision limits handed to float tests (the BVHs and the float triangle test keep
// their data in float): rounded so that the float test never rejects what the double one keeps.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace raycast {

// The next float above f (not NaN, below +infinity): std::nextafter(f, INFINITY), as a step of
// one in the IEEE bit pattern, which orders like the value within each sign, so a step up for
// positive floats and a step down in magnitude for negative ones (-0 first becomes +0, whose
// next float is the least subnormal). Written out because libm's nextafterf is a call per ray
// on the mesh queries' hot path.
inline float nextUp(float f) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(f == 0 ? 0.0f : f);
    return std::bit_cast<float>(bits + (bits >> 31 ? 0xffffffffu : 1u));
}

// The smallest float not below t: a float test bounded by it never misses a hit below t.
inline float upperFloat(double t) {
    const float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? nextUp(f) : f;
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
