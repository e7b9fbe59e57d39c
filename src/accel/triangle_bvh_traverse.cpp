// Single-ray traversal of the 8-wide triangle BVH: one AVX2 slab test for all eight children,
// hit children visited nearest first (closest hits) or in any order (shadow rays, which stop at
// the first triangle found). Compiled with -ffp-contract=off, as the watertight test requires.
#include <immintrin.h>

#include <cmath>

#include "accel/triangle_bvh.h"

namespace raycast {
namespace {

// Ize 2013: widening the slab test's exit distances by 1 + 2 gamma(3) (gamma(n) = n eps / (1 - n eps),
// eps = 2^-24) covers the rounding of (bound - origin) * (1 / dir).
constexpr float robustScale = 1.0f + 2.0f * (3.0f * 0x1.0p-24f / (1.0f - 3.0f * 0x1.0p-24f));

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
    __m256 origin[3], invDir[3];
    int nearRow[3], farRow[3];

    explicit NodeRay(const float org[3], const float dir[3]) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = _mm256_set1_ps(org[a]);
            invDir[a] = _mm256_set1_ps(1.0f / dir[a]);
            const bool negative = std::signbit(dir[a]);  // -0 too, whose reciprocal is -inf
            nearRow[a] = 2 * a + negative;
            farRow[a] = 2 * a + !negative;
        }
    }

    // Bit i set when the ray meets child i's box within [tMin, tMax]; entry distances in tNear.
    int hits(const WideNode& node, __m256 tMin, __m256 tMax, __m256& tNear) const {
        __m256 n[3], f[3];
        for (int a = 0; a < 3; ++a) {
            n[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[nearRow[a]]), origin[a]), invDir[a]);
            f[a] = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(node.bounds[farRow[a]]), origin[a]), invDir[a]);
        }
        tNear = _mm256_max_ps(n[0], _mm256_max_ps(n[1], _mm256_max_ps(n[2], tMin)));
        const __m256 boxFar = _mm256_min_ps(f[0], _mm256_min_ps(f[1], _mm256_min_ps(f[2], _mm256_set1_ps(INFINITY))));
        const __m256 tFar = _mm256_min_ps(_mm256_mul_ps(boxFar, _mm256_set1_ps(robustScale)), tMax);
        return _mm256_movemask_ps(_mm256_cmp_ps(tNear, tFar, _CMP_LE_OQ));
    }
};

struct Pending {
    std::uint32_t ref;
    float entry;  // distance at which the ray enters the child's box
};

}  // namespace

bool TriangleBvh::intersect(const float origin[3], const float dir[3], float tMin, float tMax, TriangleHit& hit) const {
    if (root_ == emptyChild) return false;
    const NodeRay nodeRay(origin, dir);
    const WatertightRay triRay(origin, dir);
    const __m256 tMin8 = _mm256_set1_ps(tMin);
    Pending stack[stackSize];
    int top = 0;
    std::uint32_t ref = root_;
    std::uint32_t bestPack = 0;
    PackHit best{-1, tMax, 0, 0};
    while (true) {
        if (!(ref & leafBit)) {
            const WideNode& node = nodes_[ref];
            __m256 tNear;
            unsigned mask = static_cast<unsigned>(nodeRay.hits(node, tMin8, _mm256_set1_ps(best.t), tNear));
            if (mask) {
                const int first = __builtin_ctz(mask);
                mask &= mask - 1;
                if (!mask) {  // one child: no stack traffic
                    ref = node.child[first];
                    continue;
                }
                alignas(32) float entry[8];
                _mm256_store_ps(entry, tNear);
                // Push every hit child, then sort the pushed run so that the nearest is on top.
                const int base = top;
                stack[top++] = {node.child[first], entry[first]};
                for (; mask; mask &= mask - 1) {
                    const int i = __builtin_ctz(mask);
                    Pending item{node.child[i], entry[i]};
                    int k = top++;
                    for (; k > base && stack[k - 1].entry < item.entry; --k) stack[k] = stack[k - 1];
                    stack[k] = item;
                }
                ref = stack[--top].ref;
                continue;
            }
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
    hit = {best.t, best.u, best.v, packs_[bestPack].id[best.lane]};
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
            __m256 tNear;
            unsigned mask = static_cast<unsigned>(nodeRay.hits(node, tMin8, tMax8, tNear));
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
