#include "accel/scene_accel.h"

#include <type_traits>

namespace raycast {
namespace {

// The per-kind calls, one template each over the kinds of geometry/registry.h: a kind with an
// inner structure is asked through it, any other through its geometry functions (the interface
// of geometry/shape.h, found by overloading).
template <class Shape>
bool intersectShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray& ray, double tMin,
                    double tMax, SurfaceHit& hit) {
    if constexpr (hasInnerStructure<Shape>)
        return inner.of<Shape>().intersect(shape, index, ray, tMin, tMax, hit);
    else
        return intersect(shape, ray, tMin, tMax, hit);
}

// Shadow rays: any hit will do, and an inner structure may stop at the first it finds.
template <class Shape>
bool occludedShape(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Ray& ray, double tMin,
                   double tMax) {
    if constexpr (hasInnerStructure<Shape>) {
        return inner.of<Shape>().occluded(shape, index, ray, tMin, tMax);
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
                    double tMax, SurfaceHit& hit, const TileEntry& entry) {
    if constexpr (hasTileEntries<Shape>)
        return inner.of<Shape>().intersect(shape, index, ray, tMin, tMax, hit, entry);
    else
        return intersectShape(inner, shape, index, ray, tMin, tMax, hit);
}

template <class Shape>
SurfaceDetail surfaceOf(const InnerStructures& inner, const Shape& shape, std::uint32_t index, const Vec3& p,
                        const SurfaceHit& hit, const Colour& material) {
    if constexpr (hasInnerStructure<Shape>) {
        return inner.of<Shape>().surfaceAt(shape, index, p, hit, material);
    } else if constexpr (requires { surfaceAt(shape, p, hit, material); }) {
        return surfaceAt(shape, p, hit, material);
    } else {
        SurfaceDetail d;
        d.normal = normalAt(shape, p, hit);
        d.shadingNormal = d.normal;
        if constexpr (requires { spawnOffset(shape); }) d.offset = spawnOffset(shape);
        d.diffuse = material;
        return d;
    }
}

}  // namespace

SceneAccel::SceneAccel(const Scene& scene) : scene_(scene), inner_(scene) {
    std::vector<Aabb> boxes;
    for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
        const Aabb b = visitShape(scene, scene.objects[i].shape, [](const auto& shape) { return bounds(shape); });
        if (b.finite()) {
            bounded_.push_back(i);
            boxes.push_back(b);
        } else {
            unbounded_.push_back(i);
        }
    }
    bvh_ = Bvh(boxes);
}

// A scene of one bounded object skips its BVH (see occluded); for a kind with tile entries the
// entry is then where the tile's rays enter the object's inner structure, 0 standing for its
// root as it does for the scene BVH's, and TileEntry::nothing for nothing, as Bvh::noNode does.
static_assert(TileEntry::nothing == Bvh::noNode);

TileEntry SceneAccel::entryFor(const Frustum& frustum) const {
    TileEntry entry;
    entry.ref = bvh_.entryFor(frustum);
    if (entry.ref == Bvh::noNode || bounded_.size() != 1) return entry;
    const ShapeRef ref = scene_.objects[bounded_[0]].shape;
    return visitShape(scene_, ref, [&](const auto& shape) {
        using Shape = std::remove_cvref_t<decltype(shape)>;
        if constexpr (hasTileEntries<Shape>)
            return inner_.of<Shape>().entryFor(shape, ref.index, frustum);
        else
            return entry;
    });
}

bool SceneAccel::intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry) const {
    bool found = false;
    for (std::uint32_t object : unbounded_) {
        const ShapeRef ref = scene_.objects[object].shape;
        if (visitShape(scene_, ref, [&](const auto& shape) {
                return intersectShape(inner_, shape, ref.index, ray, tMin, tMax, hit.surface);
            })) {
            tMax = hit.surface.t;
            hit.object = object;
            found = true;
        }
    }
    if (bounded_.size() == 1) {  // see occluded and entryFor
        if (entry.ref == TileEntry::nothing) return found;
        const ShapeRef ref = scene_.objects[bounded_[0]].shape;
        SurfaceHit candidate;
        if (!visitShape(scene_, ref, [&](const auto& shape) {
                return intersectShape(inner_, shape, ref.index, ray, tMin, tMax, candidate, entry);
            }))
            return found;
        hit.surface = candidate;
        hit.object = bounded_[0];
        return true;
    }
    found |= bvh_.intersect(ray, tMin, tMax, [&](std::uint32_t prim, double& tFar) {
        const std::uint32_t object = bounded_[prim];
        const ShapeRef ref = scene_.objects[object].shape;
        SurfaceHit candidate;
        if (!visitShape(scene_, ref, [&](const auto& shape) {
                return intersectShape(inner_, shape, ref.index, ray, tMin, tFar, candidate);
            }))
            return false;
        tFar = candidate.t;
        hit.surface = candidate;
        hit.object = object;
        return true;
    }, entry.ref);
    return found;
}

bool SceneAccel::occluded(const Ray& ray, double tMin, double tMax) const {
    const auto blocks = [&](std::uint32_t object) {
        const ShapeRef ref = scene_.objects[object].shape;
        return visitShape(scene_, ref, [&](const auto& shape) {
            return occludedShape(inner_, shape, ref.index, ray, tMin, tMax);
        });
    };
    for (std::uint32_t object : unbounded_)
        if (blocks(object)) return true;
    // A lone object (a scene of one mesh) goes straight to its own test: the BVH's box test
    // would only repeat the object's first cull (docs/meshes.md, "Data and instancing").
    if (bounded_.size() == 1) return blocks(bounded_[0]);
    return bvh_.occluded(ray, tMin, tMax, [&](std::uint32_t prim) { return blocks(bounded_[prim]); });
}

SurfaceDetail SceneAccel::surfaceAt(const Hit& hit, const Vec3& p) const {
    const Object& object = scene_.objects[hit.object];
    const Colour& material = scene_.materials[object.material].diffuse;
    return visitShape(scene_, object.shape, [&](const auto& shape) {
        return surfaceOf(inner_, shape, object.shape.index, p, hit.surface, material);
    });
}

}  // namespace raycast
