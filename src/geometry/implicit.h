// An implicit surface f(x, y, z) = 0 given by an expression, inside an axis-aligned box (the
// `Implicit` block). Intersections come from geometry/root_isolation.h with interval bounds of
// the compiled expression; normals from its exact gradient by forward-mode differentiation.
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/expr.h"
#include "geometry/shape.h"

namespace raycast {

struct Implicit {
    Expression f;    // f(x, y, z), compiled
    Aabb       box;  // only the part of the surface inside the box exists
};

// Widths along the ray, as fractions of the box's diagonal: pieces narrower than this are not
// subdivided further, and roots are refined to the second.
inline constexpr double implicitMinWidth  = 1e-7;
inline constexpr double implicitTolerance = 1e-12;

// How far spawned rays start off the surface: 64 times the root finder's resolution, as for
// blobs (geometry/blob.h), so a shadow or reflection ray never finds the root it leaves.
inline double spawnOffset(const Implicit& implicit) { return 64 * implicitMinWidth * length(implicit.box.extent()); }

Aabb bounds(const Implicit& implicit);
bool intersect(const Implicit& implicit, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Implicit& implicit, const Vec3& p, const SurfaceHit& hit);  // normalize(grad f)
// As a CSG operand the implicit is the solid where f < 0 inside its box: f / |grad f| (the
// distance to first order) inside the box, the distance to the box outside it.
double solidDistance(const Implicit& implicit, const Vec3& p);

// The exact gradient of f at p (forward-mode automatic differentiation).
Vec3 gradient(const Expression& f, const Vec3& p);

}  // namespace raycast
