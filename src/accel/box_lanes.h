// Four boxes in lanes of double, and clipToBox's answer for the four at once, bit for bit: the
// same quotients, minima, maxima and comparisons (AVX2). A CSG's query tests the ray against
// every operand's box, and a slab test's six divisions dominate a small operand's cost: four
// boxes share each division instruction.
#pragma once

#include <immintrin.h>

#include "core/aabb.h"
#include "core/ray.h"

namespace raycast {

struct FourBoxes {
    alignas(32) double lo[3][4] = {};
    alignas(32) double hi[3][4] = {};
    unsigned count = 0;  // lanes [0, count) hold boxes

    void push(const Aabb& box) {
        for (int a = 0; a < 3; ++a) {
            lo[a][count] = box.lo[a];
            hi[a][count] = box.hi[a];
        }
        ++count;
    }
};

// Bit i: whether clipToBox(box i, ray, tMin, tMax) holds (bits from count on are clear). As
// clipToBox: an axis the ray is parallel to admits the boxes whose slab holds its origin; any
// other narrows the range by the slab's quotients, axis after axis. std::min and std::max
// keep their first argument on a tie or a NaN, _mm256_min_pd and _mm256_max_pd their second:
// the arguments are swapped.
inline unsigned clipToBoxes(const FourBoxes& boxes, const Ray& ray, double tMin, double tMax) {
    __m256d tNear = _mm256_set1_pd(tMin), tFar = _mm256_set1_pd(tMax), outside = _mm256_setzero_pd();
    for (int a = 0; a < 3; ++a) {
        const __m256d lo = _mm256_load_pd(boxes.lo[a]), hi = _mm256_load_pd(boxes.hi[a]);
        const __m256d o = _mm256_set1_pd(ray.origin[a]);
        const double v = ray.dir[a];
        if (v == 0) {
            outside = _mm256_or_pd(outside, _mm256_or_pd(_mm256_cmp_pd(o, lo, _CMP_LT_OQ), _mm256_cmp_pd(o, hi, _CMP_GT_OQ)));
            continue;
        }
        const __m256d d = _mm256_set1_pd(v);
        const __m256d t0 = _mm256_div_pd(_mm256_sub_pd(lo, o), d), t1 = _mm256_div_pd(_mm256_sub_pd(hi, o), d);
        // if (t0 > t1) swap(t0, t1); tNear = std::max(tNear, t0); tFar = std::min(tFar, t1);
        tNear = _mm256_max_pd(_mm256_min_pd(t1, t0), tNear);
        tFar = _mm256_min_pd(_mm256_max_pd(t0, t1), tFar);
    }
    const __m256d met = _mm256_andnot_pd(outside, _mm256_cmp_pd(tNear, tFar, _CMP_LE_OQ));
    return static_cast<unsigned>(_mm256_movemask_pd(met)) & ((1u << boxes.count) - 1);
}

}  // namespace raycast
