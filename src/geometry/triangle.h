// Single triangle, intersected with Moller and Trumbore (JGT 1997), as in the notes.
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Triangle {
    Vec3 v0, v1, v2;  // counter-clockwise seen from the side the normal points to
};

Aabb bounds(const Triangle& triangle);
bool intersect(const Triangle& triangle, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Triangle& triangle, const Vec3& p, const SurfaceHit& hit);  // normalize((v1-v0) x (v2-v0))

}  // namespace raycast
