// The plane test of geometry/plane.cpp (t = -(n . o + d) / (n . v), the notes' ray-plane
// intersection) for up to eight rays at once, four lanes of double (AVX2) at a time, for the
// packet queries (accel/packet_queries.h): a packet's primary rays all meet the notes-style
// scene's floor, and its shadow rays all ask it first.
//
// Each lane gives the single-ray test's answer and t bit for bit: the same operations on the
// same values in the same order, including the multiply-adds the compiler makes of the scalar
// code's dot products (-march=x86-64-v3 contracts a.x b.x + a.y b.y + a.z b.z into
// fma(a.z, b.z, fma(a.x, b.x, a.y b.y)), as the scalar test's object code shows). Every IEEE
// operation here rounds each lane as its scalar instruction does. tests/plane_packet_test.cpp
// compares the two ray by ray, so a change of the scalar test or of its compilation shows there.
#pragma once

#include <immintrin.h>

#include "core/ray.h"
#include "geometry/plane.h"

namespace raycast::plane_packet {

// The rays set in `in` (of rays[0..7], in the plane's coordinates) that cross the plane at a t
// in (tMin, tMax[i]), that t in t[i]; lanes outside `in` are neither read nor written.
inline unsigned crossings(const Plane& plane, const Ray* rays, unsigned in, double tMin, const double (&tMax)[8],
                          double (&t)[8]) {
    if (!in) return 0;
    const int first = __builtin_ctz(in);
    const __m256d nx = _mm256_set1_pd(plane.normal.x), ny = _mm256_set1_pd(plane.normal.y),
                  nz = _mm256_set1_pd(plane.normal.z), distance = _mm256_set1_pd(plane.distance);
    const __m256d zero = _mm256_setzero_pd(), signBit = _mm256_set1_pd(-0.0), low = _mm256_set1_pd(tMin);
    unsigned crossed = 0;
    for (int half = 0; half < 2; ++half) {
        if (!(in >> 4 * half & 15u)) continue;
        // The four lanes' rays, a lane outside `in` holding the first lane's. The vectors are
        // made from the rays' doubles (_mm256_set_pd), not loaded from arrays just stored lane by
        // lane: a wide load of narrow stores waits for them to retire (no store forwarding),
        // which made this test slower than the scalar one at fewer instructions.
        const Ray* r[4];
        for (int j = 0; j < 4; ++j) r[j] = &rays[in >> (4 * half + j) & 1 ? 4 * half + j : first];
        const auto gather = [&](auto get) { return _mm256_set_pd(get(*r[3]), get(*r[2]), get(*r[1]), get(*r[0])); };
        const __m256d dx = gather([](const Ray& ray) { return ray.dir.x; });
        const __m256d dy = gather([](const Ray& ray) { return ray.dir.y; });
        const __m256d dz = gather([](const Ray& ray) { return ray.dir.z; });
        // dot(n, v) and -(dot(n, o) + d), as plane.cpp's object code computes them.
        const __m256d denominator = _mm256_fmadd_pd(nz, dz, _mm256_fmadd_pd(nx, dx, _mm256_mul_pd(ny, dy)));
        const __m256d ox = gather([](const Ray& ray) { return ray.origin.x; });
        const __m256d oy = gather([](const Ray& ray) { return ray.origin.y; });
        const __m256d oz = gather([](const Ray& ray) { return ray.origin.z; });
        const __m256d numerator =
            _mm256_xor_pd(_mm256_add_pd(_mm256_fmadd_pd(nz, oz, _mm256_fmadd_pd(nx, ox, _mm256_mul_pd(ny, oy))), distance),
                          signBit);
        // The scalar test's early answers: parallel (denominator 0), or with tMin >= 0 heading
        // away from the plane or starting on it (signs that differ, a zero numerator). Where
        // every lane has one the division is skipped (a floor's shadow rays); otherwise they
        // need no masking, as the interval's test drops their quotients too: +-infinity or NaN
        // for a zero denominator (tMax is at most infinity), t <= 0 or NaN for the others.
        const unsigned lanesIn = in >> 4 * half & 15u;
        unsigned open = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(denominator, zero, _CMP_NEQ_UQ)));
        if (tMin >= 0) {
            const unsigned onPlane = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(numerator, zero, _CMP_EQ_OQ)));
            const unsigned signsDiffer = static_cast<unsigned>(_mm256_movemask_pd(_mm256_xor_pd(numerator, denominator)));
            open &= ~(onPlane | signsDiffer);
        }
        if (!(open & lanesIn)) continue;
        const __m256d quotient = _mm256_div_pd(numerator, denominator);
        const __m256d high = gather([&](const Ray& ray) { return tMax[&ray - rays]; });
        const __m256d within =
            _mm256_and_pd(_mm256_cmp_pd(quotient, low, _CMP_GT_OQ), _mm256_cmp_pd(quotient, high, _CMP_LT_OQ));
        open = static_cast<unsigned>(_mm256_movemask_pd(within)) & lanesIn;
        alignas(32) double quotients[4];
        _mm256_store_pd(quotients, quotient);
        for (unsigned a = open; a; a &= a - 1) t[4 * half + __builtin_ctz(a)] = quotients[__builtin_ctz(a)];
        crossed |= open << 4 * half;
    }
    return crossed;
}

}  // namespace raycast::plane_packet
