// Flat disc or annulus: the points of the plane through `centre` perpendicular to `normal` whose
// distance from the centre lies between the inner and the outer radius (the `Disc` block).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Disc {
    Vec3   centre;
    Vec3   normal;       // unit length
    double radius;       // outer, > 0
    double innerRadius;  // 0 <= innerRadius < radius: the hole
};

Aabb bounds(const Disc& disc);
bool intersect(const Disc& disc, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Disc& disc, const Vec3& p, const SurfaceHit& hit);

}  // namespace raycast
