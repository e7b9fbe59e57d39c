// Ray-cone intersection. In the frame of the axis (unit a from start, height H), a point at
// height h and distance rho from the axis is on the side when rho = r(h) = r0 + k h, k =
// (r1 - r0) / H, 0 <= h <= H. With the ray's origin f = o - start and direction v split into
// axial parts (fa, va) and radial parts (fr, vr), rho^2 = r(h)^2 is the quadratic
//   (|vr|^2 - k^2 va^2) t^2 + 2 (fr.vr - k va (r0 + k fa)) t + |fr|^2 - (r0 + k fa)^2 = 0,
// whose roots with r(h) >= 0 and h in [0, H] lie on the truncated side (the other nappe, where
// r(h) < 0, lies beyond the apex and outside [0, H] for radii >= 0). Its discriminant is taken
// with one rounding (geometry/quadratic.h). A ray along a generator of the cone makes the
// leading coefficient vanish and leaves the linear root. Each cap is a disc in its plane.
//
// The apex of a pointed cone is a point of the side (rho = 0 = r(h)); there the normal has no
// unique value, and the one returned is the axis's direction away from the cone.
#include "geometry/cone.h"

#include <algorithm>
#include <cmath>

#include "geometry/quadratic.h"

namespace raycast {

namespace {

struct Frame {
    Vec3   axis;    // unit, start to end
    double height;  // H
    double slope;   // k = dr/dh
};

Frame frameOf(const Cone& cone) {
    const Vec3 d = cone.end - cone.start;
    const double h = length(d);
    return {d / h, h, (cone.endRadius - cone.startRadius) / h};
}

Vec3 rimExtent(const Vec3& a, double r) {
    return {r * std::sqrt(std::max(0.0, 1 - a.x * a.x)), r * std::sqrt(std::max(0.0, 1 - a.y * a.y)),
            r * std::sqrt(std::max(0.0, 1 - a.z * a.z))};
}

}  // namespace

// The solid is the hull of its two end circles.
Aabb bounds(const Cone& cone) {
    const Vec3 a = frameOf(cone).axis;
    Aabb box;
    const Vec3 e0 = rimExtent(a, cone.startRadius), e1 = rimExtent(a, cone.endRadius);
    box.grow(cone.start - e0);
    box.grow(cone.start + e0);
    box.grow(cone.end - e1);
    box.grow(cone.end + e1);
    return box;
}

bool intersect(const Cone& cone, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    const Frame frame = frameOf(cone);
    const Vec3 f = ray.origin - cone.start;
    const double fa = dot(f, frame.axis), va = dot(ray.dir, frame.axis);
    const Vec3 fr = f - fa * frame.axis, vr = ray.dir - va * frame.axis;
    const double k = frame.slope, r0 = cone.startRadius;
    const double rf = r0 + k * fa;  // the cone's radius at the origin's height
    const double a = lengthSquared(vr) - k * k * va * va;
    const double b = 2 * (dot(fr, vr) - k * va * rf);
    const double c = lengthSquared(fr) - rf * rf;
    const auto onSide = [&](double t) {
        const double h = fa + t * va;
        return h >= 0 && h <= frame.height;
    };

    bool found = false;
    double t0, t1, t;
    // |a| below this share of the terms it is the difference of is rounding: the ray runs along
    // a generator, and the quadratic degenerates to its linear part.
    const bool linear = std::fabs(a) <= 1e-12 * (lengthSquared(vr) + k * k * va * va);
    if (linear) {
        if (b != 0 && nearestRoot(-c / b, -c / b, tMin, tMax, onSide, t)) found = true;
    } else if (solveQuadratic(a, b, c, discriminant(a, b, c), t0, t1) && nearestRoot(t0, t1, tMin, tMax, onSide, t)) {
        found = true;
    }
    if (found) {
        hit.t = tMax = t;
        hit.part = Cone::side;
    }
    if (cone.capped && va != 0) {
        const auto tryCap = [&](double capHeight, double radius, std::uint32_t part) {
            if (radius == 0) return;  // the apex: a point, no disc
            const double tCap = (capHeight - fa) / va;
            if (tCap > tMin && tCap < tMax && lengthSquared(fr + tCap * vr) <= radius * radius) {
                hit.t = tMax = tCap;
                hit.part = part;
                found = true;
            }
        };
        tryCap(0, cone.startRadius, Cone::startCap);
        tryCap(frame.height, cone.endRadius, Cone::endCap);
    }
    return found;
}

// The side's outward normal is the gradient of rho - r(h): the unit radial direction minus k
// times the axis, normalised.
Vec3 normalAt(const Cone& cone, const Vec3& p, const SurfaceHit& hit) {
    const Frame frame = frameOf(cone);
    if (hit.part == Cone::startCap) return -frame.axis;
    if (hit.part == Cone::endCap) return frame.axis;
    const Vec3 q = p - cone.start;
    const Vec3 radial = q - dot(q, frame.axis) * frame.axis;
    const double rho = length(radial);
    if (rho == 0) return frame.slope > 0 ? -frame.axis : frame.axis;  // the apex
    return normalize(radial / rho - frame.slope * frame.axis);
}

// The largest of the side's and the two cap planes' signed distances: the side's is (rho -
// r(h)) cos(angle of the side), exact for the infinite cone, so the maximum is exact away from
// the rims and never smaller in magnitude than the distance near the surface.
double solidDistance(const Cone& cone, const Vec3& p) {
    const Frame frame = frameOf(cone);
    const Vec3 q = p - cone.start;
    const double h = dot(q, frame.axis);
    const double rho = length(q - h * frame.axis);
    const double sideDistance = (rho - (cone.startRadius + frame.slope * h)) / std::sqrt(1 + frame.slope * frame.slope);
    return std::max({sideDistance, -h, h - frame.height});
}

}  // namespace raycast
