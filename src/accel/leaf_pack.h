// A leaf of the scene BVH (accel/scene_bvh.h): up to four objects of any kinds, each with a
// bounding ball in float, so that one SSE test of the ray's distance from the four centres
// (its line's, not the segment's) tells which objects the ray may hit; only those are given to
// their own double-precision test. One pack is 64 bytes, one cache line, and the objects' own
// data (their records, their shapes) are read only for the candidates.
//
// The pre-test is conservative: it never rejects an object whose double test would find a hit,
// so the pictures are those of testing every object of the leaf. The ball holds the object (its
// kind's boundingBall, else the ball around its box), and the float distance is compared with
// the radius widened by far more than the float arithmetic can be off: computing q = f - (f.d /
// d.d) d from f = o - c (the line's closest point to the centre c, relative to it) in float
// rounds o, c and d once each and then each product and sum, which moves q by at most a few tens
// of 2^-24 |max(|o|, |c|)| (the largest coordinate of the origin or the centre bounds |f| and
// every |term| of q); the margin is 2^-16 of that, plus an absolute 2^-60 for underflow. A fused
// multiply-add (GCC contracts the products and sums here) only rounds less. Rays and balls whose
// numbers could overflow float (beyond 2^50, or a direction whose squared length leaves
// [2^-60, 2^60]) skip the pre-test: every object is a candidate.
#pragma once

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/aabb.h"
#include "core/ball.h"
#include "core/ray.h"

namespace raycast {

inline constexpr int leafPackWidth = 4;

struct alignas(64) LeafPack {
    // The balls' centres and radii; an unused lane or a ball that float cannot hold has an
    // infinite radius (always a candidate; the leaf's count masks unused lanes).
    float x[leafPackWidth], y[leafPackWidth], z[leafPackWidth], r[leafPackWidth];

    void set(int lane, const Ball& ball) {
        constexpr double limit = 0x1p50;
        const Vec3& c = ball.centre;
        const bool fits = std::fabs(c.x) < limit && std::fabs(c.y) < limit && std::fabs(c.z) < limit &&
                          ball.radius < limit;  // false for NaN too
        x[lane] = fits ? static_cast<float>(c.x) : 0.0f;
        y[lane] = fits ? static_cast<float>(c.y) : 0.0f;
        z[lane] = fits ? static_cast<float>(c.z) : 0.0f;
        // Rounded up, by an ulp more than the conversion's own rounding.
        r[lane] = fits ? std::nextafter(static_cast<float>(ball.radius), INFINITY) : INFINITY;
    }
};
static_assert(sizeof(LeafPack) == 64);

// The ball around a box: its centre and half its diagonal.
inline Ball ballAround(const Aabb& box) {
    const Vec3 half = 0.5 * (box.hi - box.lo);
    return {box.lo + half, length(half) * (1 + 0x1p-40)};
}

// A ray prepared for the pre-test of the packs.
class PackRay {
public:
    PackRay() = default;  // unset: a packet's array of rays, set lane by lane
    explicit PackRay(const Ray& ray) {
        constexpr double limit = 0x1p50;
        const Vec3& o = ray.origin;
        const double a = lengthSquared(ray.dir);
        const double largest = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)});
        all_ = !(largest < limit && a >= 0x1p-60 && a <= 0x1p60);
        for (int k = 0; k < 3; ++k) {
            o_[k] = _mm_set1_ps(static_cast<float>(o[k]));
            d_[k] = _mm_set1_ps(static_cast<float>(ray.dir[k]));
        }
        invA_ = _mm_set1_ps(static_cast<float>(1 / a));
        largest_ = _mm_set1_ps(static_cast<float>(largest));
    }

    // Bit i set when lane i's ball may meet the ray's line (see above); lanes >= count clear.
    unsigned candidates(const LeafPack& pack, unsigned count) const {
        const unsigned lanes = (1u << count) - 1;
        if (all_) return lanes;
        const __m128 c[3] = {_mm_load_ps(pack.x), _mm_load_ps(pack.y), _mm_load_ps(pack.z)};
        __m128 f[3];
        for (int k = 0; k < 3; ++k) f[k] = _mm_sub_ps(o_[k], c[k]);
        const __m128 s = _mm_mul_ps(
            _mm_add_ps(_mm_add_ps(_mm_mul_ps(f[0], d_[0]), _mm_mul_ps(f[1], d_[1])), _mm_mul_ps(f[2], d_[2])), invA_);
        __m128 l2 = _mm_setzero_ps();
        for (int k = 0; k < 3; ++k) {
            const __m128 q = _mm_sub_ps(f[k], _mm_mul_ps(s, d_[k]));
            l2 = _mm_add_ps(l2, _mm_mul_ps(q, q));
        }
        const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
        const __m128 largest = _mm_max_ps(_mm_max_ps(largest_, _mm_and_ps(c[0], absMask)),
                                          _mm_max_ps(_mm_and_ps(c[1], absMask), _mm_and_ps(c[2], absMask)));
        const __m128 bound = _mm_add_ps(_mm_add_ps(_mm_load_ps(pack.r), _mm_mul_ps(largest, _mm_set1_ps(0x1p-16f))),
                                        _mm_set1_ps(0x1p-60f));
        // Ordered: a NaN distance (an infinite radius times nothing finite) stays a candidate.
        const unsigned far = static_cast<unsigned>(_mm_movemask_ps(_mm_cmp_ps(l2, _mm_mul_ps(bound, bound), _CMP_GT_OQ)));
        return ~far & lanes;
    }

private:
    __m128 o_[3], d_[3], invA_, largest_;
    bool all_;
};

}  // namespace raycast
