// Axis-aligned bounding box in double precision (scene building); the BVH keeps its own float copy.
#pragma once

#include <limits>

#include "core/vec.h"

namespace raycast {

struct Aabb {
    static constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf};
    Vec3 hi{-inf, -inf, -inf};

    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    bool finite() const { return isFinite(lo) && isFinite(hi); }
    Vec3 centre() const { return 0.5 * (lo + hi); }
    Vec3 extent() const { return hi - lo; }
    void grow(const Vec3& p) { lo = min(lo, p); hi = max(hi, p); }
    void grow(const Aabb& b) { lo = min(lo, b.lo); hi = max(hi, b.hi); }
    double surfaceArea() const {
        if (empty()) return 0;
        Vec3 e = extent();
        return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
};

inline Aabb intersection(const Aabb& a, const Aabb& b) { return {max(a.lo, b.lo), min(a.hi, b.hi)}; }

}  // namespace raycast
