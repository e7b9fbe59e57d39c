// Truncated cone between two points, as POV-Ray's `cone`: the radius goes linearly from
// `startRadius` at `start` to `endRadius` at `end` (either may be 0: a pointed cone), with disc
// caps unless uncapped (the `Cone` block).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Cone {
    Vec3   start, end;              // centres of the end circles, distinct
    double startRadius, endRadius;  // >= 0, not both 0
    bool   capped = true;           // disc caps at the ends of nonzero radius

    // Which piece a SurfaceHit::part names (as the cylinder's).
    static constexpr std::uint32_t side = 0, startCap = 1, endCap = 2;
};

Aabb bounds(const Cone& cone);
bool intersect(const Cone& cone, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Cone& cone, const Vec3& p, const SurfaceHit& hit);  // outward
// Negative inside the capped solid, positive outside, of the size of the distance to the
// surface near it (exact for the side and caps apart from the rims), for CSG.
double solidDistance(const Cone& cone, const Vec3& p);
inline const char* notSolid(const Cone& cone) { return cone.capped ? nullptr : "an uncapped Cone encloses nothing"; }

}  // namespace raycast
