// Ray queries against a whole scene: a BVH over the objects with finite bounds, plus a short
// list of unbounded ones (planes, unclipped quadrics) tested for every ray. Each object is asked
// through the registry of kinds (geometry/registry.h): its geometry functions, or, for a kind
// with an inner structure of its own, the structure built here for it (accel/inner_structures.h).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "accel/box_neighbours.h"
#include "accel/bvh.h"
#include "accel/inner_structures.h"
#include "accel/listed_boxes.h"
#include "accel/scene_bvh.h"
#include "accel/shape_queries.h"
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
    // The 8-wide BVH the queries traverse: its leaves hold object indices (into Scene::objects).
    const SceneBvh& wideBvh() const { return bvh_; }
    // A binary BVH over the same boxes (primitive i is boundedObjects()[i]), for consumers that
    // traverse binary trees (a GPU renderer): built on the first call, from any thread, never by
    // the CPU queries.
    const Bvh& bvh() const;

    // Where the rays inside `frustum` (a tile's primary rays) enter the BVH: pass it to
    // intersect() for those rays. Its ref is a subtree of the BVH, TileEntry::synthetic (a node
    // of up to eight subtrees), or TileEntry::nothing when no bounded object lies in the frustum. In a scene of one object, which needs no BVH, it is
    // where they enter that object's inner structure when its kind has one (a mesh's BVH,
    // possibly a synthetic node: TriangleBvh::entryFor).
    TileEntry entryFor(const Frustum& frustum) const;
    // Whether rays entering at `entry` can hit nothing at all: they see the background.
    bool nothingAt(const TileEntry& entry) const { return entry.ref == TileEntry::nothing && unbounded_.empty(); }

    // The queries take the calling thread's TraversalScratch (accel/inner_structures.h); each
    // has a form without it, for a query or two, that uses a scratch of its own.
    //
    // Nearest hit with tMin < t < tMax; `entry` as entryFor() gave it for a bundle holding the
    // ray (rootEntry for any ray).
    bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry,
                   TraversalScratch& scratch) const;
    bool intersect(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry = rootEntry) const {
        TraversalScratch scratch;
        return intersect(ray, tMin, tMax, hit, entry, scratch);
    }
    // intersect() from the root for a ray that leaves from inside object `inside` (a ray refracted
    // into a glass object, reflected within it, or a shadow ray going on through it): the same
    // hit, found without the BVH when the object's box overlaps few others (accel/box_neighbours.h)
    // and the object's own test finds a hit, else by intersect(); of those others, the ones clear
    // of a convex object's solid (accel/inside_clear.h) are not asked when the ray starts within
    // that solid, where they cannot be met before the solid's own surface. Any object index will do:
    // the shortcut applies where it can; noObject says the ray is inside none.
    static constexpr std::uint32_t noObject = ~0u;

    bool intersectInside(const Ray& ray, double tMin, double tMax, Hit& hit, std::uint32_t inside,
                         TraversalScratch& scratch) const;
    // Object `object`'s own nearest hit with tMin < t < tMax: the test the BVH's leaves make
    // (for the rays of a tile, `entry` is where they enter a lone object's inner structure).
    bool intersectObject(std::uint32_t object, const Ray& ray, double tMin, double tMax, SurfaceHit& hit,
                         TraversalScratch& scratch, const TileEntry& entry = rootEntry) const;
    // Whether anything lies on the ray with tMin < t < tMax (shadow rays).
    bool occluded(const Ray& ray, double tMin, double tMax, TraversalScratch& scratch) const;
    bool occluded(const Ray& ray, double tMin, double tMax) const {
        TraversalScratch scratch;
        return occluded(ray, tMin, tMax, scratch);
    }
    // Packets of up to eight coherent rays (a tile's primary rays, shadow rays towards one
    // light; accel/scene_accel_packet.cpp): the two queries above for the rays set in `active`
    // at once, each ray's answer the single-ray query's (ties between two surfaces at exactly one
    // distance aside: accel/wide_packet_traverse.h). Only where packetQueries() (no object of a
    // kind packet_queries::packetExact excludes, but CSGs where the objects are asked in the single
    // ray's order: packet_queries::exactInOrder). The rays that found a hit (hits[i] set), or the
    // rays blocked, ray i within (tMin, tMax[i]).
    bool packetQueries() const { return packets_; }
    unsigned intersect8(const Ray (&rays)[8], unsigned active, double tMin, double tMax, Hit (&hits)[8],
                        const TileEntry& entry, TraversalScratch& scratch) const;
    unsigned occluded8(const Ray (&rays)[8], unsigned active, double tMin, const double (&tMax)[8],
                       TraversalScratch& scratch) const;
    // The surface of the object hit at p (the hit's point on its ray), in world space: normals,
    // the least spawn offset, the material (the object's, unless the part hit has its own) and
    // the diffuse colour (the material's, unless the surface has its own). With the scratch of the intersection that found the hit, a kind may reuse
    // what that intersection found (a blob its terms).
    [[gnu::always_inline]] SurfaceDetail surfaceAt(const Hit& hit, const Vec3& p, TraversalScratch& scratch) const {
        const Object& object = scene_.objects[hit.object];
        const Colour& material = scene_.materials[object.material].diffuse;
        const Transform& t = transformOf(object);
        const Vec3 local = t.pointToObject(p);
        SurfaceDetail detail = visitShape(scene_, object.shape, [&](const auto& shape) {
            return shape_queries::surfaceOf(inner_, shape, object.shape.index, local, hit.surface, material, t, scratch);
        });
        if (detail.material == SurfaceDetail::objectMaterial) detail.material = object.material;
        const Material& m = scene_.materials[detail.material];
        if (hasTexture(m)) [[unlikely]]
            detail.diffuse = texturedDiffuse(m, scene_.textures, local, visitShape(scene_, object.shape, [&](const auto& shape) {
                return shape_queries::textureOf(inner_, shape, object.shape.index, local, hit.surface);
            }));
        return detail;
    }
    SurfaceDetail surfaceAt(const Hit& hit, const Vec3& p) const {
        TraversalScratch scratch;
        return surfaceAt(hit, p, scratch);
    }
    // Object `object`'s box in world space, as the BVH holds it (infinite for unbounded ones).
    Aabb worldBounds(std::uint32_t object) const;
    // The objects the BVH holds (BVH primitive i is boundedObjects()[i]) and the unbounded ones.
    const std::vector<std::uint32_t>& boundedObjects() const { return bounded_; }
    const std::vector<std::uint32_t>& unboundedObjects() const { return unbounded_; }
    // The structures of the kinds with an inner structure (a mesh file's BVH: inner().meshes.bvh(m)).
    const InnerStructures& inner() const { return inner_; }

    // A scene of a few bounded objects asks them without the BVH, each behind a slab test of its
    // widened box (widenedBox): lane i holds object[i]'s box, for i < count. Objects that fit in
    // one leaf of the BVH (two to SceneBvh::leafSize of them, of any kind) are asked in the order
    // the leaf tests them, each with the distance left when its turn comes, as the BVH does:
    // the hit of a blob, an implicit or a CSG depends on the distance it is searched within.
    // Up to mostListed objects of kinds whose hit does not (packet_queries::packetExact) are
    // asked nearest box entry first (nearestFirst), until the next entry lies beyond the
    // nearest hit found, as the BVH visits its children.
    // The boxes: accel/listed_boxes.h; their test: accel/listed_slabs.h.
    static constexpr unsigned mostListed = ListedBoxes::most;
    // How many objects are asked that way (0: the BVH is asked).
    unsigned listedObjects() const { return listed_.count; }

