// exp(x) for x <= 0, inline and branch-free for the blob's inner loops, on one double or on
// four at once (Double4, GCC/Clang vector extensions: AVX2 with the project's x86-64-v3 flags,
// two SSE2 halves elsewhere). Cody and Waite's reduction x = k ln 2 + r with |r| <= ln 2 / 2
// (ln 2 in two parts so that r keeps its precision), a degree-12 Taylor polynomial for e^r
// (truncation error below 2e-16 relative), and 2^k put directly into the exponent bits: adding
// 1.5 * 2^52 to x / ln 2 rounds it to the integer k and leaves k in the low mantissa bits.
// Arguments below -708 give exp(-708) ~ 3e-308 rather than a subnormal or zero.
//
// Error (fastExpError below): k ln2Hi is exact (ln2Hi has 32 significant bits, |k| <= 1022) and
// so is x - k ln2Hi (Sterbenz), so r is within 4e-17 of x - k ln 2; the Taylor remainder is at
// most |r|^13 / 13! e^|r| <= 2.4e-16 of e^r; Horner's rounding, dominated by the last two steps,
// adds at most about 2.5e-16; the scaling by 2^k is exact. Together below 6e-16 relative, for
// every x in [-708, 0]; blob_test measures it against expl.
#pragma once

#include <bit>
#include <cstdint>

namespace raycast {

using Double4 = double __attribute__((vector_size(32)));
using Int4 = std::int64_t __attribute__((vector_size(32)));

// A bound on |expNonPositive(x) / e^x - 1| for x in [-708, 0], with a margin over the 6e-16 above.
inline constexpr double fastExpError = 1e-15;

namespace detail {
template <class T> struct BitsOf;
template <> struct BitsOf<double> { using type = std::int64_t; };
template <> struct BitsOf<Double4> { using type = Int4; };
}  // namespace detail

template <class T>
inline T expNonPositive(T x) {
    using Bits = typename detail::BitsOf<T>::type;
    constexpr double log2e = 1.4426950408889634, ln2Hi = 6.93147180369123816490e-01, ln2Lo = 1.90821492927058770002e-10;
    constexpr double roundMagic = 6755399441055744.0;  // 1.5 * 2^52
    x = x > -708.0 ? x : -708.0 + 0 * x;
    const T y = x * log2e + roundMagic;
    const T k = y - roundMagic;
    const T r = (x - k * ln2Hi) - k * ln2Lo;
    T p = 0 * x + 1.0 / 479001600;  // 1 / 12!
    constexpr double inverseFactorials[] = {1.0 / 39916800, 1.0 / 3628800, 1.0 / 362880, 1.0 / 40320, 1.0 / 5040, 1.0 / 720,
                                            1.0 / 120,      1.0 / 24,      1.0 / 6,      0.5,          1.0,        1.0};
    for (double c : inverseFactorials) p = p * r + c;
    const Bits scale = (std::bit_cast<Bits>(y) + 1023) << 52;
    return p * std::bit_cast<T>(scale);
}

}  // namespace raycast
