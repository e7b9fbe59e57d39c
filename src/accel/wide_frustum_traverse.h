// Frustum traversal of the 8-wide BVHs for a packet of up to eight coherent rays whose
// directions share one octant (a row of a tile's primary rays, their shadow rays towards one
// point light): each node is met once for the whole packet by one conservative slab test of its
// eight children against the interval of the packet's origins and reciprocal directions
// (Reshetov, Soupikov and Hurley 2005, "Multi-Level Ray Tracing Algorithm", for frustum culling
// of packets; Benthin and Wald 2009, "Efficient Ray Traced Soft Shadows using Multi-Frusta
// Tracing", for the interval form), and each child that test keeps is met by all the rays at
// once, one ray per lane, each by its own slab test (WideRay::hits's arithmetic, lane by lane):
// only the rays that meet a child go on into it. A node then costs one test plus one per child
// kept, where one test per ray met all eight children before.
//
// Why the packet test never culls a box one of its rays meets: rounding to nearest is monotone,
// so for every ray i and axis a its entry distance fl(fl(near - o_i) * r_i) is at least the
// least of fl(fl(near - o') * r) over r in {least, largest reciprocal}, with o' the origin
// bound that makes near - o smallest for the octant's sign (the largest origin for a positive
// direction, the least for a negative one); likewise its exit distance is at most the largest
// such bound. If ray i meets the box, max(entries, tMin) <= min(exits, its tFar), and then the
// bounds meet too with the packet's largest tFar. Lanes whose reciprocals or origins are not
// finite (a direction component of zero) would make the bounds NaN: the caller traces them
// alone.
//
// Each ray's answer is then the single-ray traversal's, as with accel/wide_packet_traverse.h:
// a ray sees a superset of the leaves it would see alone, and a leaf test returns only hits
// strictly closer than the ray's current one (of two surfaces at exactly the same distance, the
// first visited wins, in any traversal order).
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "accel/wide_node.h"
#include "accel/wide_traverse.h"

namespace raycast::wide_frustum {

inline constexpr int lanes = 8;

// A horizontal reduction of the eight lanes by `op` (min or max), in every lane.
template <class Op>
inline __m256 across(__m256 x, Op op) {
    x = op(x, _mm256_permute2f128_ps(x, x, 1));
    x = op(x, _mm256_shuffle_ps(x, x, _MM_SHUFFLE(1, 0, 3, 2)));
    return op(x, _mm256_shuffle_ps(x, x, _MM_SHUFFLE(2, 3, 0, 1)));
}

// Lane i all ones when bit i of `mask` is set.
inline __m256 laneMask(unsigned mask) {
    return _mm256_castsi256_ps(_mm256_cmpgt_epi32(
        _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(mask)), _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128)),
        _mm256_setzero_si256()));
}

// The rays of a packet as structure of arrays over the lanes (lane i exactly as WideRay holds
// ray i: the reciprocals are IEEE divisions lane by lane, as the scalar ones), and the interval
// bounds of the group of them being traversed (bound()).
struct Packet {
    __m256 origin[3], direction[3], invDir[3], invDirFar[3];
    unsigned finite = 0;   // the lanes of `active` whose origins and reciprocals are finite
    unsigned negative[3];  // bit i: ray i's direction component is negative (or -0)
    // The group's: the bound rows of its octant, and the origin bounds for entry and exit
    // distances with its reciprocals' ranges.
    int nearRow[3], farRow[3];
    __m256 originNear[3], originFar[3], invLo[3], invHi[3], invFarLo[3], invFarHi[3];

    Packet(const float (*org)[3], const float (*dir)[3], unsigned active) {
        const int first = __builtin_ctz(active);
        alignas(32) float o[3][lanes], d[3][lanes];
        for (int i = 0; i < lanes; ++i) {
            const int j = (active >> i & 1) ? i : first;  // lanes outside `active` repeat a member
            for (int k = 0; k < 3; ++k) {
                o[k][i] = org[j][k];
                d[k][i] = dir[j][k];
            }
        }
        const __m256 magnitude = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
        const __m256 infinity = _mm256_set1_ps(INFINITY);
        __m256 ok = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
        for (int k = 0; k < 3; ++k) {
            origin[k] = _mm256_load_ps(o[k]);
            const __m256 dk = direction[k] = _mm256_load_ps(d[k]);
            invDir[k] = _mm256_div_ps(_mm256_set1_ps(1.0f), dk);
            invDirFar[k] = _mm256_mul_ps(invDir[k], _mm256_set1_ps(wideRobustScale));
            negative[k] = static_cast<unsigned>(_mm256_movemask_ps(dk));
            ok = _mm256_and_ps(ok, _mm256_cmp_ps(_mm256_and_ps(origin[k], magnitude), infinity, _CMP_LT_OQ));
            ok = _mm256_and_ps(ok, _mm256_cmp_ps(_mm256_and_ps(invDir[k], magnitude), infinity, _CMP_LT_OQ));
        }
        finite = active & static_cast<unsigned>(_mm256_movemask_ps(ok));
    }

