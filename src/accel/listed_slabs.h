// The slab test of a ray against all the listed boxes (accel/listed_boxes.h), four at a time
// in lanes of double (AVX2).
#pragma once

#include <algorithm>
#include <cmath>

#include <immintrin.h>

#include "accel/listed_boxes.h"
#include "core/ray.h"

namespace raycast {

// The ray within [tMin, tMax] against all the boxes: bit i set where it may meet lane i's box;
// entry[i] is where it enters that box (entry may be null). Conservative, so that the hits are
// those of asking every object, as the BVH does (its leaf pre-test is as conservative): the
// boxes are widened by 2^-16 of their coordinates (widenedBox), far more than an object's hit
// point is off its exact surface, and the distances, products with the reciprocal direction,
// are each off their exact value by a few 2^-53 of it, so the exit distance is widened by
// 2^-48 of itself (Ize, "Robust BVH Ray Traversal", JCGT 2013; SceneAccel culls by the entry as
// widely). A zero direction component becomes a tiny one (2^-1000, of its sign), whose huge
// finite reciprocal keeps (bound - origin) * reciprocal from being 0 * infinity, a NaN that
// would drop the box of a ray that runs in one of its faces; a ray with a coordinate that is
// not finite meets every box at tMin (the objects' own tests decide).
constexpr double listedExitWidening = 0x1p-48;

[[gnu::always_inline]] inline unsigned meetsListed(const ListedBoxes& boxes, const Ray& ray, double tMin, double tMax,
                                                   double* entry) {
    const unsigned all = (1u << boxes.count) - 1;
    if (!std::isfinite(ray.origin.x + ray.origin.y + ray.origin.z + ray.dir.x + ray.dir.y + ray.dir.z)) {
        if (entry) std::fill_n(entry, boxes.count, tMin);
        return all;
    }
    // The three reciprocals by one 4-wide division (the fourth lane's is unused): the same
    // quotients as three scalar divisions, each correctly rounded.
    const __m256d signBit = _mm256_set1_pd(-0.0), tiny = _mm256_set1_pd(0x1p-1000);
    const __m256d d = _mm256_set_pd(0.0, ray.dir.z, ray.dir.y, ray.dir.x);
    const __m256d usable = _mm256_cmp_pd(_mm256_andnot_pd(signBit, d), tiny, _CMP_GT_OQ);
    const __m256d clamped = _mm256_blendv_pd(_mm256_or_pd(_mm256_and_pd(signBit, d), tiny), d, usable);
    const __m256d reciprocal = _mm256_div_pd(_mm256_set1_pd(1.0), clamped);
    const __m256d r[3] = {_mm256_permute4x64_pd(reciprocal, 0x00), _mm256_permute4x64_pd(reciprocal, 0x55),
                          _mm256_permute4x64_pd(reciprocal, 0xAA)};
    const __m256d o[3] = {_mm256_set1_pd(ray.origin.x), _mm256_set1_pd(ray.origin.y), _mm256_set1_pd(ray.origin.z)};
    // The four boxes of lanes at to at + 3: where they are met, as bits, their entries into `into`.
    const auto lanes = [&]<unsigned n>(const double (&lo)[3][n], const double (&hi)[3][n], unsigned at, double* into) {
        __m256d t0 = _mm256_set1_pd(tMin), t1 = _mm256_set1_pd(tMax);
        for (int a = 0; a < 3; ++a) {
            const __m256d u = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(lo[a] + at), o[a]), r[a]);
            const __m256d v = _mm256_mul_pd(_mm256_sub_pd(_mm256_load_pd(hi[a] + at), o[a]), r[a]);
            t0 = _mm256_max_pd(t0, _mm256_min_pd(u, v));
            t1 = _mm256_min_pd(t1, _mm256_max_pd(u, v));
        }
        if (into) _mm256_storeu_pd(into + at, t0);
        const __m256d magnitude = _mm256_andnot_pd(signBit, t1);
        const __m256d exit = _mm256_add_pd(t1, _mm256_mul_pd(magnitude, _mm256_set1_pd(listedExitWidening)));
        return static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(t0, exit, _CMP_LE_OQ)));
    };
    if (boxes.count <= 4) return lanes(boxes.lo, boxes.hi, 0, entry) & all;  // one leaf's objects: no loop
    // A group's box holds its lanes' boxes, and the test is monotone in the bounds (each
    // difference and product rounds monotonically, and the exit's widening grows with the exit),
    // so every lane met lies in a group met, with the same answer and entry as without the groups.
    static_assert(ListedBoxes::most / 4 == 4, "the groups' boxes fill one set of lanes");
    unsigned met = 0;
    const unsigned groups = (1u << (boxes.count + 3) / 4) - 1;
    for (unsigned g = lanes(boxes.groupLo, boxes.groupHi, 0, nullptr) & groups; g; g &= g - 1) {
        const unsigned at = 4 * static_cast<unsigned>(__builtin_ctz(g));
        met |= lanes(boxes.lo, boxes.hi, at, entry) << at;
    }
    return met & all;
}

}  // namespace raycast
