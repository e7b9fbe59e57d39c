// The per-kind calls of SceneAccel (accel/scene_accel.h), one template each over the kinds of
// geometry/registry.h: a kind with an inner structure is asked through it, any other through its
// geometry functions (the interface of geometry/shape.h, found by overloading). In a header so
// that the surface query inlines into the shading that asks it once per hit.
#pragma once

#include <limits>
#include <type_traits>

#include "accel/inner_structures.h"
#include "accel/leaf_pack.h"
#include "accel/tile_entry.h"

namespace raycast::shape_queries {

// f(the kind's part of the scratch) when its inner structure takes one, f() otherwise.
template <class Shape, class F>
decltype(auto) withScratch(TraversalScratch& scratch, F&& f) {
    if constexpr (hasScratch<Shape>)
        return f(scratch.of<Shape>());
    else
        return f();
}

template <class Shape>
bool intersectShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray& ray, double tMin,
                    double tMax, SurfaceHit& hit, TraversalScratch& scratch) {
    if constexpr (asksOtherKinds<Shape>)
        return inner.of<Shape>().intersect(shape, index, ray, tMin, tMax, hit, inner, scratch);
    else if constexpr (hasInnerStructure<Shape>)
        return withScratch<Shape>(scratch, [&](auto&... own) {
            return inner.of<Shape>().intersect(shape, index, ray, tMin, tMax, hit, own...);
        });
    else
        return intersect(shape, ray, tMin, tMax, hit);
}

// Shadow rays: any hit will do, and an inner structure may stop at the first it finds.
template <class Shape>
bool occludedShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray& ray, double tMin,
                   double tMax, TraversalScratch& scratch) {
    if constexpr (asksOtherKinds<Shape>) {
        return inner.of<Shape>().occluded(shape, index, ray, tMin, tMax, inner, scratch);
    } else if constexpr (hasInnerStructure<Shape>) {
        return withScratch<Shape>(scratch, [&](auto&... own) {
            return inner.of<Shape>().occluded(shape, index, ray, tMin, tMax, own...);
        });
    } else {
        SurfaceHit ignored;
        return intersect(shape, ray, tMin, tMax, ignored);
    }
}

// Kinds whose inner structure lets a tile's rays start below its root (accel/inner_accel.h).
template <class Shape>
constexpr bool hasTileEntries = requires(const InnerSlot<Shape>& inner, const Shape& shape, const Frustum& frustum) {
    inner.entryFor(shape, 0u, frustum);
};

template <class Shape>
bool intersectShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray& ray, double tMin,
                    double tMax, SurfaceHit& hit, const TileEntry& entry, TraversalScratch& scratch) {
    if constexpr (hasTileEntries<Shape>)
        return withScratch<Shape>(scratch, [&](auto&... own) {
            return inner.of<Shape>().intersect(shape, index, ray, tMin, tMax, hit, entry, own...);
        });
    else
        return intersectShape(inner, shape, index, ray, tMin, tMax, hit, scratch);
}

// Whether the kind's surface always takes its object's material and the diffuse colour it is
// given (surfaceOf's `material`), whatever the hit: the kinds answered by their normals alone
// (localSurface without a surfaceAt of their own) and meshes; not CSGs (their operands' own
// materials) nor blobs (their terms' colours).
template <class Shape>
constexpr bool takesObjectSurface =
    std::is_same_v<Shape, MeshInstance> ||
    (!hasInnerStructure<Shape> && !asksOtherKinds<Shape> &&
     !requires(const Shape& shape, const Vec3& p, const SurfaceHit& hit, const Colour& material) {
         surfaceAt(shape, p, hit, material);
     });

// The surface in the shape's own coordinates, for a kind without an inner structure.
template <class Shape>
SurfaceDetail localSurface(const Shape& shape, const Vec3& p, const SurfaceHit& hit, const Colour& material) {
    if constexpr (requires { surfaceAt(shape, p, hit, material); }) {
        return surfaceAt(shape, p, hit, material);
    } else {
        const Vec3 n = normalAt(shape, p, hit);
        double offset = 0;
        if constexpr (requires { spawnOffset(shape); }) offset = spawnOffset(shape);
        return {n, n, offset, material};
    }
}

// The surface at p (in the shape's coordinates), in the world's; untransformed, as made (docs/speed.md, twelfth session).
template <class Shape>
SurfaceDetail surfaceOf(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Vec3& p,
                        const SurfaceHit& hit, const Colour& material, const Transform& worldFromObject,
                        TraversalScratch& scratch) {
    if constexpr (asksOtherKinds<Shape>) {
        return inner.of<Shape>().surfaceAt(shape, index, p, hit, material, worldFromObject, inner, scratch);
    } else if constexpr (hasInnerStructure<Shape>) {
        return withScratch<Shape>(scratch, [&](auto&... own) {
            return inner.of<Shape>().surfaceAt(shape, index, p, hit, material, worldFromObject, own...);
        });
    } else {
        if (worldFromObject.identity) return localSurface(shape, p, hit, material);
        SurfaceDetail d = localSurface(shape, p, hit, material);
        d.normal = worldFromObject.unitNormalToWorld(d.normal);
        d.shadingNormal = worldFromObject.unitNormalToWorld(d.shadingNormal);
        d.offset *= worldFromObject.scale;
        return d;
    }
}

// The texture coordinates at p (in the shape's coordinates) of the hit: the inner structure's
// (a mesh's own), the kind's own mapping, or the planar map.
template <class Shape>
TextureCoordinates textureOf(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Vec3& p,
                             const SurfaceHit& hit) {
    if constexpr (requires { inner.of<Shape>().textureCoordinates(shape, index, p, hit); })
        return inner.of<Shape>().textureCoordinates(shape, index, p, hit);
    else if constexpr (requires { textureCoordinates(shape, p); })
        return textureCoordinates(shape, p);
    else
        return planarCoordinates(p);
}

// The signed distance of p (in the shape's coordinates) from a solid's surface, negative inside
// (geometry/csg.h): the kind's solidDistance, or for a kind whose inner structure gives its
// function f (positive inside: a blob's field), -f / |grad f| with the gradient by central
// differences of step `step`; infinite (outside) for a kind that is no solid, never a CSG operand.
template <class Shape>
double solidDistanceOf(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Vec3& p,
                       double step) {
    if constexpr (requires { solidDistance(shape, p); }) {
        return solidDistance(shape, p);
    } else if constexpr (requires { inner.of<Shape>().field(shape, index, p); }) {
        const auto f = [&](const Vec3& q) { return inner.of<Shape>().field(shape, index, q); };
        const double value = f(p);
        Vec3 gradient;
        for (int axis = 0; axis < 3; ++axis) {
            Vec3 d;
            d[axis] = step;
            gradient[axis] = (f(p + d) - f(p - d)) / (2 * step);
        }
        const double g = length(gradient);
        return g > 0 ? -value / g : -value * std::numeric_limits<double>::infinity();
    } else {
        return std::numeric_limits<double>::infinity();
    }
}

// The ball that holds the object for the scene BVH's leaf pre-test (accel/leaf_pack.h): its
// kind's boundingBall when it has one and the object is not moved, else the ball around its
// world box.
template <class Shape>
Ball worldBallOf(const Shape& shape, const Transform& worldFromObject, const Aabb& worldBox) {
    if constexpr (requires { boundingBall(shape); })
        if (worldFromObject.identity) return boundingBall(shape);
    return ballAround(worldBox);
}

// The transform of an untransformed object (Object::untransformed).
inline const Transform identityTransform;

}  // namespace raycast::shape_queries