    // The lanes of `from` (finite ones) in the octant of its lowest lane.
    unsigned octantOf(unsigned from) const {
        const int i = __builtin_ctz(from);
        unsigned group = from;
        for (int k = 0; k < 3; ++k) group &= (negative[k] >> i & 1) ? negative[k] : ~negative[k];
        return group;
    }

    // Makes `group` (one octant's finite lanes) the rays that meet() bounds.
    void bound(unsigned group) {
        const __m256 in = laneMask(group);
        const __m256 inf = _mm256_set1_ps(INFINITY), minusInf = _mm256_set1_ps(-INFINITY);
        const auto least = [&](__m256 v) { return across(_mm256_blendv_ps(inf, v, in), [](__m256 a, __m256 b) { return _mm256_min_ps(a, b); }); };
        const auto largest = [&](__m256 v) { return across(_mm256_blendv_ps(minusInf, v, in), [](__m256 a, __m256 b) { return _mm256_max_ps(a, b); }); };
        const int i = __builtin_ctz(group);
        for (int k = 0; k < 3; ++k) {
            const bool neg = negative[k] >> i & 1;
            nearRow[k] = 2 * k + neg;
            farRow[k] = 2 * k + !neg;
            const __m256 lo = least(origin[k]), hi = largest(origin[k]);
            originNear[k] = neg ? lo : hi;
            originFar[k] = neg ? hi : lo;
            invLo[k] = least(invDir[k]);
            invHi[k] = largest(invDir[k]);
            // The far reciprocals' bounds from the near ones': rounding to nearest is monotone and
            // the scale positive, so fl(min(r) * s) = min(fl(r * s)), bit for bit: two of an
            // axis's six reductions across the lanes become one multiplication each.
            invFarLo[k] = _mm256_mul_ps(invLo[k], _mm256_set1_ps(wideRobustScale));
            invFarHi[k] = _mm256_mul_ps(invHi[k], _mm256_set1_ps(wideRobustScale));
        }
    }

    // The children the packet may meet within [tMin, tFar] (tFar: the largest of its rays'), and
    // lower bounds of their rays' entry distances in tNear.
    unsigned meet(const WideNode& node, __m256 tMin, __m256 tFar, __m256& tNear) const {
        __m256 n[3], f[3];
        for (int a = 0; a < 3; ++a) {
            const __m256 near = _mm256_sub_ps(_mm256_load_ps(node.bounds[nearRow[a]]), originNear[a]);
            const __m256 far = _mm256_sub_ps(_mm256_load_ps(node.bounds[farRow[a]]), originFar[a]);
            n[a] = _mm256_min_ps(_mm256_mul_ps(near, invLo[a]), _mm256_mul_ps(near, invHi[a]));
            f[a] = _mm256_max_ps(_mm256_mul_ps(far, invFarLo[a]), _mm256_mul_ps(far, invFarHi[a]));
        }
        tNear = _mm256_max_ps(n[0], _mm256_max_ps(n[1], _mm256_max_ps(n[2], tMin)));
        const __m256 exit = _mm256_min_ps(f[0], _mm256_min_ps(f[1], _mm256_min_ps(f[2], tFar)));
        return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(tNear, exit, _CMP_LE_OQ)));
    }

    // The lanes whose own slab test meets child `slot`'s box within [tMin, their tFar]: lane by
    // lane WideRay::hits's operations in its order, so the same answer.
    unsigned lanesMeeting(const WideNode& node, int slot, __m256 tMin, __m256 tFar) const {
        __m256 n[3], f[3];
        for (int a = 0; a < 3; ++a) {
            n[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(node.bounds[nearRow[a]][slot]), origin[a]), invDir[a]);
            f[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(node.bounds[farRow[a]][slot]), origin[a]), invDirFar[a]);
        }
        const __m256 tNear = _mm256_max_ps(n[0], _mm256_max_ps(n[1], _mm256_max_ps(n[2], tMin)));
        const __m256 exit = _mm256_min_ps(f[0], _mm256_min_ps(f[1], _mm256_min_ps(f[2], tFar)));
        return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(tNear, exit, _CMP_LE_OQ)));
    }
};

// The largest of the lanes of `v` set in `mask` (not empty), in every lane.
inline __m256 largestOf(__m256 v, unsigned mask) {
    return across(_mm256_blendv_ps(_mm256_set1_ps(-INFINITY), v, laneMask(mask)),
                  [](__m256 a, __m256 b) { return _mm256_max_ps(a, b); });
}

