// Interval arithmetic over doubles: [lo, hi] encloses every value a function takes over a box of
// arguments (Moore 1966; Mitchell 1990, "Robust Ray Intersection with Interval Arithmetic").
// The root finder (geometry/root_isolation.h) discards a piece of a ray only when the interval
// value of f over it excludes zero, so these bounds must never be too narrow.
//
// Rounding: each bound is computed in round-to-nearest and then moved outwards, so that it
// encloses the exact result (docs/implicit-surfaces.md, "Rounding"). +, -, *, / and sqrt are
// correctly rounded (IEEE 754), within half an ulp: one ulp outwards (roundDown, roundUp)
// covers them. exp, log, sin, cos, tan and std::pow are glibc's, which are not correctly rounded
// but stay within a few ulps; their bounds move libmUlps outwards. Negation, abs, min and max are
// exact. NaN in either bound means "undefined over the whole interval" (sqrt or log of a wholly
// negative interval) and is treated as "no surface here".
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace raycast {

namespace detail {
// At least `ulps` ulps below v: v (1 -+ ulps 2^-52) lies that far below a normal v, whichever its
// sign, and the 2^-1074 moves a zero or subnormal v; +-inf and NaN stay as they are.
inline double roundDown(double v, double ulps = 1) { return v * (v > 0 ? 1 - ulps * 0x1p-52 : 1 + ulps * 0x1p-52) - 0x1p-1074; }
inline double roundUp(double v, double ulps = 1) { return v * (v > 0 ? 1 + ulps * 0x1p-52 : 1 - ulps * 0x1p-52) + 0x1p-1074; }
}  // namespace detail

// How far (in ulps) glibc's double exp, log, sin, cos, tan and pow are trusted to be from the exact
// value; expr_test measures their largest error against long double (below 1 ulp).
inline constexpr double libmUlps = 4;

struct Interval {
    double lo, hi;

    Interval() = default;  // uninitialised, like a double; Interval{} is [0, 0]
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: a number is a point interval
    constexpr Interval(double lo_, double hi_) : lo(lo_), hi(hi_) {}

    constexpr bool contains(double v) const { return lo <= v && v <= hi; }
    constexpr bool containsZero() const { return lo <= 0 && 0 <= hi; }  // false for NaN
    constexpr double width() const { return hi - lo; }
};

inline constexpr double intervalInf = HUGE_VAL;
inline constexpr Interval entire{-intervalInf, intervalInf};

constexpr Interval hull(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

inline Interval operator+(const Interval& a, const Interval& b) {
    return {detail::roundDown(a.lo + b.lo), detail::roundUp(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return {detail::roundDown(a.lo - b.hi), detail::roundUp(a.hi - b.lo)};
}
constexpr Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }

namespace detail {
// a * b with 0 * inf = 0: in interval arithmetic over the extended reals a zero factor bounds
// the product by zero whatever the other bound is (an unbounded interval is a limit, not inf).
constexpr double mulBound(double a, double b) { return (a == 0 || b == 0) ? 0.0 : a * b; }
}  // namespace detail

// The exact result lies within one ulp of the rounded one: [roundDown, roundUp] of it.
inline Interval outwards(double lo, double hi, double ulps = 1) { return {detail::roundDown(lo, ulps), detail::roundUp(hi, ulps)}; }

inline Interval operator*(const Interval& a, const Interval& b) {
    using detail::mulBound;
    if (a.lo >= 0 && b.lo >= 0) return outwards(mulBound(a.lo, b.lo), mulBound(a.hi, b.hi));  // the common case
    double p0 = mulBound(a.lo, b.lo), p1 = mulBound(a.lo, b.hi), p2 = mulBound(a.hi, b.lo), p3 = mulBound(a.hi, b.hi);
    return outwards(std::min({p0, p1, p2, p3}), std::max({p0, p1, p2, p3}));
}

inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.containsZero()) return entire;  // a pole may lie inside: f is unbounded there
    return a * outwards(1.0 / b.hi, 1.0 / b.lo);
}

// x^2, tighter than x * x (which ignores that both factors are the same number).
inline Interval square(const Interval& a) {
    if (a.lo >= 0) return outwards(a.lo * a.lo, a.hi * a.hi);
    if (a.hi <= 0) return outwards(a.hi * a.hi, a.lo * a.lo);
    return {0.0, detail::roundUp(std::max(a.lo * a.lo, a.hi * a.hi))};
}

// x^n for an integer n: odd powers are monotone, even powers have their minimum at 0.
inline Interval powInt(const Interval& a, int n) {
    if (n == 0) return Interval{1.0};
    if (n < 0) return Interval{1.0} / powInt(a, -n);
    double l = std::pow(a.lo, n), h = std::pow(a.hi, n);
    if (n % 2 == 1) return outwards(l, h, libmUlps);
    if (a.lo >= 0) return outwards(l, h, libmUlps);
    if (a.hi <= 0) return outwards(h, l, libmUlps);
    return {0.0, detail::roundUp(std::max(l, h), libmUlps)};
}

// exp is positive: a lower bound rounded below 0 is put back at 0.
inline Interval exp(const Interval& a) { return {std::max(0.0, detail::roundDown(std::exp(a.lo), libmUlps)), detail::roundUp(std::exp(a.hi), libmUlps)}; }

// Restricted to the domain x > 0 (x >= 0 for sqrt): the part of the interval where f is defined.
inline Interval log(const Interval& a) {
    if (!(a.hi > 0)) return {NAN, NAN};
    return {a.lo > 0 ? detail::roundDown(std::log(a.lo), libmUlps) : -intervalInf, detail::roundUp(std::log(a.hi), libmUlps)};
}
inline Interval sqrt(const Interval& a) {
    if (!(a.hi >= 0)) return {NAN, NAN};
    return {a.lo > 0 ? std::max(0.0, detail::roundDown(std::sqrt(a.lo))) : 0.0, detail::roundUp(std::sqrt(a.hi))};
}

inline Interval abs(const Interval& a) {
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0.0, std::max(-a.lo, a.hi)};
}
inline Interval min(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline Interval max(const Interval& a, const Interval& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

// sin over [lo, hi]: the endpoint values, widened to +-1 where the interval holds a crest
// (pi/2 + 2k pi) or a trough (-pi/2 + 2k pi). A crest the rounded test misses lies within a few
// ulps of an end (for |x| below 1e7 or so), where sin is within (that distance)^2 / 2 of 1, far
// inside the libmUlps widening.
inline Interval sin(const Interval& a) {
    constexpr double pi = std::numbers::pi, twoPi = 2 * std::numbers::pi;
    if (!(a.hi - a.lo < twoPi)) return {-1.0, 1.0};  // also for infinite or NaN bounds
    double s0 = std::sin(a.lo), s1 = std::sin(a.hi);
    Interval r = outwards(std::min(s0, s1), std::max(s0, s1), libmUlps);
    double crest = pi / 2 + twoPi * std::ceil((a.lo - pi / 2) / twoPi);
    if (crest <= a.hi) r.hi = 1.0;
    double trough = -pi / 2 + twoPi * std::ceil((a.lo + pi / 2) / twoPi);
    if (trough <= a.hi) r.lo = -1.0;
    return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}
// cos x = sin(x + pi/2), with pi/2 itself enclosed: the double nearest it lies below it.
inline Interval cos(const Interval& a) {
    constexpr double halfPi = std::numbers::pi / 2;
    return sin(a + Interval{halfPi, detail::roundUp(halfPi)});
}

// tan is monotone between its poles pi/2 + k pi; an interval holding a pole is unbounded. A
// pole the rounded test misses leaves a huge bound on one side, not a wrong one: tan keeps its
// sign up to the pole.
inline Interval tan(const Interval& a) {
    constexpr double pi = std::numbers::pi;
    if (!(a.hi - a.lo < pi)) return entire;
    double pole = pi / 2 + pi * std::ceil((a.lo - pi / 2) / pi);
    if (pole <= a.hi) return entire;
    return outwards(std::tan(a.lo), std::tan(a.hi), libmUlps);
}

// x^y = exp(y log x) on x > 0, the domain where a real power with any real exponent is defined.
inline Interval pow(const Interval& x, const Interval& y) { return exp(y * log(x)); }

}  // namespace raycast
