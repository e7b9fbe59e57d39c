// Ray-plane intersection as in the notes: substituting x(t) = o + t v into n . x + d = 0 gives
// t = -(n . o + d) / (n . v).
#include "geometry/plane.h"

#include <cmath>

namespace raycast {

Aabb bounds(const Plane&) {
    constexpr double inf = Aabb::inf;
    return {{-inf, -inf, -inf}, {inf, inf, inf}};
}

bool intersect(const Plane& plane, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    double denominator = dot(plane.normal, ray.dir);
    if (denominator == 0) return false;  // parallel: no crossing (or the ray lies in the plane)
    const double numerator = -(dot(plane.normal, ray.origin) + plane.distance);
    // A ray heading away from the plane (or starting on it) crosses it at t <= 0, whatever the
    // quotient rounds to: known from the signs, without the division, when tMin >= 0 (most
    // shadow and reflection rays of a floor point away from it).
    if (tMin >= 0 && (numerator == 0 || std::signbit(numerator) != std::signbit(denominator))) return false;
    double t = numerator / denominator;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0;
    return true;
}

}  // namespace raycast
