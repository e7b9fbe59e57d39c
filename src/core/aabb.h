// Axis-aligned bounding box in double precision (scene building); the BVH keeps its own float copy.
#pragma once

#include <algorithm>
#include <limits>
#include <utility>

#include "core/ray.h"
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

// Narrows [tNear, tFar] to the ray's parameter interval inside the box, by slabs (Kay and Kajiya
// 1986); false when nothing is left. A ray parallel to a slab is inside it everywhere or
// nowhere; testing that apart avoids 0 * inf = NaN.
inline bool clipToBox(const Aabb& box, const Ray& ray, double& tNear, double& tFar) {
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], v = ray.dir[axis];
        if (v == 0) {
            if (o < box.lo[axis] || o > box.hi[axis]) return false;
            continue;
        }
        double t0 = (box.lo[axis] - o) / v, t1 = (box.hi[axis] - o) / v;
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
    }
    return tNear <= tFar;
}

}  // namespace raycast
