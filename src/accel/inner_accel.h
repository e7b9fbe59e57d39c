// The acceleration structure of a kind with an inner structure of its own (hasInnerStructure,
// geometry/shape.h): InnerAccel<Kind>, built from the scene for every surface of the kind,
// answers that kind's ray queries and surface details. Each such kind specialises it in its own
// header (accel/mesh_accel.h, accel/blob_accel.h), listed in accel/inner_structures.h, and
// provides:
//
//   explicit InnerAccel(const Scene& scene);
//   bool intersect(const Kind& shape, std::uint32_t index, const Ray&, double tMin, double tMax,
//                  SurfaceHit&) const;               // nearest hit with tMin < t < tMax
//   bool occluded(const Kind& shape, std::uint32_t index, const Ray&, double tMin, double tMax) const;
//   SurfaceDetail surfaceAt(const Kind& shape, std::uint32_t index, const Vec3& p, const SurfaceHit&,
//                           const Colour& material, const Transform& worldFromObject) const;
//
// `index` is the surface's place in its kind's array (ShapeRef::index). Rays and points come in
// the shape's own coordinates (SceneAccel applies the object's transform); surfaceAt answers in
// the world's, applying worldFromObject.normalToWorld to its normals before it normalises them
// and stretching its offset with the transform (worldFromObject.scale bounds the stretch;
// worldFromObject is the identity for an untransformed object).
// A kind may also provide
//
//   Aabb worldBounds(const Kind& shape, std::uint32_t index, const Transform& worldFromObject) const;
//                                                    // tighter than the transformed box
//
// and, when its queries keep state from ray to ray on one thread (accel/inner_structures.h's
// TraversalScratch holds it), a type `Scratch` that intersect, occluded and surfaceAt then take
// as their last argument (the blob's, accel/blob_accel.h); and a kind whose rays can start below
// its root when they come in a bundle (a tile's primary rays, when the object is alone in an
// untransformed scene's BVH)
//
//   TileEntry entryFor(const Kind& shape, std::uint32_t index, const Frustum&) const;
//   bool intersect(const Kind& shape, std::uint32_t index, const Ray&, double tMin, double tMax,
//                  SurfaceHit&, const TileEntry&) const;
//
// with SceneAccel's convention for the entry's ref: 0 is the root, TileEntry::nothing nothing.
#pragma once

namespace raycast {

template <class Shape>
class InnerAccel;

}  // namespace raycast
