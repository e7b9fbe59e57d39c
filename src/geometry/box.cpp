// Ray-box intersection by slabs (Kay and Kajiya 1986; pbrt-v4 Bounds3::IntersectP): the ray is
// inside the box between the largest entry and the smallest exit over the three axes. The box is
// a solid: a ray from inside sees the face it leaves by. The face is the axis whose slab gave the
// entry (or the exit), so the normal needs no comparison of the hit point with the faces.
#include "geometry/box.h"

#include <algorithm>
#include <cmath>

namespace raycast {

Aabb bounds(const Box& box) { return {box.lo, box.hi}; }

bool intersect(const Box& box, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    double tNear = -Aabb::inf, tFar = Aabb::inf;
    std::uint32_t nearFace = 0, farFace = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const double o = ray.origin[axis], v = ray.dir[axis];
        if (v == 0) {  // parallel to the slab: inside it everywhere or nowhere (and no 0 * inf)
            if (o < box.lo[axis] || o > box.hi[axis]) return false;
            continue;
        }
        const double tLo = (box.lo[axis] - o) / v, tHi = (box.hi[axis] - o) / v;
        const bool entersLow = v > 0;  // a ray going up the axis enters by the lo face
        const double t0 = entersLow ? tLo : tHi, t1 = entersLow ? tHi : tLo;
        if (t0 > tNear) {
            tNear = t0;
            nearFace = Box::face(axis, !entersLow);
        }
        if (t1 < tFar) {
            tFar = t1;
            farFace = Box::face(axis, entersLow);
        }
    }
    if (!(tNear <= tFar)) return false;
    if (tNear > tMin && tNear < tMax) {
        hit.t = tNear;
        hit.part = nearFace;
    } else if (tFar > tMin && tFar < tMax) {
        hit.t = tFar;
        hit.part = farFace;
    } else {
        return false;
    }
    return true;
}

Vec3 normalAt(const Box&, const Vec3&, const SurfaceHit& hit) {
    Vec3 n;
    n[static_cast<int>(hit.part / 2)] = hit.part % 2 ? 1 : -1;
    return n;
}

double solidDistance(const Box& box, const Vec3& p) {
    const Vec3 d = abs(p - 0.5 * (box.lo + box.hi)) - 0.5 * (box.hi - box.lo);
    return length(max(d, Vec3{})) + std::min(maxComponent(d), 0.0);
}

}  // namespace raycast
