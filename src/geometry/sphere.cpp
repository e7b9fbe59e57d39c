// Ray-sphere intersection: the notes' quadratic |o + t v - c|^2 = r^2, solved with the robust
// discriminant and stable roots of Ray Tracing Gems ch. 7 (geometry/quadratic.h).
#include "geometry/sphere.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/quadratic.h"

namespace raycast {

Aabb bounds(const Sphere& sphere) {
    Vec3 r{sphere.radius, sphere.radius, sphere.radius};
    return {sphere.centre - r, sphere.centre + r};
}

// From inside the sphere t0 < tMin < t1, so the far root (the inside of the far side) is seen.
bool intersect(const Sphere& sphere, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    double t0, t1, t;
    if (!solveSphereQuadratic(ray.origin - sphere.centre, ray.dir, sphere.radius, tMin, t0, t1)) return false;
    if (!nearestRoot(t0, t1, tMin, tMax, t)) return false;
    hit.t = t;
    hit.part = 0;
    return true;
}

double solidDistance(const Sphere& sphere, const Vec3& p) { return length(p - sphere.centre) - sphere.radius; }

TextureCoordinates textureCoordinates(const Sphere& sphere, const Vec3& p) {
    const Vec3 d = p - sphere.centre;
    const double r = length(d);
    if (!(r > 0)) return {};
    const double longitude = std::atan2(d.x, -d.z);  // 0 on the -z side, +pi/2 towards +x
    const double u = longitude / (2 * std::numbers::pi);
    return {u < 0 ? u + 1 : u, 0.5 + std::asin(std::clamp(d.y / r, -1.0, 1.0)) / std::numbers::pi};
}

}  // namespace raycast
