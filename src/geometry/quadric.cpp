// Ray-quadric intersection: substituting the homogeneous ray point o + t d, with o = (o, 1)
// and d = (d, 0), into v^T M v = 0 gives a t^2 + b t + c = 0 with a = d^T M d, b = 2 d^T M o,
// c = o^T M o. It is solved with the stable quadratic of geometry/quadratic.h; where a vanishes
// (planes, a ray parallel to a cone's generator or a cylinder's axis) it is linear.
#include "geometry/quadric.h"

#include <cmath>
#include <limits>
#include <utility>

#include "geometry/quadratic.h"

namespace raycast {

namespace {

// M w for w = (x, y, z, w): the rows of the symmetric matrix of the notes' matrix form.
struct Vec4 {
    double x, y, z, w;
};

Vec4 apply(const Quadric& m, const Vec3& p, double w) {
    return {m.a * p.x + m.b * p.y + m.c * p.z + m.d * w,
            m.b * p.x + m.e * p.y + m.f * p.z + m.g * w,
            m.c * p.x + m.f * p.y + m.h * p.z + m.i * w,
            m.d * p.x + m.g * p.y + m.i * p.z + m.j * w};
}

double dot(const Vec3& p, double w, const Vec4& q) { return p.x * q.x + p.y * q.y + p.z * q.z + w * q.w; }

}  // namespace

Aabb bounds(const Quadric& quadric) {
    if (quadric.clipped) return quadric.box;
    constexpr double inf = Aabb::inf;
    return {{-inf, -inf, -inf}, {inf, inf, inf}};
}

bool intersect(const Quadric& quadric, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    // Clipped, only roots inside the box count: restrict [tMin, tMax] to the box's interval first
    // (a ray missing the box is rejected before any root is found), then a root outside the box
    // is passed over for the other one.
    double tNear = -std::numeric_limits<double>::infinity();
    double tFar = std::numeric_limits<double>::infinity();
    if (quadric.clipped && !clipToBox(quadric.box, ray, tNear, tFar)) return false;
    if (std::max(tMin, tNear) > std::min(tMax, tFar)) return false;
    auto inBox = [&](double t) { return t >= tNear && t <= tFar; };

    const Vec3& o = ray.origin;
    const Vec3& d = ray.dir;
    Vec4 md = apply(quadric, d, 0);
    double a = dot(d, 0, md);
    double b = 2 * dot(o, 1, md);  // d^T M o = o^T M d, M being symmetric
    double c = dot(o, 1, apply(quadric, o, 1));

    // a is zero when it is no larger than the rounding error of its own evaluation (the bound
    // gamma_n sum |terms| of Higham, ch. 3), measured on the terms |M_ij d_i d_j|: relative to
    // the coefficients' and the direction's scale, so independent of the scene's units.
    Vec3 ad = abs(d);
    double aScale = std::fabs(quadric.a) * ad.x * ad.x + std::fabs(quadric.e) * ad.y * ad.y +
                    std::fabs(quadric.h) * ad.z * ad.z +
                    2 * (std::fabs(quadric.b) * ad.x * ad.y + std::fabs(quadric.c) * ad.x * ad.z +
                         std::fabs(quadric.f) * ad.y * ad.z);
    double t0, t1;
    if (std::fabs(a) <= 16 * std::numeric_limits<double>::epsilon() * aScale) {
        if (b == 0) return false;  // no linear term either: no root, or the ray lies in the surface
        t0 = t1 = -c / b;
    } else if (!solveQuadratic(a, b, c, discriminant(a, b, c), t0, t1)) {
        return false;
    }

    double t;
    if (!nearestRoot(t0, t1, tMin, tMax, inBox, t)) return false;
    hit.t = t;
    hit.part = 0;
    return true;
}

// The normalised gradient of v^T M v, i.e. the xyz part of 2 M v (the factor 2 is dropped by the
// normalisation). Where the gradient vanishes (a cone's apex) the surface has no tangent plane;
// normalising zero would give NaN, so the zero vector is returned and shades as unlit.
Vec3 normalAt(const Quadric& quadric, const Vec3& p, const SurfaceHit&) {
    Vec4 gradient = apply(quadric, p, 1);
    Vec3 n{gradient.x, gradient.y, gradient.z};
    double len = length(n);
    return len > 0 ? n / len : Vec3{};
}

// f = v^T M v = p . (M v)_xyz + (M v)_w, grad f = 2 (M v)_xyz.
double solidDistance(const Quadric& quadric, const Vec3& p) {
    const Vec4 m = apply(quadric, p, 1);
    const Vec3 half{m.x, m.y, m.z};
    const double f = dot(p, half) + m.w;
    const double g = 2 * length(half);
    return g > 0 ? f / g : std::copysign(std::numeric_limits<double>::infinity(), f);
}

}  // namespace raycast
