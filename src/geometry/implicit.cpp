// Ray-implicit intersection: f(o + t v) restricted to the ray's overlap with the box, searched
// by interval subdivision (geometry/root_isolation.h). On a piece [a, b] the point x(t) ranges
// over o + [a, b] v, and evaluating f on Dual<Interval, 1> seeded with dx/dt = v gives both
// F([a, b]) and the derivative bound F'([a, b]) in one pass (Knoll et al. 2009, sec. 4).
#include "geometry/implicit.h"

#include <cmath>
#include <limits>
#include <utility>

#include "geometry/root_isolation.h"

namespace raycast {
namespace {

using IntervalDual = Dual<Interval, 1>;
using PointDual = Dual<double, 1>;

struct RayFunction {
    const Expression& f;
    const Ray&        ray;

    // o + [a, b] v, each end rounded once (fma) and then moved an ulp outwards, so that it
    // holds the exact coordinates (an o + a v rounded twice could be off by many ulps of a
    // small result).
    static IntervalDual coordinate(double o, double v, double a, double b) {
        const double xa = std::fma(a, v, o), xb = std::fma(b, v, o);
        return IntervalDual{v >= 0 ? outwards(xa, xb) : outwards(xb, xa), {Interval{v}}};
    }
    RangeSample range(double a, double b) const {
        const IntervalDual r = f.eval(coordinate(ray.origin.x, ray.dir.x, a, b), coordinate(ray.origin.y, ray.dir.y, a, b),
                                      coordinate(ray.origin.z, ray.dir.z, a, b));
        const double fa = at(a).f, fb = at(b).f;
        return {holdingEnds(r.v, fa, fb), r.d[0], fa, fb};
    }
    PointSample at(double t) const {
        const Vec3 p = ray.at(t);
        const PointDual r = f.eval(PointDual{p.x, {ray.dir.x}}, PointDual{p.y, {ray.dir.y}}, PointDual{p.z, {ray.dir.z}});
        return {r.v, r.d[0]};
    }
};

}  // namespace

Aabb bounds(const Implicit& implicit) { return implicit.box; }

bool intersect(const Implicit& implicit, const Ray& ray, double tMin, double tMax, SurfaceHit& hit) {
    double t0 = tMin, t1 = tMax;
    if (!clipToBox(implicit.box, ray, t0, t1)) return false;
    // Widths in t: the box diagonal over |v|, so they mean the same distance whatever |v| is.
    const double scale = length(implicit.box.extent()) / length(ray.dir);
    double t;
    if (!firstRoot(RayFunction{implicit.f, ray}, t0, t1, implicitMinWidth * scale, implicitTolerance * scale, t))
        return false;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0;
    return true;
}

Vec3 gradient(const Expression& f, const Vec3& p) {
    using D = Dual<double, 3>;
    const D g = f.eval(D{p.x, {1, 0, 0}}, D{p.y, {0, 1, 0}}, D{p.z, {0, 0, 1}});
    return {g.d[0], g.d[1], g.d[2]};
}

// Where the gradient vanishes or is undefined there is no tangent plane; the zero vector then
// shades as unlit instead of spreading NaN (as for a quadric's apex).
Vec3 normalAt(const Implicit& implicit, const Vec3& p, const SurfaceHit&) {
    const Vec3 g = gradient(implicit.f, p);
    const double len = length(g);
    return len > 0 && std::isfinite(len) ? g / len : Vec3{};
}

// Where f is undefined (NaN) there is no solid.
double solidDistance(const Implicit& implicit, const Vec3& p) {
    const Vec3 outside = max(implicit.box.lo - p, p - implicit.box.hi);
    if (maxComponent(outside) > 0) return length(max(outside, Vec3{}));
    using D = Dual<double, 3>;
    const D f = implicit.f.eval(D{p.x, {1, 0, 0}}, D{p.y, {0, 1, 0}}, D{p.z, {0, 0, 1}});
    const double g = length(Vec3{f.d[0], f.d[1], f.d[2]});
    if (!(f.v == f.v)) return std::numeric_limits<double>::infinity();
    return g > 0 && std::isfinite(g) ? f.v / g : std::copysign(std::numeric_limits<double>::infinity(), f.v);
}

}  // namespace raycast
