// SceneAccel's queries for packets of up to eight rays: the single-ray queries' steps
// (accel/scene_accel.cpp) in the same order for each ray (unbounded objects, then a lone
// bounded object, a one-leaf tree's listed objects, or the scene BVH), with the scene BVH traversed by the packet
// (accel/scene_bvh_packet.h) and each object asked for the rays that reach it at once
// (accel/packet_queries.h).
#include <algorithm>

#include "accel/listed_slabs.h"
#include "accel/packet_queries.h"
#include "accel/scene_accel.h"
#include "accel/scene_bvh_packet.h"

namespace raycast {

using wide_packet::lanes;

namespace {

// For each listed box k, the lanes of `in` whose rays meet it within (tMin, upTo[i]), by
// occluded()'s and nearest()'s own box test (accel/listed_slabs.h): a one-leaf tree's objects
// are then each asked once for all the rays that meet them.
// Always inlined: out of line, the packets' lanes go through memory (1.5% more instructions in
// the notes-style render).
[[gnu::always_inline]] inline void lanesMeetingListed(const ListedBoxes& listed, const Ray (&rays)[lanes], unsigned in,
                                                      double tMin, const double (&upTo)[lanes],
                                                      unsigned (&lanesOf)[SceneBvh::leafSize]) {
    std::fill_n(lanesOf, SceneBvh::leafSize, 0u);
    for (unsigned a = in; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        for (unsigned m = meetsListed(listed, rays[i], tMin, upTo[i], nullptr); m; m &= m - 1)
            lanesOf[__builtin_ctz(m)] |= 1u << i;
    }
}

}  // namespace

const Ray* SceneAccel::inObjectSpace(const Object& object, const Ray (&rays)[8], unsigned in, Ray (&local)[8]) const {
    const Transform* t = movingTransform(object);
    if (!t) return rays;
    for (unsigned a = in; a; a &= a - 1) local[__builtin_ctz(a)] = objectRay(*t, rays[__builtin_ctz(a)]);
    return local;
}

unsigned SceneAccel::intersect8(const Ray (&rays)[8], unsigned active, double tMin, double tMax, Hit (&hits)[8],
                                const TileEntry& entry, TraversalScratch& scratch) const {
    double far[lanes];
    std::fill_n(far, lanes, tMax);
    unsigned found = 0;
    // Object `object`'s nearest hits for the rays of `in`, each closer than its far: those rays
    // take them as their hits.
    const auto test = [&](std::uint32_t object, unsigned in, const TileEntry& start) {
        const Object& o = scene_.objects[object];
        Ray local[lanes];
        const Ray* r = inObjectSpace(o, rays, in, local);
        SurfaceHit candidate[lanes];
        const unsigned hit = visitShape(scene_, o.shape, [&](const auto& shape) {
            return packet_queries::intersectShape(inner_, shape, o.shape.index, r, in, tMin, far, candidate, start,
                                                  scratch);
        });
        for (unsigned a = hit; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            far[i] = candidate[i].t;
            hits[i].surface = candidate[i];
            hits[i].object = object;
        }
        found |= hit;
        return hit;
    };
    for (std::uint32_t object : unbounded_) test(object, active, rootEntry);
    if (bounded_.size() == 1) {  // as intersect()
        if (entry.ref != TileEntry::nothing) test(bounded_[0], active, entry);
        return found;
    }
    if (listed_.count > 0 && listed_.count <= SceneBvh::leafSize) {
        // A tree of one leaf: as nearest() does, each ray asks the objects whose boxes it meets
        // within the distance the unbounded objects left it (occluded()'s box test,
        // accel/listed_slabs.h), in the leaf's order, each with the distance left when its turn
        // comes: the single ray's tests in its order, so its hit, ties included. Each object is
        // asked once for all the rays that meet it. Cheaper than the BVH's packet query, whose
        // float rays, node test and leaf pre-test per lane are for trees of many nodes
        // (docs/speed.md, "The notes-style render, tenth session").
        if (entry.ref == TileEntry::nothing) return found;
        unsigned lanesOf[SceneBvh::leafSize];
        lanesMeetingListed(listed_, rays, active, tMin, far, lanesOf);
        for (unsigned k = 0; k < listed_.count; ++k)
            if (lanesOf[k]) test(listed_.object[k], lanesOf[k], rootEntry);
        return found;
    }
    scene_packet::intersect(bvh_, rays, active, tMin, far,
                            [&](std::uint32_t object, unsigned in, double (&)[lanes]) { return test(object, in, rootEntry); },
                            entry);
    return found;
}

unsigned SceneAccel::occluded8(const Ray (&rays)[8], unsigned active, double tMin, const double (&tMax)[8],
                               TraversalScratch& scratch) const {
    const auto blocks = [&](std::uint32_t object, unsigned in) {
        const Object& o = scene_.objects[object];
        Ray local[lanes];
        const Ray* r = inObjectSpace(o, rays, in, local);
        return visitShape(scene_, o.shape, [&](const auto& shape) {
            return packet_queries::occludedShape(inner_, shape, o.shape.index, r, in, tMin, tMax, scratch);
        });
    };
    unsigned blocked = 0;
    for (std::uint32_t object : unbounded_)
        if (const unsigned open = active & ~blocked) blocked |= blocks(object, open);
    const unsigned open = active & ~blocked;
    if (!open) return blocked;
    if (bounded_.size() == 1) return blocked | blocks(bounded_[0], open);  // as occluded()
    if (listed_.count > 0 && listed_.count <= SceneBvh::leafSize) {
        // A tree of one leaf: each ray asks the objects whose boxes it meets, by occluded()'s own
        // box test (accel/listed_slabs.h, one group of four lanes), as occluded() does,
        // each object asked once for all the rays that meet it. Cheaper than the BVH's packet
        // query, whose float rays, node test and leaf pre-test per lane cost the notes-style
        // render a fifth of its instructions (docs/speed.md, "The notes-style render, ninth session").
        unsigned lanesOf[SceneBvh::leafSize];
        lanesMeetingListed(listed_, rays, open, tMin, tMax, lanesOf);
        for (unsigned k = 0; k < listed_.count; ++k)
            if (const unsigned still = lanesOf[k] & ~blocked) blocked |= blocks(listed_.object[k], still);
        return blocked;
    }
    return blocked | scene_packet::occluded(bvh_, rays, open, tMin, tMax, blocks);
}

}  // namespace raycast
