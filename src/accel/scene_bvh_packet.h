// The scene BVH's queries for packets of up to eight rays (accel/wide_packet_traverse.h): the
// nodes fetched once per packet; each ray's slab test, its leaves' pre-test and its object tests
// those of the single-ray queries (SceneBvh::intersect, SceneBvh::occluded), so each ray's
// answer is theirs.
#pragma once

#include <cstdint>

#include "accel/scene_bvh.h"
#include "accel/wide_packet_traverse.h"

namespace raycast::scene_packet {

using wide_packet::lanes;

// The rays of `active` as the traversal meets them: each ray's node test and leaf pre-test, as
// the single-ray queries set them up, and its culling distance for boxes.
struct Lanes {
    Lanes(const Ray* rays, unsigned active, const double (&tMax)[lanes]) {
        for (unsigned a = active; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            wide[i] = SceneBvh::wideRay(rays[i]);
            pack[i] = PackRay(rays[i]);
            tFar[i] = cullDistance(tMax[i]);
        }
    }
    WideRay wide[lanes];
    PackRay pack[lanes];
    float tFar[lanes] = {};
};

// Nearest hits of the rays set in `active`: `test(id, lanes, tMax)` intersects the primitive of
// that id with the rays set in `lanes` and, for each that it finds closer than its tMax, lowers
// that tMax, returning those rays. The traversal begins at `entry` (SceneBvh::entryFor's for a
// bundle holding the rays, or rootEntry). The rays that found a hit.
template <class Test>
unsigned intersect(const SceneBvh& bvh, const Ray* rays, unsigned active, double tMin, double (&tMax)[lanes],
                   Test&& test, const TileEntry& entry = rootEntry) {
    if (entry.ref == TileEntry::nothing || bvh.empty() || !active) return 0;
    Lanes p(rays, active, tMax);
    unsigned found = 0;
    const WideNode* entryNode = entry.ref == TileEntry::synthetic ? &entry.node : nullptr;
    const std::uint32_t start = entry.ref == 0 ? bvh.root() : entry.ref;
    wide_packet::closest(bvh.nodes(), p.wide, active, static_cast<float>(tMin), p.tFar, entryNode, start,
                         [&](std::uint32_t ref, unsigned in) {
        bvh.forPacketCandidates(ref, p.pack, in, [&](std::uint32_t prim, unsigned candidates) {
            const unsigned closer = test(prim, candidates, tMax);
            found |= closer;
            for (unsigned a = closer; a; a &= a - 1) p.tFar[__builtin_ctz(a)] = cullDistance(tMax[__builtin_ctz(a)]);
        });
    });
    return found;
}

// Any hits (shadow rays) of the rays set in `active`, each within (tMin, its tMax): `test(id,
// lanes)` returns the rays of `lanes` that the primitive of that id blocks. The rays blocked.
template <class Test>
unsigned occluded(const SceneBvh& bvh, const Ray* rays, unsigned active, double tMin, const double (&tMax)[lanes],
                  Test&& test) {
    if (bvh.empty() || !active) return 0;
    if (!(active & (active - 1))) {
        // One ray (a packet of primaries of which one hit something: most packets among many small
        // objects) goes alone, through the single-ray traversal: the packet's would set up and
        // test eight lanes for it at every node.
        const int i = __builtin_ctz(active);
        return bvh.occluded(rays[i], tMin, tMax[i], [&](std::uint32_t prim) { return test(prim, active) != 0; }) ? active : 0;
    }
    const Lanes p(rays, active, tMax);
    return wide_packet::any(bvh.nodes(), p.wide, active, static_cast<float>(tMin), p.tFar, bvh.root(),
                            [&](std::uint32_t ref, unsigned in) {
        unsigned blocked = 0;
        bvh.forPacketCandidates(ref, p.pack, in, [&](std::uint32_t prim, unsigned candidates) {
            if (const unsigned open = candidates & ~blocked) blocked |= test(prim, open);
        });
        return blocked;
    });
}

}  // namespace raycast::scene_packet