private:
    // Object `object`'s own nearest hit (intersectObject) and any hit (occluded): the kind's
    // dispatch inlined where it is asked, on the ray as it is for an object with no transform (or
    // an identity one), out of line for the rest, which take the ray into the object's space
    // first (objectRay; the direction is not renormalised, so t is the world's t). A lambda
    // called both ways was kept out of line, at some 60 instructions a test (docs/speed.md).
    [[gnu::always_inline]] bool testObject(std::uint32_t object, const Ray& ray, double tMin, double tMax,
                                           SurfaceHit& hit, TraversalScratch& scratch, const TileEntry& entry) const;
    [[gnu::always_inline]] bool intersectShapeOf(const Object& object, const Ray& ray, double tMin, double tMax,
                                                 SurfaceHit& hit, TraversalScratch& scratch, const TileEntry& entry) const;
    [[gnu::noinline]] bool intersectTransformed(const Object& object, const Transform& t, const Ray& ray, double tMin,
                                                double tMax, SurfaceHit& hit, TraversalScratch& scratch,
                                                const TileEntry& entry) const;
    [[gnu::always_inline]] bool blocksObject(std::uint32_t object, const Ray& ray, double tMin, double tMax,
                                             TraversalScratch& scratch) const;
    [[gnu::always_inline]] bool occludedShapeOf(const Object& object, const Ray& ray, double tMin, double tMax,
                                                TraversalScratch& scratch) const;
    [[gnu::noinline]] bool occludedTransformed(const Object& object, const Transform& t, const Ray& ray, double tMin,
                                               double tMax, TraversalScratch& scratch) const;
    // The object's transform when it moves the object's rays, else null.
    const Transform* movingTransform(const Object& object) const {
        if (object.transform == Object::untransformed) return nullptr;
        const Transform& t = scene_.transforms[object.transform];
        return t.identity ? nullptr : &t;
    }
    // A ray in the space of a transformed object. Out of line, so that the single-ray and the
    // packet queries (two files) round it alike: inlined, the compiler may fuse its products
    // into multiply-adds differently in each.
    [[gnu::noinline]] static Ray objectRay(const Transform& t, const Ray& ray);
    // The rays of `in` in the object's space: `rays` itself, or `local` filled for them.
    const Ray* inObjectSpace(const Object& object, const Ray (&rays)[8], unsigned in, Ray (&local)[8]) const;
    const Transform& transformOf(const Object& object) const {
        return object.transform == Object::untransformed ? shape_queries::identityTransform
                                                         : scene_.transforms[object.transform];
    }

    // intersect() and intersectInside(): `inside` is an index into inside_, or noInside.
    static constexpr std::uint32_t noInside = ~0u;
    bool nearest(const Ray& ray, double tMin, double tMax, Hit& hit, const TileEntry& entry, std::uint32_t inside,
                 TraversalScratch& scratch) const;
    // The objects whose boxes overlap a transmissive object's widened box (for intersectInside),
    // where they are few and every one of them is of a kind whose hit does not depend on the
    // bound it is searched within (packet_queries::packetExact).
    struct Inside {
        Aabb box;  // the object's box, widened (widenedBox)
        std::uint32_t object;
        std::uint32_t count;
        std::array<std::uint32_t, BoxNeighbours::most> objects;
        // Bit k: objects[k]'s surface stays clear of the object's convex solid, so that a ray
        // starting within the solid does not meet it before the object's hit (accel/inside_clear.h).
        std::uint32_t clear = 0;
    };
    // `boxes[i]` is the world box of bounded_[i], as the constructor computed it.
    void findInsides(std::span<const Aabb> boxes);
    // Whether the object's kind is one packet_queries::packetExact admits.
    bool packetExact(std::uint32_t object) const;

    void listFewObjects();

    const Scene& scene_;
    InnerStructures inner_;
    std::vector<std::uint32_t> insideOf_;  // per object: its index into inside_, or noInside (empty: none)
    std::vector<Inside> inside_;
    std::vector<std::uint32_t> bounded_;
    std::vector<std::uint32_t> unbounded_;
    SceneBvh bvh_;                      // primitive i is object bounded_[i]
    ListedBoxes listed_;                // count 0: the BVH is asked
    bool packets_ = false;              // packetQueries()
    mutable std::once_flag binaryOnce_;
    mutable std::unique_ptr<Bvh> binary_;
};

}  // namespace raycast
