// Single-ray queries of the 8-wide triangle BVH: the traversal of accel/wide_traverse.h with
// leaves of one TrianglePack tested by the watertight algorithm. Compiled with
// -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include <cmath>

#include "accel/triangle_bvh.h"
#include "accel/wide_traverse.h"

namespace raycast {

bool TriangleBvh::intersect(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit) const {
    return intersectFrom(origin, dir, tMin, tMax, hit, nullptr, root_);
}

bool TriangleBvh::intersect(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit,
                            const TileEntry& start) const {
    return start.ref == TileEntry::synthetic ? intersectFrom(origin, dir, tMin, tMax, hit, &start.node, emptyChild)
                                             : intersectFrom(origin, dir, tMin, tMax, hit, nullptr, start.ref);
}

bool TriangleBvh::intersectFrom(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit,
                                const WideNode* entryNode, std::uint32_t start) const {
    const WideRay nodeRay(origin, dir);
    const WatertightRay triRay(origin, dir);
    std::uint32_t bestPack = 0;
    PackHit best{-1, tMax, 0, 0};
    wide_traverse::closest(nodes_.data(), nodeRay, tMin, best.t, entryNode, start, [&](std::uint32_t ref) {
        PackHit candidate{-1, 0, 0, 0};
        const std::uint32_t p = ref & ~leafBit;
        if (intersectPack(packs_[p], triRay, tMin, best.t, candidate) && candidate.t < best.t) {
            best = candidate;
            bestPack = p;
        }
    });
    if (best.lane < 0) return false;
    hit = {best.t, best.u, best.v, packs_[bestPack].id[best.lane],
           bestPack * TrianglePack::lanes + static_cast<std::uint32_t>(best.lane)};
    return true;
}

TileEntry TriangleBvh::entryFor(const Frustum& frustum) const {
    return wide_traverse::entryFor(nodes_.data(), root_, frustum);
}

bool TriangleBvh::occluded(const float origin[3], const float dir[3], float tMin, float tMax) const {
    const WideRay nodeRay(origin, dir);
    const WatertightRay triRay(origin, dir);
    return wide_traverse::any(nodes_.data(), nodeRay, tMin, tMax, root_, [&](std::uint32_t ref) {
        return occludesPack(packs_[ref & ~leafBit], triRay, tMin, tMax);
    });
}

}  // namespace raycast
