// Sphere |x - c|^2 = r^2.
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Sphere {
    Vec3 centre;    // c
    double radius;  // r > 0
};

Aabb bounds(const Sphere& sphere);
bool intersect(const Sphere& sphere, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Sphere& sphere, const Vec3& p, const SurfaceHit& hit);

}  // namespace raycast
