// Ray queries against a whole scene: a BVH over the objects with finite bounds, plus a short
// list of unbounded ones (planes, unclipped quadrics) tested for every ray.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/bvh.h"
#include "accel/tile_entry.h"
#include "scene/scene.h"

namespace raycast {

struct Hit {
    SurfaceHit surface;              // t, part, barycentrics
    std::uint32_t object = ~0u;      // index into Scene::objects
};

class SceneAccel {
public:
    // Keeps a reference to `scene`, which must outlive this object.
    explicit SceneAccel(const Scene& scene);

    const Scene& scene() const { return scene_; }
    const Bvh& bvh() const { return bvh_; }
    // The objects the BVH holds (BVH primitive i is boundedObjects()[i]) and the unbounded ones.
    const std::vector<std::uint32_t>& boundedObjects() const { return bounded_; }
    const std::vector<std::uint32_t>& unboundedObjects() const { return unbounded_; }

    // Where the rays inside `frustum` (a tile's primary rays) enter the BVH: pass it to
    // intersect() for those rays. Its ref is a node of the BVH, or TileEntry::nothing when no
    // bounded object lies in the frustum. In a scene of one mesh, which has no BVH of its own,
    // it is where they enter the mesh's BVH, possibly a synthetic node (TriangleBvh::entryFor).
    TileEntry entryFor(const Frustum& frustum) const;
    // Whether rays entering at `entry` can hit nothing at all: they see the background.
    bool nothingAt(const TileEntry& entry) const { return entry.ref == TileEntry::nothing && unbounded_.empty(); }

    // Nearest hit with tMin < t < tMax; `entry` as entryFor() gave it for a bundle holding the
    // ray (rootEntry for any ray).
    bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry = rootEntry) const;
    // Whether anything lies on the ray with tMin < t < tMax (shadow rays).
    bool occluded(const Ray& ray, double tMin, double tMax) const;

private:
    const Scene& scene_;
    Bvh bvh_;                           // primitive i is object bounded_[i]
    std::vector<std::uint32_t> bounded_;
    std::vector<std::uint32_t> unbounded_;
};

}  // namespace raycast
