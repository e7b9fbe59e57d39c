// Finite circular cylinder between two points, with optional disc caps.
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Cylinder {
    Vec3 start;     // centre of the first cap
    Vec3 end;       // centre of the second cap
    double radius;  // r > 0
    bool capped;    // disc caps at start and end
    // Derived from start and end once, not per ray: the unit vector from start to end and |end - start|.
    Vec3 axis;
    double height;

    Cylinder() = default;
    Cylinder(const Vec3& start, const Vec3& end, double radius, bool capped)
        : start(start), end(end), radius(radius), capped(capped), height(length(end - start)) {
        axis = (end - start) / height;
    }

    // Which piece a SurfaceHit::part names.
    static constexpr std::uint32_t side = 0, startCap = 1, endCap = 2;
};

Aabb bounds(const Cylinder& cylinder);
bool intersect(const Cylinder& cylinder, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Cylinder& cylinder, const Vec3& p, const SurfaceHit& hit);
// Negative inside the capped solid (a CSG operand): the largest of the side's and the cap planes'
// signed distances, exact away from the rims.
double solidDistance(const Cylinder& cylinder, const Vec3& p);
inline const char* notSolid(const Cylinder& cylinder) { return cylinder.capped ? nullptr : "an uncapped Cylinder encloses nothing"; }

}  // namespace raycast
