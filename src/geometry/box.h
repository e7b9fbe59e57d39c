// Axis-aligned solid box between two corners (the `Box` block; Rotate orients it).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Box {
    Vec3 lo, hi;  // lo < hi on every axis

    // SurfaceHit::part is the face: 2 axis + (0 for the lo face, 1 for the hi face).
    static constexpr std::uint32_t face(int axis, bool high) { return 2 * static_cast<std::uint32_t>(axis) + high; }
};

Aabb bounds(const Box& box);
bool intersect(const Box& box, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
Vec3 normalAt(const Box& box, const Vec3& p, const SurfaceHit& hit);  // the face's outward axis
// Negative inside, positive outside; its magnitude is the distance to the surface (Quilez's box
// distance), which CSG uses to classify points.
double solidDistance(const Box& box, const Vec3& p);

}  // namespace raycast
