// Ray-disc intersection: the crossing of the disc's plane (the notes' ray-plane formula
// t = n . (c - o) / (n . v)), kept when its distance from the centre lies between the radii
// (pbrt-v4 Disk, with the inner radius).
#include "geometry/disc.h"

#include <algorithm>
#include <cmath>

namespace raycast {

// The rim is a circle of radius r in the plane perpendicular to the unit normal n; its extent
// along world axis i is r sqrt(1 - n_i^2).
Aabb bounds(const Disc& disc) {
    const Vec3 n = disc.normal;
    const double r = disc.radius;
    const Vec3 rim{r * std::sqrt(std::max(0.0, 1 - n.x * n.x)), r * std::sqrt(std::max(0.0, 1 - n.y * n.y)),
                   r * std::sqrt(std::max(0.0, 1 - n.z * n.z))};
    return {disc.centre - rim, disc.centre + rim};
}

bool intersect(const Disc& disc, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    const double along = dot(disc.normal, ray.dir);
    if (along == 0) return false;  // parallel to the plane: no single crossing
    const double t = dot(disc.normal, disc.centre - ray.origin) / along;
    if (!(t > tMin && t < tMax)) return false;
    const double r2 = lengthSquared(ray.at(t) - disc.centre);
    if (r2 > disc.radius * disc.radius || r2 < disc.innerRadius * disc.innerRadius) return false;
    hit.t = t;
    hit.part = 0;
    return true;
}

Vec3 normalAt(const Disc& disc, const Vec3&, const SurfaceHit&) { return disc.normal; }

}  // namespace raycast
