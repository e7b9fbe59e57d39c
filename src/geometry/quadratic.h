// The stable quadratic shared by the sphere, the cylinder's side and the quadric.
//
// Roots of a t^2 + b t + c = 0 are taken as q = -(b + sign(b) sqrt(disc)) / 2, t0 = c / q,
// t1 = q / a (Numerical Recipes 5.6; pbrt-v4 Quadratic; Ray Tracing Gems ch. 7, "Precision
// Improvements for Ray/Sphere Intersection"): the sum b + sign(b) sqrt(disc) never cancels,
// so the root nearer zero keeps full precision where the textbook -b +- sqrt(disc) loses it.
// The caller supplies the discriminant b^2 - 4ac, because how to compute it without
// cancellation depends on the surface (a geometric form for spheres, an fma form otherwise).
#pragma once

#include <cmath>
#include <initializer_list>
#include <utility>

#include "core/vec.h"

namespace raycast {

// Sets t0 <= t1 and returns true when the roots are real. A discriminant of exactly 0 gives the
// double root of a tangent ray; a negative (or NaN) one is a miss. Requires a != 0.
inline bool solveQuadratic(double a, double b, double c, double disc, double& t0, double& t1) {
    if (!(disc >= 0)) return false;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    if (q == 0) {
        // b = 0 and disc = 0, hence c = 0: the double root is t = 0, and c / q would be 0 / 0.
        t0 = t1 = 0;
        return true;
    }
    t0 = c / q;
    t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    return true;
}

// b^2 - 4ac with a single rounding error, using Kahan's fma difference of products (pbrt-v4
// DifferenceOfProducts): the naive form cancels catastrophically near tangency.
inline double discriminant(double a, double b, double c) {
    double ac4 = 4 * a * c;
    double error = std::fma(-4 * a, c, ac4);  // exact rounding error of 4ac
    return std::fma(b, b, -ac4) + error;
}

// Ray f + t v against the sphere |x| = r centred at the origin, f being the ray origin relative
// to the centre. Used by the sphere, and by the cylinder with f and v projected onto the plane
// perpendicular to its axis (where the side is a circle). a = |v|^2, b = 2 f.v, c = |f|^2 - r^2,
// and the discriminant b^2 - 4ac = 4a (r^2 - |f - (f.v / a) v|^2) (Ray Tracing Gems ch. 7,
// eq. 7.5; pbrt-v4 Sphere::BasicIntersect), written 4a (r - l)(r + l) as pbrt does: the
// perpendicular distance l of the centre from the line is computed directly instead of as the
// small difference of two large squares, so far-away and tiny spheres keep their precision.
// Callers take only roots beyond tMin: when tMin >= 0, an origin outside (c > 0) with the ray
// heading away (b > 0) has both roots <= 0 (q < 0, so c / q and q / a are), and that is known
// before any division or sqrt: false then (the rays spawned outward from the surface itself).
inline bool solveSphereQuadratic(const Vec3& f, const Vec3& v, double r, double tMin, double& t0, double& t1) {
    double a = lengthSquared(v);
    if (a == 0) return false;
    double b = 2 * dot(f, v);
    double c = lengthSquared(f) - r * r;
    if (tMin >= 0 && b > 0 && c > 0) return false;
    // l is the distance from the centre to the ray's line; l > r is a miss, known before any sqrt.
    const double l2 = lengthSquared(f - (0.5 * b / a) * v);
    if (l2 > r * r) return false;
    const double l = std::sqrt(l2);
    return solveQuadratic(a, b, c, 4 * a * (r - l) * (r + l), t0, t1);
}

// The nearer of the roots t0 <= t1 that lies in (tMin, tMax) and that `accept` keeps (a clip to
// a finite piece of the surface: when the nearer root is clipped away the farther one may
// still be seen, e.g. the inside of an open cylinder).
template <class Accept>
bool nearestRoot(double t0, double t1, double tMin, double tMax, Accept accept, double& t) {
    for (double root : {t0, t1}) {
        if (root > tMin && root < tMax && accept(root)) {
            t = root;
            return true;
        }
    }
    return false;
}

inline bool nearestRoot(double t0, double t1, double tMin, double tMax, double& t) {
    return nearestRoot(t0, t1, tMin, tMax, [](double) { return true; }, t);
}

}  // namespace raycast