// Nearest hits of the rays of `group` (one Packet): leaf(ref, lanes) tests the leaf for the rays
// set in `lanes` and may lower their tFar (as the single-ray traversal's: boxes whose entry lies
// beyond tFar times wideRobustScale are culled for that ray). Begins by testing `entryNode` when
// given (a tile's synthetic node, accel/tile_entry.h), else at the reference `start`.
template <class Leaf>
[[gnu::always_inline]] inline void closest(const WideNode* nodes, const Packet& packet, unsigned group, float tMin,
                                           float (&tFar)[lanes], const WideNode* entryNode, std::uint32_t start,
                                           Leaf&& leaf) {
    if (!group || (!entryNode && start == wideEmptyChild)) return;
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    struct Pending {
        std::uint32_t ref;
        unsigned live;  // the rays that go on into it: those whose own test meets its box
        float entry;    // a lower bound of those rays' entry distances into it (the frustum's)
    };
    Pending stack[wide_traverse::stackSize];
    int top = 0;
    std::uint32_t ref = start;
    unsigned live = group;
    __m256 far8 = _mm256_loadu_ps(tFar);
    __m256 packetFar = largestOf(far8, live);
    // Goes on to the nearest child met, pushing the others; false when the rays meet none.
    const auto open = [&](const WideNode& node) {
        __m256 tNear;
        unsigned mask = packet.meet(node, tMin8, packetFar, tNear);
        unsigned raysOf[lanes];
        for (unsigned m = mask; m; m &= m - 1) {
            const int slot = __builtin_ctz(m);
            raysOf[slot] = live & packet.lanesMeeting(node, slot, tMin8, far8);
            if (!raysOf[slot]) mask &= ~(1u << slot);
        }
        if (!mask) return false;
        if (!(mask & (mask - 1))) {
            const int only = __builtin_ctz(mask);
            ref = node.child[only];
            live = raysOf[only];
            return true;
        }
        alignas(32) float entry[8];
        _mm256_store_ps(entry, tNear);
        const int nearest = wide_traverse::pushFarToNear(tNear, entry, laneMask(mask), __builtin_popcount(mask), [&](int slot, float distance) {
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
            far8 = _mm256_loadu_ps(tFar);
        }
        // Pop the nearest pending child that may still hold a closer hit for one of its rays,
        // with those rays only.
        const __m256 cull = _mm256_mul_ps(far8, _mm256_set1_ps(wideRobustScale));
        live = 0;
        while (top > 0 && !live) {
            const Pending& p = stack[--top];
            live = p.live & static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(_mm256_set1_ps(p.entry), cull, _CMP_NGT_UQ)));
            ref = p.ref;
        }
        if (!live) return;
        packetFar = largestOf(far8, live);
    }
}

// Any hits (shadow rays) of the rays of `group`: leaf(ref, lanes) tests the leaf for the rays
// set in `lanes` and returns those it finds blocked, which leave the packet; boxes are tested
// within [tMin, tMax] of each ray. The rays of `group` found blocked.
template <class Leaf>
[[gnu::always_inline]] inline unsigned any(const WideNode* nodes, const Packet& packet, unsigned group, float tMin,
                                           const float (&tMax)[lanes], std::uint32_t root, Leaf&& leaf) {
    if (!group || root == wideEmptyChild) return 0;
    const __m256 tMin8 = _mm256_set1_ps(tMin), far8 = _mm256_loadu_ps(tMax);
    struct Pending {
        std::uint32_t ref;
        unsigned lanes;
    };
    Pending stack[wide_traverse::stackSize];
    int top = 0;
    std::uint32_t ref = root;
    unsigned lanes = group, blocked = 0;
    __m256 packetFar = largestOf(far8, lanes);
    while (true) {
        if (!(ref & wideLeafBit)) {
            const WideNode& node = nodes[ref];
            __m256 tNear;
            unsigned mask = packet.meet(node, tMin8, packetFar, tNear);
            bool going = false;
            unsigned next = 0;
            for (; mask; mask &= mask - 1) {
                const int slot = __builtin_ctz(mask);
                const unsigned in = lanes & packet.lanesMeeting(node, slot, tMin8, far8);
                if (!in) continue;
                if (going) {
                    stack[top++] = {node.child[slot], in};
                } else {
                    going = true;
                    ref = node.child[slot];
                    next = in;
                }
            }
            if (going) {
                lanes = next;
                continue;
            }
        } else {
            blocked |= leaf(ref, lanes);
            if (blocked == group) return blocked;
        }
        const unsigned before = lanes;
        lanes = 0;
        while (top > 0 && !lanes) {
            --top;
            ref = stack[top].ref;
            lanes = stack[top].lanes & ~blocked;
        }
        if (!lanes) return blocked;
        if (lanes != before) packetFar = largestOf(far8, lanes);
    }
}

}  // namespace raycast::wide_frustum
