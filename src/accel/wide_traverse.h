// Single-ray traversal of the 8-wide BVHs (accel/wide_build.h's trees: the mesh's triangle BVH
// and the scene's BVH): one AVX2 slab test for all eight children (accel/wide_node.h), hit
// children visited nearest first (closest hits) or in any order (shadow rays, which stop at the
// first hit found). The leaf test is the caller's.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "accel/frustum.h"
#include "accel/tile_entry.h"
#include "accel/wide_build.h"
#include "accel/wide_node.h"

namespace raycast::wide_traverse {

// Nodes along one path push at most 7 children each; the builder bounds the depth well below
// stackSize / 7 (maxSahDepth plus a median-split tail).
inline constexpr int stackSize = 512;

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

// The `count` (two or more) children of one wide node met by a closest-hit traversal, nearest
// first: all but the nearest are handed to push(slot, entry distance), farthest first, so that
// the nearest of them is popped first, and the nearest slot is returned for the traversal to go
// on into. `tNear` holds the slots' entry distances (or lower bounds of them), `entry` the same
// stored, `hit` all ones in the slots met. The single-ray and both packet traversals push their
// own stack entries through it (a packet's carry the rays that go on).
template <class Push>
[[gnu::always_inline]] inline int pushFarToNear(__m256 tNear, const float (&entry)[8], __m256 hit, int count,
                                                Push&& push) {
    alignas(32) std::int32_t sorted[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(sorted), sortedSlots(tNear, hit));
    for (int j = count - 1; j > 0; --j) {
        const int slot = sorted[j] & 7;
        push(slot, entry[slot]);
    }
    return sorted[0] & 7;
}

// A tile's synthetic entry is a reference no tree reaches (leafBit | 2^31 - 2: a leaf index
// whose packs would fill hundreds of GiB), and its `nothing` is the empty child.
static_assert(TileEntry::nothing == wideEmptyChild && (TileEntry::synthetic & wideLeafBit));

// Nearest hit: leaf(ref) tests the leaf `ref` (wideLeafBit set) and may lower tFar, the float
// distance beyond which boxes are culled (a box whose entry lies beyond tFar times
// wideRobustScale cannot hold a closer hit). The traversal begins by testing `entryNode` when
// given (a tile's synthetic node, accel/tile_entry.h), else at the reference `start`.
template <class Leaf>
[[gnu::always_inline]] inline void closest(const WideNode* nodes, const WideRay& ray, float tMin, float& tFar,
                                           const WideNode* entryNode, std::uint32_t start, Leaf&& leaf) {
    if (!entryNode && start == wideEmptyChild) return;
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    struct Pending {
        std::uint32_t ref;
        float entry;  // distance at which the ray enters the child's box
    };
    Pending stack[stackSize];
    int top = 0;
    std::uint32_t ref = start;
    // Goes on to the nearest of the node's children the ray meets, pushing the others with their
    // entry distances; false when it meets none.
    const auto open = [&](const WideNode& node) {
        __m256 tNear, hitLanes;
        unsigned mask = static_cast<unsigned>(ray.hits(node, tMin8, _mm256_set1_ps(tFar), tNear, hitLanes));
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
        // Three or more: sorted without branches (sortedSlots), all but the nearest pushed.
        ref = node.child[pushFarToNear(tNear, entry, hitLanes, __builtin_popcount(mask) + 1, [&](int slot, float distance) {
            stack[top++] = {node.child[slot], distance};
        })];
        return true;
    };
    // A tile's synthetic entry node is tested like any other, but only by the first step.
    if (entryNode && !open(*entryNode)) return;
    while (true) {
        if (!(ref & wideLeafBit)) {
            if (open(nodes[ref])) continue;
        } else {
            leaf(ref);
        }
        // Pop the nearest pending child that may still hold a closer hit.
        const float cull = tFar * wideRobustScale;
        while (top > 0 && stack[top - 1].entry > cull) --top;
        if (top == 0) return;
        ref = stack[--top].ref;
    }
}

// Any hit: true at the first leaf for which leaf(ref) returns true; boxes are tested within
// [tMin, tMax].
template <class Leaf>
[[gnu::always_inline]] inline bool any(const WideNode* nodes, const WideRay& ray, float tMin, float tMax,
                                       std::uint32_t root, Leaf&& leaf) {
    if (root == wideEmptyChild) return false;
    const __m256 tMin8 = _mm256_set1_ps(tMin), tMax8 = _mm256_set1_ps(tMax);
    std::uint32_t stack[stackSize];
    int top = 0;
    std::uint32_t ref = root;
    while (true) {
        if (!(ref & wideLeafBit)) {
            const WideNode& node = nodes[ref];
            __m256 tNear, hitLanes;
            unsigned mask = static_cast<unsigned>(ray.hits(node, tMin8, tMax8, tNear, hitLanes));
            if (mask) {
                ref = node.child[__builtin_ctz(mask)];
                for (mask &= mask - 1; mask; mask &= mask - 1) stack[top++] = node.child[__builtin_ctz(mask)];
                continue;
            }
        } else if (leaf(ref)) {
            return true;
        }
        if (top == 0) return false;
        ref = stack[--top];
    }
}

// Up to eight subtrees of the tree at `root` that together hold every box the rays inside
// `frustum`, rounded to float, may meet (accel/wide_entry.cpp): ref is wideEmptyChild when there
// are none, the subtree when there is one (root when the tree is one leaf), else
// TileEntry::synthetic with a node whose slots hold them.
TileEntry entryFor(const WideNode* nodes, std::uint32_t root, const Frustum& frustum);

}  // namespace raycast::wide_traverse
