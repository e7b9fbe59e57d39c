// Ray-triangle intersection of Moller and Trumbore (JGT 1997), as in the notes: solve
// o + t v = (1 - u - v) x0 + u x1 + v x2 for (t, u, v) by Cramer's rule.
#include "geometry/triangle.h"

#include <cmath>
#include <limits>

namespace raycast {

Aabb bounds(const Triangle& triangle) {
    Aabb box;
    box.grow(triangle.v0);
    box.grow(triangle.v1);
    box.grow(triangle.v2);
    return box;
}

bool intersect(const Triangle& triangle, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    Vec3 e1 = triangle.v1 - triangle.v0;
    Vec3 e2 = triangle.v2 - triangle.v0;
    Vec3 h = cross(ray.dir, e2);
    double det = dot(e1, h);  // the triple product [e1, v, e2]; its sign tells the face, so no culling

    // The notes reject |det| < 0.00001, which depends on the triangle's size and the ray's length
    // (a triangle 0.001 across would never be hit). det = |e1||e2||v| times the sine-like factor
    // of the ray's angle with the plane, so compare it with that scale instead: the ray is
    // parallel when det vanishes within a few rounding errors of its own magnitude.
    double scale = length(e1) * length(e2) * length(ray.dir);
    if (!(std::fabs(det) > 8 * std::numeric_limits<double>::epsilon() * scale)) return false;

    double inverse = 1 / det;
    Vec3 s = ray.origin - triangle.v0;
    double u = inverse * dot(s, h);
    if (u < 0 || u > 1) return false;
    Vec3 q = cross(s, e1);
    double v = inverse * dot(ray.dir, q);
    if (v < 0 || u + v > 1) return false;
    double t = inverse * dot(e2, q);
    if (!(t > tMin && t < tMax)) return false;

    hit.t = t;
    hit.part = 0;
    hit.u = u;
    hit.v = v;
    return true;
}

Vec3 normalAt(const Triangle& triangle, const Vec3&, const SurfaceHit&) {
    return normalize(cross(triangle.v1 - triangle.v0, triangle.v2 - triangle.v0));
}

}  // namespace raycast
