// Interval arithmetic over doubles: [lo, hi] encloses every value a function takes over a box of
// arguments (Moore 1966; Mitchell 1990, "Robust Ray Intersection with Interval Arithmetic").
// The root finder (geometry/root_isolation.h) discards a piece of a ray only when the interval
// value of f over it excludes zero, so these bounds must never be too narrow.
//
// Rounding: results are computed in round-to-nearest, not with directed rounding. A bound can
// then be off by a few ulps, which matters only for a zero of f exactly at the bound's last
// bits: far below the root finder's width tolerance (1e-7 of the surface's box), so it cannot
// open a visible hole. NaN in either bound means "undefined over the whole interval" (sqrt or
// log of a wholly negative interval) and is treated as "no surface here".
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

namespace raycast {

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

constexpr Interval operator+(const Interval& a, const Interval& b) { return {a.lo + b.lo, a.hi + b.hi}; }
constexpr Interval operator-(const Interval& a, const Interval& b) { return {a.lo - b.hi, a.hi - b.lo}; }
constexpr Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }

namespace detail {
// a * b with 0 * inf = 0: in interval arithmetic over the extended reals a zero factor bounds
// the product by zero whatever the other bound is (an unbounded interval is a limit, not inf).
constexpr double mulBound(double a, double b) { return (a == 0 || b == 0) ? 0.0 : a * b; }
}  // namespace detail

constexpr Interval operator*(const Interval& a, const Interval& b) {
    using detail::mulBound;
    if (a.lo >= 0 && b.lo >= 0) return {mulBound(a.lo, b.lo), mulBound(a.hi, b.hi)};  // the common case
    double p0 = mulBound(a.lo, b.lo), p1 = mulBound(a.lo, b.hi), p2 = mulBound(a.hi, b.lo), p3 = mulBound(a.hi, b.hi);
    return {std::min({p0, p1, p2, p3}), std::max({p0, p1, p2, p3})};
}

constexpr Interval operator/(const Interval& a, const Interval& b) {
    if (b.containsZero()) return entire;  // a pole may lie inside: f is unbounded there
    return a * Interval{1.0 / b.hi, 1.0 / b.lo};
}

// x^2, tighter than x * x (which ignores that both factors are the same number).
constexpr Interval square(const Interval& a) {
    if (a.lo >= 0) return {a.lo * a.lo, a.hi * a.hi};
    if (a.hi <= 0) return {a.hi * a.hi, a.lo * a.lo};
    return {0.0, std::max(a.lo * a.lo, a.hi * a.hi)};
}

// x^n for an integer n: odd powers are monotone, even powers have their minimum at 0.
inline Interval powInt(const Interval& a, int n) {
    if (n == 0) return Interval{1.0};
    if (n < 0) return Interval{1.0} / powInt(a, -n);
    double l = std::pow(a.lo, n), h = std::pow(a.hi, n);
    if (n % 2 == 1) return {l, h};
    if (a.lo >= 0) return {l, h};
    if (a.hi <= 0) return {h, l};
    return {0.0, std::max(l, h)};
}

inline Interval exp(const Interval& a) { return {std::exp(a.lo), std::exp(a.hi)}; }

// Restricted to the domain x > 0 (x >= 0 for sqrt): the part of the interval where f is defined.
inline Interval log(const Interval& a) {
    if (!(a.hi > 0)) return {NAN, NAN};
    return {a.lo > 0 ? std::log(a.lo) : -intervalInf, std::log(a.hi)};
}
inline Interval sqrt(const Interval& a) {
    if (!(a.hi >= 0)) return {NAN, NAN};
    return {a.lo > 0 ? std::sqrt(a.lo) : 0.0, std::sqrt(a.hi)};
}

inline Interval abs(const Interval& a) {
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0.0, std::max(-a.lo, a.hi)};
}
inline Interval min(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline Interval max(const Interval& a, const Interval& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

// sin over [lo, hi]: the endpoint values, widened to +-1 where the interval holds a crest
// (pi/2 + 2k pi) or a trough (-pi/2 + 2k pi).
inline Interval sin(const Interval& a) {
    constexpr double pi = std::numbers::pi, twoPi = 2 * std::numbers::pi;
    if (!(a.hi - a.lo < twoPi)) return {-1.0, 1.0};  // also for infinite or NaN bounds
    double s0 = std::sin(a.lo), s1 = std::sin(a.hi);
    Interval r{std::min(s0, s1), std::max(s0, s1)};
    double crest = pi / 2 + twoPi * std::ceil((a.lo - pi / 2) / twoPi);
    if (crest <= a.hi) r.hi = 1.0;
    double trough = -pi / 2 + twoPi * std::ceil((a.lo + pi / 2) / twoPi);
    if (trough <= a.hi) r.lo = -1.0;
    return r;
}
inline Interval cos(const Interval& a) { return sin(a + Interval{std::numbers::pi / 2}); }

// tan is monotone between its poles pi/2 + k pi; an interval holding a pole is unbounded.
inline Interval tan(const Interval& a) {
    constexpr double pi = std::numbers::pi;
    if (!(a.hi - a.lo < pi)) return entire;
    double pole = pi / 2 + pi * std::ceil((a.lo - pi / 2) / pi);
    if (pole <= a.hi) return entire;
    return {std::tan(a.lo), std::tan(a.hi)};
}

// x^y = exp(y log x) on x > 0, the domain where a real power with any real exponent is defined.
inline Interval pow(const Interval& x, const Interval& y) { return exp(y * log(x)); }

}  // namespace raycast
