// Packet traversal of the scene's 8-wide BVH (accel/wide_build.h's tree; a mesh's triangle BVH
// traverses its packets as frusta, accel/wide_frustum_traverse.h) for up to eight coherent rays
// at once (a tile's primary rays, shadow rays towards one point light): each node is fetched
// once for the packet and met with every active ray by that ray's own slab test (WideRay::hits,
// the single-ray traversal's arithmetic), so each ray sees exactly the boxes, and its leaf test
// exactly the bounds, the single-ray traversal would give it, and only the order of the visits
// is shared (Wald, Slusallek, Benthin and Wagner 2001, "Interactive Rendering with Coherent Ray
// Tracing", for packets; Wald et al. 2008, "Getting Rid of Packets", for the wide node).
// Children are visited nearest first by the least entry distance of the rays that meet them.
// The leaf test is the caller's.
//
// A ray may be handed a leaf the single-ray traversal would have culled once a closer hit had
// been found (the packet's order is not the ray's): the leaf tests return only hits strictly
// closer than the ray's current one, so such a visit costs time and changes no result, except
// that of two surfaces at exactly the same distance the first visited wins, as in any
// traversal order.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>

#include "accel/wide_node.h"
#include "accel/wide_traverse.h"

namespace raycast::wide_packet {

inline constexpr int lanes = 8;
inline constexpr unsigned allLanes = (1u << lanes) - 1;

// The 8 x 8 bit matrix held as bytes (byte i, bit j) transposed (byte j, bit i): from each ray's
// mask of children met to each child's mask of rays (Warren, "Hacker's Delight", 7-3).
inline std::uint64_t transpose8x8(std::uint64_t x) {
    std::uint64_t t = (x ^ (x >> 7)) & 0x00aa00aa00aa00aaull;
    x ^= t ^ (t << 7);
    t = (x ^ (x >> 14)) & 0x0000cccc0000ccccull;
    x ^= t ^ (t << 14);
    t = (x ^ (x >> 28)) & 0x00000000f0f0f0f0ull;
    x ^= t ^ (t << 28);
    return x;
}

// The node met by the rays of `active`, each within [tMin, its tFar]: rays[c] the mask of rays
// meeting child c, entry[c] the least entry distance among them; the children met as a mask.
inline unsigned meet(const WideNode& node, const WideRay* rays, unsigned active, __m256 tMin8,
                     const float (&tFar)[lanes], std::uint8_t (&raysOf)[lanes], __m256& entry, __m256& hitLanes) {
    std::uint64_t met = 0;
    __m256 least = _mm256_set1_ps(INFINITY);
    for (unsigned a = active; a; a &= a - 1) {
        const int i = __builtin_ctz(a);
        __m256 tNear, hit;
        const unsigned mask = static_cast<unsigned>(rays[i].hits(node, tMin8, _mm256_set1_ps(tFar[i]), tNear, hit));
        met |= std::uint64_t{mask} << (8 * i);
        least = _mm256_min_ps(least, _mm256_blendv_ps(_mm256_set1_ps(INFINITY), tNear, hit));
    }
    const std::uint64_t byChild = transpose8x8(met);
    __builtin_memcpy(raysOf, &byChild, sizeof raysOf);
    entry = least;
    const __m256i bytes = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(raysOf)));
    hitLanes = _mm256_castsi256_ps(_mm256_cmpgt_epi32(bytes, _mm256_setzero_si256()));
    return static_cast<unsigned>(_mm256_movemask_ps(hitLanes));
}

