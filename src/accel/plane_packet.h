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
    const __m256d signBit = _mm256_set1_pd(-0.0), low = _mm256_set1_pd(tMin);
    unsigned crossed = 0;
    for (int half = 0; half < 2; ++half) {
        if (!(in >> 4 * half & 15u)) continue;
        // The four lanes' coordinates, a lane outside `in` holding the first lane's ray.
        alignas(32) double ox[4], oy[4], oz[4], dx[4], dy[4], dz[4], high[4];
        for (int j = 0; j < 4; ++j) {
            const int i = 4 * half + j;
            const int from = in >> i & 1 ? i : first;
            const Ray& ray = rays[from];
            ox[j] = ray.origin.x, oy[j] = ray.origin.y, oz[j] = ray.origin.z;
            dx[j] = ray.dir.x, dy[j] = ray.dir.y, dz[j] = ray.dir.z;
            high[j] = tMax[from];
        }
        // dot(n, v) and -(dot(n, o) + d), as plane.cpp's object code computes them.
        const __m256d denominator =
            _mm256_fmadd_pd(nz, _mm256_load_pd(dz), _mm256_fmadd_pd(nx, _mm256_load_pd(dx), _mm256_mul_pd(ny, _mm256_load_pd(dy))));
        const __m256d numerator = _mm256_xor_pd(
            _mm256_add_pd(_mm256_fmadd_pd(nz, _mm256_load_pd(oz),
                                          _mm256_fmadd_pd(nx, _mm256_load_pd(ox), _mm256_mul_pd(ny, _mm256_load_pd(oy)))),
                          distance),
            signBit);
        // The scalar test's early answers are not repeated, as they drop only quotients that the
        // interval's test drops too, and the division is done for all four lanes anyway: a parallel
        // ray (denominator 0) has a quotient of +-infinity or NaN, outside (tMin, tMax) as tMax is
        // at most infinity; one heading away from the plane or starting on it, when tMin >= 0, has
        // a quotient of opposite signs or a zero numerator, t <= 0 or NaN.
        const __m256d quotient = _mm256_div_pd(numerator, denominator);
        const __m256d within = _mm256_and_pd(_mm256_cmp_pd(quotient, low, _CMP_GT_OQ),
                                             _mm256_cmp_pd(quotient, _mm256_load_pd(high), _CMP_LT_OQ));
        const unsigned open = static_cast<unsigned>(_mm256_movemask_pd(within)) & (in >> 4 * half & 15u);
        alignas(32) double quotients[4];
        _mm256_store_pd(quotients, quotient);
        for (unsigned a = open; a; a &= a - 1) t[4 * half + __builtin_ctz(a)] = quotients[__builtin_ctz(a)];
        crossed |= open << 4 * half;
    }
    return crossed;
}

}  // namespace raycast::plane_packet
