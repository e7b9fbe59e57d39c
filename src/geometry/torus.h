// Torus about an axis: with q = x - centre, its height y = q . axis and its distance rho from the
// axis, (|q|^2 + R^2 - r^2)^2 - 4 R^2 rho^2 = 0, the points at distance r from the circle of
// radius R about the axis (the `Torus` block).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Torus {
    Vec3   centre;
    Vec3   axis = {0, 1, 0};  // unit length
    double majorRadius;       // R > 0
    double minorRadius;       // r > 0
};

Aabb bounds(const Torus& torus);
bool intersect(const Torus& torus, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Torus& torus, const Vec3& p, const SurfaceHit& hit);  // outward
// The signed distance from the surface, negative inside (exact), for CSG.
double solidDistance(const Torus& torus, const Vec3& p);

}  // namespace raycast
