// Four consecutive records of eight doubles (64 bytes each) turned into columns: the blob's
// gathered terms (accel/blob_accel.cpp, RayTerm) are written one record per term and read as
// structure of arrays, four terms to a Double4 (TermArrays).
#pragma once

#include <immintrin.h>

#include "geometry/fast_exp.h"

namespace raycast {

// columns[j][k] = records[8 k + j] for j < 6, k < 4: the first six fields of four records.
// Each record's two halves are loaded whole and transposed four by four (unpack the pairs of
// records, then exchange the 128-bit halves), the same values bit for bit with 8 loads and 14
// shuffles where the lane by lane copy made 24 scalar loads and 24 stores (docs/speed.md,
// "Molecules, twelfth session"). The records need no alignment.
inline void columnsOfFour(const double* records, Double4 (&columns)[6]) {
    const auto half = [&](int record, int h) { return _mm256_loadu_pd(records + 8 * record + 4 * h); };
    const __m256d lo01 = _mm256_unpacklo_pd(half(0, 0), half(1, 0)), hi01 = _mm256_unpackhi_pd(half(0, 0), half(1, 0));
    const __m256d lo23 = _mm256_unpacklo_pd(half(2, 0), half(3, 0)), hi23 = _mm256_unpackhi_pd(half(2, 0), half(3, 0));
    columns[0] = (Double4)_mm256_permute2f128_pd(lo01, lo23, 0x20);
    columns[1] = (Double4)_mm256_permute2f128_pd(hi01, hi23, 0x20);
    columns[2] = (Double4)_mm256_permute2f128_pd(lo01, lo23, 0x31);
    columns[3] = (Double4)_mm256_permute2f128_pd(hi01, hi23, 0x31);
    const __m256d nextLo01 = _mm256_unpacklo_pd(half(0, 1), half(1, 1)), nextHi01 = _mm256_unpackhi_pd(half(0, 1), half(1, 1));
    const __m256d nextLo23 = _mm256_unpacklo_pd(half(2, 1), half(3, 1)), nextHi23 = _mm256_unpackhi_pd(half(2, 1), half(3, 1));
    columns[4] = (Double4)_mm256_permute2f128_pd(nextLo01, nextLo23, 0x20);
    columns[5] = (Double4)_mm256_permute2f128_pd(nextHi01, nextHi23, 0x20);
}

}  // namespace raycast
