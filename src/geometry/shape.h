// What every surface kind answers, and the handle that names one surface of a scene.
//
// The set of kinds is closed, so a scene stores one flat array per kind and an object is a
// (kind, index) handle into them (pbrt-v4's tagged pointer, without the pointer tricks): no
// per-ray virtual calls, plain data that can later be copied to a GPU. Each kind's header
// (plane.h, sphere.h, ...) provides:
//
//   Aabb bounds(const Kind&);                       // infinite for unbounded surfaces
//   bool intersect(const Kind&, const Ray&, double tMin, double tMax, SurfaceHit&);
//                                                   // nearest root with tMin < t < tMax
//   Vec3 normalAt(const Kind&, const Vec3& p, const SurfaceHit&);
//                                                   // unit normal, not yet turned to the ray
//
// Hits are two-phase (Mitsuba): traversal keeps only t and a part id; the normal is computed
// once, for the closest hit.
#pragma once

#include <cstdint>
#include <limits>

namespace raycast {

enum class ShapeKind : std::uint8_t { Plane, Sphere, Cylinder, Triangle, Quadric, Blob, Implicit, Mesh };

struct ShapeRef {
    ShapeKind kind;
    std::uint32_t index;  // into the scene's array of that kind
};

// What an intersection routine reports. `part` tells the normal routine which piece of a
// composite surface was hit (cylinder side or caps); `u`, `v` are barycentrics for triangles.
struct SurfaceHit {
    double t = std::numeric_limits<double>::infinity();
    std::uint32_t part = 0;
    std::uint32_t leaf = 0;  // meshes: 1 + the triangle's place in its BVH leaf (0: not known), see mesh.cpp
    double u = 0, v = 0;
};

}  // namespace raycast
