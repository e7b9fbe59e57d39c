// What every surface kind answers. The kinds themselves are listed once, in geometry/registry.h.
//
// The set of kinds is closed, so a scene stores one flat array per kind and an object is a
// (kind, index) handle into them (pbrt-v4's tagged pointer, without the pointer tricks): no
// per-ray virtual calls, plain data that can later be copied to a GPU. Each kind's header
// (plane.h, sphere.h, ...) provides, as free functions found by overloading:
//
//   Aabb bounds(const Kind&);                       // infinite for unbounded surfaces
//   bool intersect(const Kind&, const Ray&, double tMin, double tMax, SurfaceHit&);
//                                                   // nearest root with tMin < t < tMax
//   Vec3 normalAt(const Kind&, const Vec3& p, const SurfaceHit&);
//                                                   // unit normal, not yet turned to the ray
// and where it needs them:
//   double spawnOffset(const Kind&);                // the least distance a ray spawned at a hit
//                                                   // must start off the surface (root finders)
//   SurfaceDetail surfaceAt(const Kind&, const Vec3& p, const SurfaceHit&, const Colour& material);
//                                                   // when the kind knows more than a normal
//                                                   // (its own colour): replaces normalAt
//   Ball boundingBall(const Kind&);                 // a ball holding the surface, tighter than
//                                                   // its box's (the scene BVH's leaf pre-test)
//
// A kind with an inner structure of its own (a mesh's triangles, a blob's terms) declares
// hasInnerStructure; the acceleration layer builds that structure from the scene and answers
// the kind's intersections and surface details through it (accel/inner_structures.h), so such a
// kind provides bounds() here and leaves intersect() and normalAt() to it.
//
// Hits are two-phase (Mitsuba): traversal keeps only t and a part id; the normal is computed
// once, for the closest hit.
#pragma once

#include <cstdint>
#include <limits>

#include "core/vec.h"

namespace raycast {

// What an intersection routine reports. `part` tells the normal routine which piece of a
// composite surface was hit (cylinder side or caps); `u`, `v` are barycentrics for triangles.
struct SurfaceHit {
    double t = std::numeric_limits<double>::infinity();
    std::uint32_t part = 0;
    std::uint32_t leaf = 0;  // meshes: 1 + the triangle's place in its BVH leaf (0: not known), see mesh.cpp
    double u = 0, v = 0;
};

// What a kind says about its surface at a hit point, for the shading.
struct SurfaceDetail {
    Vec3   normal;          // unit geometric normal, not yet turned to the ray
    Vec3   shadingNormal;   // unit normal to shade with (interpolated, for smooth shading), not yet turned
    double offset = 0;      // the least distance spawned rays start off the surface (0: no bound of its own)
    Colour diffuse;         // the diffuse colour at p: the material's, unless the surface has its own
    // The material at p, an index into the scene's materials: the object's, unless a part of the
    // surface has its own (a CSG operand's).
    static constexpr std::uint32_t objectMaterial = ~0u;
    std::uint32_t material = objectMaterial;
};

// Texture coordinates on a surface, for image maps: u to the right of the image, v up it, 1 the
// image's size. A kind may give its own (`TextureCoordinates textureCoordinates(const Kind&, p)`,
// the sphere's spherical map; or its inner structure may, from the hit: a mesh's file's own);
// any other is mapped planar, u and v being its own x and y.
struct TextureCoordinates {
    double u = 0, v = 0;
};
inline TextureCoordinates planarCoordinates(const Vec3& p) { return {p.x, p.y}; }

// Whether a kind has an inner structure of its own (see above); kinds that do specialise it.
template <class Shape>
inline constexpr bool hasInnerStructure = false;

}  // namespace raycast
