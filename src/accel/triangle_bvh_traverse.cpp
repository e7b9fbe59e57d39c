// Single-ray traversal of the 8-wide triangle BVH: one AVX2 slab test for all eight children
// (accel/wide_node.h), hit children visited nearest first (closest hits) or in any order (shadow
// rays, which stop at the first triangle found). Compiled with -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include <cmath>

#include "accel/triangle_bvh.h"

namespace raycast {
namespace {

// Nodes along one path push at most 7 children each; the builder bounds the depth well below
// stackSize / 7 (maxSahDepth plus a median-split tail).
constexpr int stackSize = 512;

// One compare-exchange layer of a sorting network on eight int32 lanes: `partner` holds each
// lane's partner, and lanes set in `upper` keep the larger value.
template <int upper>
inline __m256i exchange(__m256i v, __m256i partner) {
    return _mm256_blend_epi32(_mm256_min_epi32(v, partner), _mm256_max_epi32(v, partner), upper);
}

// The eight slots ordered by entry distance, hit slots first, as keys whose low three bits are
// the slot. Distances are >= tMin, and for non-negative floats the bit pattern orders like the
// value; dropping three mantissa bits only reorders children that enter within 2^-20 of each
// other, which changes the visiting order, never the result. Batcher's odd-even merge sort:
// 19 comparators in six layers.
inline __m256i sortedSlots(__m256 tNear, __m256 hit) {
    __m256i v = _mm256_or_si256(_mm256_and_si256(_mm256_castps_si256(tNear), _mm256_set1_epi32(~7)),
                                _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    v = _mm256_blendv_epi8(_mm256_set1_epi32(0x7fffffff), v, _mm256_castps_si256(hit));
    v = exchange<0xaa>(v, _mm256_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1)));
    v = exchange<0xcc>(v, _mm256_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    v = exchange<0x44>(v, _mm256_permutevar8x32_epi32(v, _mm256_setr_epi32(0, 2, 1, 3, 4, 6, 5, 7)));
    v = exchange<0xf0>(v, _mm256_permute2x128_si256(v, v, 1));
    v = exchange<0x30>(v, _mm256_permutevar8x32_epi32(v, _mm256_setr_epi32(0, 1, 4, 5, 2, 3, 6, 7)));
    v = exchange<0x54>(v, _mm256_permutevar8x32_epi32(v, _mm256_setr_epi32(0, 2, 1, 4, 3, 6, 5, 7)));
    return v;
}

struct Pending {
    std::uint32_t ref;
    float entry;  // distance at which the ray enters the child's box
};

}  // namespace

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
    if (!entryNode && start == emptyChild) return false;
    const WideRay nodeRay(origin, dir);
    const WatertightRay triRay(origin, dir);
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    Pending stack[stackSize];
    int top = 0;
    std::uint32_t ref = start;
    std::uint32_t bestPack = 0;
    PackHit best{-1, tMax, 0, 0};
    // Goes on to the nearest of the node's children the ray meets, pushing the others with their
    // entry distances; false when it meets none.
    const auto open = [&](const WideNode& node) {
        __m256 tNear, hitLanes;
        unsigned mask = static_cast<unsigned>(nodeRay.hits(node, tMin8, _mm256_set1_ps(best.t), tNear, hitLanes));
        if (!mask) return false;
        const int first = __builtin_ctz(mask);
        mask &= mask - 1;
        if (!mask) {  // one child: no stack traffic
            ref = node.child[first];
            return true;
        }
        alignas(32) float entry[8];
        _mm256_store_ps(entry, tNear);
        const int second = __builtin_ctz(mask);
        if (!(mask & (mask - 1))) {  // two children: one comparison, no loop
            const bool swap = entry[second] < entry[first];
            const int nearSlot = swap ? second : first, farSlot = swap ? first : second;
            stack[top++] = {node.child[farSlot], entry[farSlot]};
            ref = node.child[nearSlot];
            return true;
        }
        // Three or more: sort all eight slots at once without branches (keys are the entry
        // distance with its low bits replaced by the slot, missed slots last), push all but the
        // nearest, farthest first, and go on with the nearest.
        alignas(32) std::int32_t sorted[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(sorted), sortedSlots(tNear, hitLanes));
        for (int j = __builtin_popcount(mask); j > 0; --j) {
            const int slot = sorted[j] & 7;
            stack[top++] = {node.child[slot], entry[slot]};
        }
        ref = node.child[sorted[0] & 7];
        return true;
    };
    // A tile's synthetic entry node is tested like any other, but only by the first step.
    if (entryNode && !open(*entryNode)) return false;
    while (true) {
        if (!(ref & leafBit)) {
            if (open(nodes_[ref])) continue;
        } else {
            PackHit candidate{-1, 0, 0, 0};
            const std::uint32_t p = ref & ~leafBit;
            if (intersectPack(packs_[p], triRay, tMin, best.t, candidate) && candidate.t < best.t) {
                best = candidate;
                bestPack = p;
            }
        }
        // Pop the nearest pending child that may still hold a closer hit.
        const float cull = best.t * wideRobustScale;
        while (top > 0 && stack[top - 1].entry > cull) --top;
        if (top == 0) break;
        ref = stack[--top].ref;
    }
    if (best.lane < 0) return false;
    hit = {best.t, best.u, best.v, packs_[bestPack].id[best.lane],
           bestPack * TrianglePack::lanes + static_cast<std::uint32_t>(best.lane)};
    return true;
}

bool TriangleBvh::occluded(const float origin[3], const float dir[3], float tMin, float tMax) const {
    if (root_ == emptyChild) return false;
    const WideRay nodeRay(origin, dir);
    const WatertightRay triRay(origin, dir);
    const __m256 tMin8 = _mm256_set1_ps(tMin), tMax8 = _mm256_set1_ps(tMax);
    std::uint32_t stack[stackSize];
    int top = 0;
    std::uint32_t ref = root_;
    while (true) {
        if (!(ref & leafBit)) {
            const WideNode& node = nodes_[ref];
            __m256 tNear, hitLanes;
            unsigned mask = static_cast<unsigned>(nodeRay.hits(node, tMin8, tMax8, tNear, hitLanes));
            if (mask) {
                ref = node.child[__builtin_ctz(mask)];
                for (mask &= mask - 1; mask; mask &= mask - 1) stack[top++] = node.child[__builtin_ctz(mask)];
                continue;
            }
        } else if (occludesPack(packs_[ref & ~leafBit], triRay, tMin, tMax)) {
            return true;
        }
        if (top == 0) return false;
        ref = stack[--top];
    }
}

}  // namespace raycast
