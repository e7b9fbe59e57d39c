// Ray-torus intersection as a quartic in the ray parameter, solved by critical-point bracketing
// (geometry/polynomial.h), so a grazing ray's pair of close roots is found or correctly missed.
//
// The quartic's coefficients lose precision when the ray origin is far from the torus, so the
// ray is first rewritten about the point p of its line nearest the centre, with a unit
// direction d: x = centre + p + u d, u = (t - t*) |v|. Then p . d = 0, and with
// I = |p|^2 + R^2 - r^2 and the axial parts pa = p . axis, da = d . axis,
//   F(u) = (u^2 + I)^2 - 4 R^2 (rho_p^2 + 2 (p . d - pa da) u + (1 - da^2) u^2)
//        = u^4 + (2 I - 4 R^2 (1 - da^2)) u^2 + 8 R^2 pa da u + I^2 - 4 R^2 rho_p^2,
// with no cubic term; rho_p^2 = |p|^2 - pa^2. Every root lies within the bounding sphere of
// radius R + r, |u| <= sqrt((R + r)^2 - |p|^2), which is the interval searched: the same for any
// tMin, so the roots of one ray never move with the range asked for (CSG asks a ray again past
// each hit).
#include "geometry/torus.h"

#include <algorithm>
#include <cmath>

#include "geometry/polynomial.h"

namespace raycast {

// The core circle's extent along world axis i is R sqrt(1 - a_i^2); the tube adds r.
Aabb bounds(const Torus& torus) {
    const Vec3 a = torus.axis;
    const double R = torus.majorRadius, r = torus.minorRadius;
    const Vec3 e{R * std::sqrt(std::max(0.0, 1 - a.x * a.x)) + r, R * std::sqrt(std::max(0.0, 1 - a.y * a.y)) + r,
                 R * std::sqrt(std::max(0.0, 1 - a.z * a.z)) + r};
    return {torus.centre - e, torus.centre + e};
}

bool intersect(const Torus& torus, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    const double speed = length(ray.dir);
    if (!(speed > 0)) return false;
    const Vec3 d = ray.dir / speed;
    const Vec3 f = ray.origin - torus.centre;
    const double tNearest = -dot(f, d) / speed;  // t of the point nearest the centre
    const Vec3 p = f - dot(f, d) * d;
    const double R = torus.majorRadius, r = torus.minorRadius;
    const double p2 = lengthSquared(p), outer = R + r;
    if (p2 > outer * outer) return false;  // the line misses the bounding sphere
    const double pa = dot(p, torus.axis), da = dot(d, torus.axis);
    const double R2 = R * R;
    const double I = p2 + R2 - r * r;
    Polynomial<4> quartic;
    quartic.c[4] = 1;
    quartic.c[2] = 2 * I - 4 * R2 * (1 - da * da);
    quartic.c[1] = 8 * R2 * pa * da;
    quartic.c[0] = I * I - 4 * R2 * (p2 - pa * pa);
    // Half the chord of the bounding sphere, padded so that a root where the tube touches the
    // sphere is not cut off by rounding.
    const double half = std::sqrt(outer * outer - p2) * (1 + 1e-9) + 1e-12 * outer;
    double roots[4];
    const int n = rootsIn(quartic, -half, half, roots);
    for (int i = 0; i < n; ++i) {
        const double t = tNearest + roots[i] / speed;
        if (t > tMin && t < tMax) {
            hit.t = t;
            hit.part = 0;
            return true;
        }
    }
    return false;
}

// The direction from the nearest point of the core circle, which is the normalised gradient of
// the quartic on the surface and stays accurate where the gradient's terms nearly cancel.
Vec3 normalAt(const Torus& torus, const Vec3& p, const SurfaceHit&) {
    const Vec3 q = p - torus.centre;
    const Vec3 radial = q - dot(q, torus.axis) * torus.axis;
    const double rho = length(radial);
    if (rho == 0) return normalize(q);  // on the axis (a spindle torus): the axis direction
    const Vec3 core = (torus.majorRadius / rho) * radial;
    const Vec3 n = q - core;
    const double len = length(n);
    return len > 0 ? n / len : Vec3{};
}

double solidDistance(const Torus& torus, const Vec3& p) {
    const Vec3 q = p - torus.centre;
    const double y = dot(q, torus.axis);
    const double rho = length(q - y * torus.axis);
    return std::hypot(rho - torus.majorRadius, y) - torus.minorRadius;
}

}  // namespace raycast
