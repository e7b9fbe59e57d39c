// General quadric v^T M v = 0 from its ten coefficients (the notes' matrix form), optionally
// clipped to an axis-aligned box.
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Quadric {
    // Ax^2 + 2Bxy + 2Cxz + 2Dx + Ey^2 + 2Fyz + 2Gy + Hz^2 + 2Iz + J = 0
    double a, b, c, d, e, f, g, h, i, j;
    bool clipped = false;  // when true only the part inside `box` exists
    Aabb box{};            // the clip box (empty unless clipped)
};

Aabb bounds(const Quadric& quadric);  // the box when clipped, infinite otherwise
bool intersect(const Quadric& quadric, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Quadric& quadric, const Vec3& p, const SurfaceHit& hit);  // normalize(2 M v), xyz part
// As a CSG operand the quadric is the solid where its polynomial is negative, f / |grad f| being
// the distance to first order; a clip box would cut it open, so a clipped quadric is no solid.
double solidDistance(const Quadric& quadric, const Vec3& p);
inline const char* notSolid(const Quadric& quadric) {
    return quadric.clipped ? "a Quadric clipped by BoundsMin/BoundsMax is open (intersect it with a Box instead)" : nullptr;
}

}  // namespace raycast
