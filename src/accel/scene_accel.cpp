#include "accel/scene_accel.h"

#include "scene/shape_dispatch.h"

namespace raycast {

SceneAccel::SceneAccel(const Scene& scene) : scene_(scene) {
    std::vector<Aabb> boxes;
    for (std::uint32_t i = 0; i < scene.objects.size(); ++i) {
        const Aabb b = shapeBounds(scene, scene.objects[i].shape);
        if (b.finite()) {
            bounded_.push_back(i);
            boxes.push_back(b);
        } else {
            unbounded_.push_back(i);
        }
    }
    bvh_ = Bvh(boxes);
}

// A scene of one bounded object skips its BVH (see occluded); for a mesh the entry is then
// where the tile's rays enter the mesh's own BVH (TriangleBvh::entryFor, whose emptyChild is
// TileEntry::nothing, as Bvh::noNode is), 0 standing for its root as it does for the scene's.
static_assert(TileEntry::nothing == Bvh::noNode);

TileEntry SceneAccel::entryFor(const Frustum& frustum) const {
    TileEntry entry;
    entry.ref = bvh_.entryFor(frustum);
    if (entry.ref == Bvh::noNode || bounded_.size() != 1) return entry;
    const ShapeRef shape = scene_.objects[bounded_[0]].shape;
    if (shape.kind != ShapeKind::Mesh) return entry;
    entry = raycast::entryFor(scene_.meshes[shape.index], meshOf(scene_, shape), frustum);
    if (entry.ref == meshOf(scene_, shape).bvh.root()) entry.ref = 0;
    return entry;
}

bool SceneAccel::intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry) const {
    bool found = false;
    for (std::uint32_t object : unbounded_) {
        if (intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tMax, hit.surface)) {
            tMax = hit.surface.t;
            hit.object = object;
            found = true;
        }
    }
    if (bounded_.size() == 1) {  // see occluded and entryFor
        if (entry.ref == TileEntry::nothing) return found;
        const ShapeRef shape = scene_.objects[bounded_[0]].shape;
        SurfaceHit candidate;
        bool hitOne;
        if (shape.kind != ShapeKind::Mesh) {
            hitOne = intersectShape(scene_, shape, ray, tMin, tMax, candidate);
        } else {
            const MeshInstance& instance = scene_.meshes[shape.index];
            const TriangleMesh& mesh = meshOf(scene_, shape);
            hitOne = entry.ref == 0 ? raycast::intersect(instance, mesh, ray, tMin, tMax, candidate)
                                    : raycast::intersect(instance, mesh, ray, tMin, tMax, candidate, entry);
        }
        if (!hitOne) return found;
        hit.surface = candidate;
        hit.object = bounded_[0];
        return true;
    }
    found |= bvh_.intersect(ray, tMin, tMax, [&](std::uint32_t prim, double& tFar) {
        const std::uint32_t object = bounded_[prim];
        SurfaceHit candidate;
        if (!intersectShape(scene_, scene_.objects[object].shape, ray, tMin, tFar, candidate)) return false;
        tFar = candidate.t;
        hit.surface = candidate;
        hit.object = object;
        return true;
    }, entry.ref);
    return found;
}

bool SceneAccel::occluded(const Ray& ray, double tMin, double tMax) const {
    for (std::uint32_t object : unbounded_)
        if (occludedShape(scene_, scene_.objects[object].shape, ray, tMin, tMax)) return true;
    // A lone object (a scene of one mesh) goes straight to its own test: the BVH's box test
    // would only repeat the object's first cull (docs/meshes.md, "Data and instancing").
    if (bounded_.size() == 1) return occludedShape(scene_, scene_.objects[bounded_[0]].shape, ray, tMin, tMax);
    return bvh_.occluded(ray, tMin, tMax, [&](std::uint32_t prim) {
        return occludedShape(scene_, scene_.objects[bounded_[prim]].shape, ray, tMin, tMax);
    });
}

}  // namespace raycast