// Nearest hits of the rays of `active`: leaf(ref, lanes) tests the leaf `ref` for the rays set
// in `lanes` and may lower their tFar (as the single-ray traversal's tFar: boxes whose entry
// lies beyond tFar times wideRobustScale are culled for that ray). Begins by testing `entryNode`
// when given (a tile's synthetic node, accel/tile_entry.h), else at the reference `start`.
template <class Leaf>
[[gnu::always_inline]] inline void closest(const WideNode* nodes, const WideRay* rays, unsigned active, float tMin,
                                           float (&tFar)[lanes], const WideNode* entryNode, std::uint32_t start,
                                           Leaf&& leaf) {
    if (!active || (!entryNode && start == wideEmptyChild)) return;
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    struct Pending {
        std::uint32_t ref;
        unsigned live;
        float entry;  // the least entry distance of those rays into the child's box
    };
    Pending stack[wide_traverse::stackSize];
    int top = 0;
    std::uint32_t ref = start;
    unsigned live = active;  // the rays that go on into `ref`
    // Goes on to the nearest child met, pushing the others; false when the rays meet none.
    const auto open = [&](const WideNode& node) {
        std::uint8_t raysOf[8];
        __m256 tNear, hit;
        const unsigned mask = meet(node, rays, live, tMin8, tFar, raysOf, tNear, hit);
        if (!mask) return false;
        if (!(mask & (mask - 1))) {
            const int only = __builtin_ctz(mask);
            ref = node.child[only];
            live = raysOf[only];
            return true;
        }
        alignas(32) float entry[8];
        _mm256_store_ps(entry, tNear);
        const int nearest = wide_traverse::pushFarToNear(tNear, entry, hit, __builtin_popcount(mask), [&](int slot, float distance) {
            stack[top++] = {node.child[slot], raysOf[slot], distance};
        });
        ref = node.child[nearest];
        live = raysOf[nearest];
        return true;
    };
    if (entryNode && !open(*entryNode)) return;
    while (true) {
        if (!(ref & wideLeafBit)) {
            if (open(nodes[ref])) continue;
        } else {
            leaf(ref, live);
        }
        // Pop the nearest pending child that may still hold a closer hit for one of its rays,
        // with those rays only.
        alignas(32) float cull[lanes];
        _mm256_store_ps(cull, _mm256_mul_ps(_mm256_loadu_ps(tFar), _mm256_set1_ps(wideRobustScale)));
        live = 0;
        while (top > 0 && !live) {
            const Pending& p = stack[--top];
            for (unsigned a = p.live; a; a &= a - 1)
                if (!(p.entry > cull[__builtin_ctz(a)])) live |= a & -a;
            ref = p.ref;
        }
        if (!live) return;
    }
}

// Any hits (shadow rays): leaf(ref, lanes) tests the leaf for the rays set in `lanes` and returns
// those it finds blocked, which leave the packet; boxes are tested within [tMin, tMax] of each
// ray. The rays of `active` found blocked.
template <class Leaf>
[[gnu::always_inline]] inline unsigned any(const WideNode* nodes, const WideRay* rays, unsigned active, float tMin,
                                           const float (&tMax)[lanes], std::uint32_t root, Leaf&& leaf) {
    if (!active || root == wideEmptyChild) return 0;
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    struct Pending {
        std::uint32_t ref;
        unsigned lanes;
    };
    Pending stack[wide_traverse::stackSize];
    int top = 0;
    std::uint32_t ref = root;
    unsigned lanes = active, blocked = 0;
    while (true) {
        if (!(ref & wideLeafBit)) {
            const WideNode& node = nodes[ref];
            std::uint8_t raysOf[8];
            __m256 tNear, hit;
            unsigned mask = meet(node, rays, lanes, tMin8, tMax, raysOf, tNear, hit);
            if (mask) {
                const int first = __builtin_ctz(mask);
                for (mask &= mask - 1; mask; mask &= mask - 1) {
                    const int slot = __builtin_ctz(mask);
                    stack[top++] = {node.child[slot], raysOf[slot]};
                }
                ref = node.child[first];
                lanes = raysOf[first];
                continue;
            }
        } else {
            blocked |= leaf(ref, lanes);
            if (blocked == active) return blocked;
        }
        lanes = 0;
        while (top > 0 && !lanes) {
            --top;
            ref = stack[top].ref;
            lanes = stack[top].lanes & ~blocked;
        }
        if (!lanes) return blocked;
    }
}

}  // namespace raycast::wide_packet
