// Packet queries of the 8-wide triangle BVH: the packet traversal of accel/wide_packet_traverse.h
// with leaves of one TrianglePack tested for each ray that reaches them by the same watertight
// test, within the same bounds, as the single-ray queries (accel/triangle_bvh_traverse.cpp).
// Compiled with -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include "accel/triangle_bvh.h"
#include "accel/wide_packet_traverse.h"

namespace raycast {

using wide_packet::lanes;

namespace {

// The rays of `active` as the traversal meets them: each ray's slab test and watertight
// triangle test, as the single-ray queries set them up.
struct Lanes {
    Lanes(const float (*origin)[3], const float (*dir)[3], unsigned active) {
        for (unsigned a = active; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            node[i] = WideRay(origin[i], dir[i]);
            triangle[i] = WatertightRay(origin[i], dir[i]);
        }
    }
    WideRay node[lanes];
    WatertightRay triangle[lanes];
};

}  // namespace

unsigned TriangleBvh::intersect8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                                 const float (&tMax)[8], TriangleHit (&hits)[8], const TileEntry* start) const {
    const Lanes r(origin, dir, active);
    PackHit best[lanes];
    std::uint32_t bestPack[lanes] = {};
    float tFar[lanes] = {};
    for (unsigned a = active; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        best[i] = {-1, tMax[i], 0, 0};
        tFar[i] = tMax[i];
    }
    const bool synthetic = start && start->ref == TileEntry::synthetic;
    wide_packet::closest(nodes_.data(), r.node, active, tMin, tFar, synthetic ? &start->node : nullptr,
                         synthetic ? emptyChild : start ? start->ref : root_, [&](std::uint32_t ref, unsigned in) {
        const std::uint32_t p = ref & ~leafBit;
        for (unsigned a = in; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            PackHit candidate{-1, 0, 0, 0};
            if (intersectPack(packs_[p], r.triangle[i], tMin, best[i].t, candidate) && candidate.t < best[i].t) {
                best[i] = candidate;
                bestPack[i] = p;
                tFar[i] = candidate.t;
            }
        }
    });
    unsigned found = 0;
    for (unsigned a = active; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        if (best[i].lane < 0) continue;
        hits[i] = {best[i].t, best[i].u, best[i].v, packs_[bestPack[i]].id[best[i].lane],
                   bestPack[i] * TrianglePack::lanes + static_cast<std::uint32_t>(best[i].lane)};
        found |= 1u << i;
    }
    return found;
}

unsigned TriangleBvh::occluded8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                                const float (&tMax)[8]) const {
    const Lanes r(origin, dir, active);
    return wide_packet::any(nodes_.data(), r.node, active, tMin, tMax, root_, [&](std::uint32_t ref, unsigned in) {
        unsigned blocked = 0;
        for (unsigned a = in; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            if (occludesPack(packs_[ref & ~leafBit], r.triangle[i], tMin, tMax[i])) blocked |= 1u << i;
        }
        return blocked;
    });
}

}  // namespace raycast
