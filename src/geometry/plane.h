// Plane n . x + d = 0 (the notes' ray-plane intersection: t = -(n . o + d) / (n . v)).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Plane {
    Vec3 normal;      // unit n (normalised together with the distance when built)
    double distance;  // d
};

Aabb bounds(const Plane& plane);
bool intersect(const Plane& plane, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Plane& plane, const Vec3& p, const SurfaceHit& hit);
// n . p + d: the signed distance, negative in the half-space n . x + d < 0 (a CSG operand).
inline double solidDistance(const Plane& plane, const Vec3& p) { return dot(plane.normal, p) + plane.distance; }

}  // namespace raycast
