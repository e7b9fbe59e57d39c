// Packet queries of the 8-wide triangle BVH: the frustum traversal of
// accel/wide_frustum_traverse.h for the rays of one octant, with leaves of one TrianglePack
// tested for each ray whose own slab test meets them by the same watertight test, within the
// same bounds, as the single-ray queries (accel/triangle_bvh_traverse.cpp). Rays that share
// their origin bit for bit and their dominant axes (a pinhole camera's primary rays) share the
// test's first step, the leaf's vertices relative to the origin along those axes
// (detail::packRelative): the same subtractions of the same floats, done once per leaf instead
// of once per ray. A ray the frustum cannot hold, or alone in its octant, takes the single-ray
// query itself. Compiled with -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include <cstring>

#include "accel/triangle_bvh.h"
#include "accel/wide_frustum_traverse.h"

namespace raycast {

using wide_frustum::lanes;

namespace {

// Splits the rays of `active` into groups of one octant that the frustum can hold, each bound
// in `packet` and given to group(lanes), and rays to trace alone, each given to alone(i).
template <class Group, class Alone>
void byOctant(wide_frustum::Packet& packet, unsigned active, Group&& group, Alone&& alone) {
    for (unsigned a = active & ~packet.finite; a; a &= a - 1) alone(__builtin_ctz(a));
    for (unsigned left = packet.finite; left;) {
        const unsigned lanes = packet.octantOf(left);
        left &= ~lanes;
        if (!(lanes & (lanes - 1))) {  // one ray: the frustum would only add work
            alone(__builtin_ctz(lanes));
            continue;
        }
        packet.bound(lanes);
        group(lanes);
    }
}

}  // namespace

unsigned TriangleBvh::intersect8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                                 const float (&tMax)[8], TriangleHit (&hits)[8], const TileEntry* start) const {
    const bool synthetic = start && start->ref == TileEntry::synthetic;
    const WideNode* entryNode = synthetic ? &start->node : nullptr;
    const std::uint32_t from = synthetic ? emptyChild : start ? start->ref : root_;
    if (!active) return 0;
    unsigned found = 0;
    wide_frustum::Packet packet(origin, dir, active);
    byOctant(packet, active, [&](unsigned group) {
        WatertightRay triangle[lanes];
        PackHit best[lanes];
        std::uint32_t bestPack[lanes] = {};
        float tFar[lanes] = {};
        const int first = __builtin_ctz(group);
        bool sharedOrigin = true;
        watertightRays(origin, packet.direction[0], packet.direction[1], packet.direction[2], group, triangle);
        for (unsigned a = group; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            best[i] = {-1, tMax[i], 0, 0};
            tFar[i] = tMax[i];
            sharedOrigin &= std::memcmp(origin[i], origin[first], sizeof origin[i]) == 0 && triangle[i].kx == triangle[first].kx &&
                            triangle[i].ky == triangle[first].ky && triangle[i].kz == triangle[first].kz;
        }
        const auto keep = [&](int i, std::uint32_t p, const detail::PackEdges& edges) {
            PackHit candidate{-1, 0, 0, 0};
            if (detail::closestLane(edges, candidate) && candidate.t < best[i].t) {
                best[i] = candidate;
                bestPack[i] = p;
                tFar[i] = candidate.t;
            }
        };
        wide_frustum::closest(nodes_.data(), packet, group, tMin, tFar, entryNode, from, [&](std::uint32_t ref, unsigned in) {
            const std::uint32_t p = ref & ~leafBit;
            if (sharedOrigin) {
                // One origin (bit for bit) and one set of axes for all: the leaf's vertices
                // relative to them once.
                const detail::PackRelative relative = detail::packRelative(packs_[p], triangle[first]);
                for (unsigned a = in; a; a &= a - 1) {
                    const int i = __builtin_ctz(a);
                    keep(i, p, detail::packEdges(relative, triangle[i], tMin, best[i].t));
                }
            } else {
                for (unsigned a = in; a; a &= a - 1) {
                    const int i = __builtin_ctz(a);
                    keep(i, p, detail::packEdges(packs_[p], triangle[i], tMin, best[i].t));
                }
            }
        });
        for (unsigned a = group; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            if (best[i].lane < 0) continue;
            hits[i] = {best[i].t, best[i].u, best[i].v, packs_[bestPack[i]].id[best[i].lane],
                       bestPack[i] * TrianglePack::lanes + static_cast<std::uint32_t>(best[i].lane)};
            found |= 1u << i;
        }
    }, [&](int i) {
        if (intersectFrom(origin[i], dir[i], tMin, tMax[i], hits[i], entryNode, from)) found |= 1u << i;
    });
    return found;
}

unsigned TriangleBvh::occluded8(const float (*origin)[3], const float (*dir)[3], unsigned active, float tMin,
                                const float (&tMax)[8]) const {
    if (!active) return 0;
    unsigned blocked = 0;
    wide_frustum::Packet packet(origin, dir, active);
    byOctant(packet, active, [&](unsigned group) {
        WatertightRay triangle[lanes];
        watertightRays(origin, packet.direction[0], packet.direction[1], packet.direction[2], group, triangle);
        blocked |= wide_frustum::any(nodes_.data(), packet, group, tMin, tMax, root_, [&](std::uint32_t ref, unsigned in) {
            unsigned hit = 0;
            for (unsigned a = in; a; a &= a - 1) {
                const int i = __builtin_ctz(a);
                if (occludesPack(packs_[ref & ~leafBit], triangle[i], tMin, tMax[i])) hit |= 1u << i;
            }
            return hit;
        });
    }, [&](int i) {
        if (occluded(origin[i], dir[i], tMin, tMax[i])) blocked |= 1u << i;
    });
    return blocked;
}

}  // namespace raycast
