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
// n is stored unit length (normalised together with d when the scene is built), and it is the
// gradient of n . x + d, so it is already the outward normal. Inline, as the sphere's: out of
// line, the surface point read the returned normal back from memory by loads wider than the
// callee's stores, which the store buffer cannot forward (docs/speed.md, twelfth session).
inline Vec3 normalAt(const Plane& plane, const Vec3&, const SurfaceHit&) { return plane.normal; }
// n . p + d: the signed distance, negative in the half-space n . x + d < 0 (a CSG operand).
inline double solidDistance(const Plane& plane, const Vec3& p) { return dot(plane.normal, p) + plane.distance; }

}  // namespace raycast
