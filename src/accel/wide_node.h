// The node of the 8-wide BVHs (the mesh's triangle BVH, accel/triangle_bvh.h, and the blob's
// term BVH, accel/wide_bvh.h) and the one AVX2 slab test that meets a ray with its eight
// children's boxes at once (Wald et al. 2008, "Getting Rid of Packets").
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>

namespace raycast {

// Eight children's boxes as rows lo x, hi x, lo y, hi y, lo z, hi z; empty slots have lo = +inf
// and hi = -inf, which every ray misses. 256 bytes: four cache lines.
struct alignas(64) WideNode {
    float bounds[6][8];
    std::uint32_t child[8];  // what a slot refers to is the tree's own rule (an inner node, a leaf, nothing)
};
static_assert(sizeof(WideNode) == 256);

// Ize 2013 ("Robust BVH Ray Traversal", JCGT) widens the slab test's exit distances by
// 1 + 2 gamma(3) (gamma(n) = n eps / (1 - n eps), eps = 2^-24) to cover the rounding of
// (bound - origin) * (1 / dir). Here the widening is folded into the reciprocal used for the
// exit planes, which rounds once more: 1 + 2 gamma(4) covers the four roundings of an exit
// distance against the three of an entry distance ((1 + eps)^3 / (1 - eps)^4 < 1 + 2 gamma(4)),
// and the per-node multiply leaves the critical path.
inline constexpr float wideRobustScale = 1.0f + 2.0f * (4.0f * 0x1.0p-24f / (1.0f - 4.0f * 0x1.0p-24f));

// A float ray as eight-wide broadcasts, and for each axis which bound row it meets first
// (Williams et al. 2005): with that choice an empty slot (lo = +inf, hi = -inf) is always missed.
// A zero direction component gives an infinite reciprocal; a ray lying in a box's face plane
// then forms 0 * inf = NaN for that slab, and the min/max below take the slab value as their
// first operand, so the NaN drops out (maxps and minps return the second operand) and the
// slab does not cull: a ray along a face or an edge of a box still enters it.
struct WideRay {
    __m256 origin[3], invDir[3], invDirFar[3];  // invDirFar: invDir widened by wideRobustScale
    int nearRow[3], farRow[3];

    WideRay() = default;  // unset, for arrays of a packet's rays
    WideRay(const float org[3], const float dir[3]) {
        for (int a = 0; a < 3; ++a) {
            origin[a] = _mm256_set1_ps(org[a]);
            invDir[a] = _mm256_set1_ps(1.0f / dir[a]);
            invDirFar[a] = _mm256_set1_ps(1.0f / dir[a] * wideRobustScale);
            const bool negative = std::signbit(dir[a]);  // -0 too, whose reciprocal is -inf
            nearRow[a] = 2 * a + negative;
            farRow[a] = 2 * a + !negative;
        }
    }

    // Bit i set when the ray meets child i's box within [tMin, tMax]; entry distances in tNear,
    // the comparison's lanes in `hit`.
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

}  // namespace raycast
