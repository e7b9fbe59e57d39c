// Forward-mode automatic differentiation: a value with N partial derivatives, carried through
// every operation by the chain rule (Griewank and Walther, "Evaluating Derivatives", ch. 3).
// Dual<double, 3> gives the exact gradient of an expression (the normal of an implicit
// surface); Dual<double, 1> the derivative along a ray (Newton's method); Dual<Interval, 1>
// bounds the derivative over a piece of the ray (the root finder's monotonicity test).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "geometry/interval.h"

namespace raycast {

template <class T, int N>
struct Dual {
    T v;                     // value
    std::array<T, N> d;      // partial derivatives

    Dual() = default;        // uninitialised, like a double: the evaluator's stack costs nothing
    constexpr Dual(double c) : v(c), d{} {}  // NOLINT: a constant has zero derivatives
    constexpr Dual(const T& value, const std::array<T, N>& partials) : v(value), d(partials) {}
};

namespace detail {
// u' scaled by the outer derivative: the chain rule (g o u)' = g'(u) u'.
template <class T, int N>
constexpr Dual<T, N> chain(const T& value, const T& outer, const Dual<T, N>& u) {
    Dual<T, N> r;
    r.v = value;
    for (int i = 0; i < N; ++i) r.d[i] = outer * u.d[i];
    return r;
}
}  // namespace detail

template <class T, int N>
constexpr Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
    Dual<T, N> r;
    r.v = a.v + b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
    return r;
}
template <class T, int N>
constexpr Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
    Dual<T, N> r;
    r.v = a.v - b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
    return r;
}
template <class T, int N>
constexpr Dual<T, N> operator-(const Dual<T, N>& a) {
    Dual<T, N> r;
    r.v = -a.v;
    for (int i = 0; i < N; ++i) r.d[i] = -a.d[i];
    return r;
}
template <class T, int N>
constexpr Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
    Dual<T, N> r;
    r.v = a.v * b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
}
// (a / b)' = (a' - (a / b) b') / b: one division per partial instead of a division by b^2.
template <class T, int N>
constexpr Dual<T, N> operator/(const Dual<T, N>& a, const Dual<T, N>& b) {
    Dual<T, N> r;
    r.v = a.v / b.v;
    for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) / b.v;
    return r;
}

template <class T, int N>
Dual<T, N> square(const Dual<T, N>& a) {
    if constexpr (std::is_same_v<T, double>) return detail::chain(a.v * a.v, 2 * a.v, a);
    else return detail::chain(square(a.v), T{2.0} * a.v, a);
}
template <class T, int N>
Dual<T, N> powInt(const Dual<T, N>& a, int n) {
    using std::pow;
    if constexpr (std::is_same_v<T, double>) return detail::chain(pow(a.v, n), n * pow(a.v, n - 1), a);
    else return detail::chain(powInt(a.v, n), T{double(n)} * powInt(a.v, n - 1), a);
}
template <class T, int N>
Dual<T, N> exp(const Dual<T, N>& a) {
    using std::exp;
    T e = exp(a.v);
    return detail::chain(e, e, a);
}
template <class T, int N>
Dual<T, N> log(const Dual<T, N>& a) {
    using std::log;
    return detail::chain(log(a.v), T{1.0} / a.v, a);
}
template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& a) {
    using std::sqrt;
    T s = sqrt(a.v);
    return detail::chain(s, T{0.5} / s, a);
}
template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& a) {
    using std::cos, std::sin;
    return detail::chain(sin(a.v), cos(a.v), a);
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& a) {
    using std::cos, std::sin;
    return detail::chain(cos(a.v), -sin(a.v), a);
}
template <class T, int N>
Dual<T, N> tan(const Dual<T, N>& a) {
    using std::tan;
    T t = tan(a.v);
    if constexpr (std::is_same_v<T, double>) return detail::chain(t, 1 + t * t, a);
    else return detail::chain(t, T{1.0} + square(t), a);
}
// x^y = exp(y log x): (x^y)' = x^y (y' log x + y x' / x).
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& x, const Dual<T, N>& y) {
    return exp(y * log(x));
}

// abs, min and max have a kink; at a point on it either one-sided derivative is returned, and
// over an interval that straddles it the derivative bounds cover both sides.
template <class T, int N>
Dual<T, N> abs(const Dual<T, N>& a) {
    if constexpr (std::is_same_v<T, double>) {
        return a.v < 0 ? -a : a;
    } else {
        if (a.v.lo >= 0) return a;
        if (a.v.hi <= 0) return -a;
        Dual<T, N> r;
        r.v = abs(a.v);
        for (int i = 0; i < N; ++i) r.d[i] = hull(a.d[i], -a.d[i]);
        return r;
    }
}
template <class T, int N>
Dual<T, N> min(const Dual<T, N>& a, const Dual<T, N>& b) {
    if constexpr (std::is_same_v<T, double>) {
        return b.v < a.v ? b : a;
    } else {
        if (a.v.hi <= b.v.lo) return a;
        if (b.v.hi <= a.v.lo) return b;
        Dual<T, N> r;
        r.v = min(a.v, b.v);
        for (int i = 0; i < N; ++i) r.d[i] = hull(a.d[i], b.d[i]);
        return r;
    }
}
template <class T, int N>
Dual<T, N> max(const Dual<T, N>& a, const Dual<T, N>& b) {
    if constexpr (std::is_same_v<T, double>) {
        return b.v > a.v ? b : a;
    } else {
        if (a.v.lo >= b.v.hi) return a;
        if (b.v.lo >= a.v.hi) return b;
        Dual<T, N> r;
        r.v = max(a.v, b.v);
        for (int i = 0; i < N; ++i) r.d[i] = hull(a.d[i], b.d[i]);
        return r;
    }
}

}  // namespace raycast
