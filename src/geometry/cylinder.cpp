// Ray-cylinder intersection: the side is the infinite cylinder about the axis clipped to the
// slab between the two cap planes, and each cap is a disc in its plane (pbrt-v3 Cylinder, with
// the caps that pbrt leaves to separate discs).
//
// The side is solved in the frame of the axis: with the ray origin and direction projected
// onto the plane perpendicular to the axis, the side is the circle of radius r about the axis,
// so its quadratic is the sphere's, with the same robust discriminant (geometry/quadratic.h).
// A ray parallel to the axis has a zero projected direction: it never meets the side, and still
// meets the caps, whose planes it crosses.
#include "geometry/cylinder.h"

#include <algorithm>
#include <cmath>

#include "geometry/quadratic.h"

namespace raycast {

// The rim of each cap is a circle of radius r in the plane perpendicular to the unit axis a; its
// extent along world axis i is r sqrt(1 - a_i^2) (the bounds of a disc), and the solid lies
// between the two rims.
Aabb bounds(const Cylinder& cylinder) {
    Vec3 a = cylinder.axis;
    double r = cylinder.radius;
    Vec3 rim{r * std::sqrt(std::max(0.0, 1 - a.x * a.x)), r * std::sqrt(std::max(0.0, 1 - a.y * a.y)),
             r * std::sqrt(std::max(0.0, 1 - a.z * a.z))};
    return {min(cylinder.start, cylinder.end) - rim, max(cylinder.start, cylinder.end) + rim};
}

bool intersect(const Cylinder& cylinder, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    const Vec3& axis = cylinder.axis;
    const double height = cylinder.height;
    Vec3 f = ray.origin - cylinder.start;
    double fAxial = dot(f, axis);  // the origin's height above the start cap
    double vAxial = dot(ray.dir, axis);
    Vec3 fRadial = f - fAxial * axis;
    Vec3 vRadial = ray.dir - vAxial * axis;
    double r = cylinder.radius;

    bool found = false;
    double t0, t1, t;
    if (solveSphereQuadratic(fRadial, vRadial, r, tMin, t0, t1)) {
        auto inSlab = [&](double root) {
            double h = fAxial + root * vAxial;
            return h >= 0 && h <= height;
        };
        if (nearestRoot(t0, t1, tMin, tMax, inSlab, t)) {
            hit.t = tMax = t;
            hit.part = Cylinder::side;
            found = true;
        }
    }

    if (cylinder.capped && vAxial != 0) {
        // Each cap plane is crossed once; the crossing is on the cap when it lies within r of
        // the axis. tMax shrinks to the nearest hit so far, so the nearest piece wins.
        auto tryCap = [&](double capHeight, std::uint32_t part) {
            double tCap = (capHeight - fAxial) / vAxial;
            if (tCap > tMin && tCap < tMax && lengthSquared(fRadial + tCap * vRadial) <= r * r) {
                hit.t = tMax = tCap;
                hit.part = part;
                found = true;
            }
        };
        tryCap(0, Cylinder::startCap);
        tryCap(height, Cylinder::endCap);
    }
    return found;
}

Vec3 normalAt(const Cylinder& cylinder, const Vec3& p, const SurfaceHit& hit) {
    const Vec3& a = cylinder.axis;
    if (hit.part == Cylinder::startCap) return -a;
    if (hit.part == Cylinder::endCap) return a;
    Vec3 q = p - cylinder.start;
    return normalize(q - dot(q, a) * a);  // radial direction from the axis
}

double solidDistance(const Cylinder& cylinder, const Vec3& p) {
    const Vec3 q = p - cylinder.start;
    const double h = dot(q, cylinder.axis);
    return std::max({length(q - h * cylinder.axis) - cylinder.radius, -h, h - cylinder.height});
}

}  // namespace raycast
