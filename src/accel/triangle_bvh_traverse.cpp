// Single-ray traversal of the 8-wide triangle BVH: one AVX2 slab test for all eight children,
// hit children visited nearest first (closest hits) or in any order (shadow rays, which stop at
// the first triangle found). Compiled with -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include <cmath>

#include "accel/triangle_bvh.h"

namespace raycast {
namespace {

// Ize 2013 widens the slab test's exit distances by 1 + 2 gamma(3) (gamma(n) = n eps / (1 - n eps),
// eps = 2^-24) to cover the rounding of (bound - origin) * (1 / dir). Here the widening is folded
// into the reciprocal used for the exit planes, which rounds once more: 1 + 2 gamma(4) covers the
// four roundings of an exit distance against the three of an entry distance
// ((1 + eps)^3 / (1 - eps)^4 < 1 + 2 gamma(4)), and the per-node multiply leaves the critical path.
constexpr float robustScale = 1.0f + 2.0f * (4.0f * 0x1.0p-24f / (1.0f - 4.0f * 0x1.0p-24f));

// Nodes along one path push at most 7 children each; the builder bounds the depth well below
// stackSize / 7 (maxSahDepth plus a median-split tail).
constexpr int stackSize = 512;

// The ray as eight-wide broadcasts, and for each axis which bound row the ray meets first
// (Williams et al. 2005): with that choice an empty slot (lo = +inf, hi = -inf) is always missed.
// A zero direction component gives an infinite reciprocal; a ray lying in a box's face plane
// then forms 0 * inf = NaN for that slab, and the min/max below take the slab value as their
// first operand, so the NaN drops out (maxps and minps return the second operand) and the
// slab does not cull: a ray along a face or an edge of a box still enters it.
struct NodeRay {
    __m256 origin[3], invDir[3], invDirFar[3];  // invDirFar: invDir widened by robustScale
    int nearRow[3], farRow[3];

    explicit NodeRay(const float org[3], const float dir[3]) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = _mm256_set1_ps(org[a]);
            invDir[a] = _mm256_set1_ps(1.0f / dir[a]);
            invDirFar[a] = _mm256_set1_ps(1.0f / dir[a] * robustScale);
            const bool negative = std::signbit(dir[a]);  // -0 too, whose reciprocal is -inf
            nearRow[a] = 2 * a + negative;
            farRow[a] = 2 * a + !negative;
        }
    }

    // Bit i set when the ray meets child i's box within [tMin, tMax]; entry distances in tNear.
    int hits(const WideNode& node, __m256 tMin, __m256 tMax, __m256& tNear, __m256& hit) const {
        __m256 n[3], f[3];
        for (int a = 0; a < 3; ++a) {
            n[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[nearRow[a]]), origin[a]), invDir[a]);
            f[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[farRow[a]]), origin[a]), invDirFar[a]);
        }
        tNear = _mm256_max_ps(n[0], _mm256_max_ps(n[1], _mm256_max_ps(n[2], tMin)));
        const __m256 tFar = _mm256_min_ps(f[0], _mm256_min_ps(f[1], _mm256_min_ps(f[2], tMax)));
        hit = _mm256_cmp_ps(tNear, tFar, _CMP_LE_OQ);
        return _mm256_movemask_ps(hit);
    }
};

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
    const NodeRay nodeRay(origin, dir);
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
        const float cull = best.t * robustScale;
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
    const NodeRay nodeRay(origin, dir);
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
