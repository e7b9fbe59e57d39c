// Sphere |x - c|^2 = r^2.
#pragma once

#include "core/aabb.h"
#include "core/ball.h"
#include "core/ray.h"
#include "geometry/shape.h"

namespace raycast {

struct Sphere {
    Vec3 centre;    // c
    double radius;  // r > 0
};

Aabb bounds(const Sphere& sphere);
// The sphere itself: the scene BVH's leaf pre-test is then as tight as the sphere's own test.
inline Ball boundingBall(const Sphere& sphere) { return {sphere.centre, sphere.radius}; }
bool intersect(const Sphere& sphere, const Ray& ray, double tMin, double tMax, SurfaceHit& hit);
// The normalised gradient 2 (p - c), unit length even when p lies a rounding error off the
// surface (not divided by r). Inline: out of line, its result came back through memory, read by
// loads wider than the stores, which the store buffer cannot forward (docs/speed.md, twelfth).
inline Vec3 normalAt(const Sphere& sphere, const Vec3& p, const SurfaceHit&) { return normalize(p - sphere.centre); }
// The signed distance from the surface, negative inside (a CSG operand: geometry/csg.h).
double solidDistance(const Sphere& sphere, const Vec3& p);
// The spherical map (POV-Ray's map_type 1): u the longitude about the y axis from the -z side,
// 0 to 1 eastwards, v the latitude, 0 at the south pole to 1 at the north pole.
TextureCoordinates textureCoordinates(const Sphere& sphere, const Vec3& p);

}  // namespace raycast
