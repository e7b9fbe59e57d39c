// Real roots of a polynomial on an interval, none missed: the roots of p lie one per piece
// between consecutive roots of p' (p is monotone between them), and those of p' between the
// roots of p'', down to the quadratic, solved in closed form (Yuksel 2022, "High-Performance
// Polynomial Root Finding for Graphics", the critical-point bracketing of sec. 3). Each
// monotone piece whose end values differ in sign holds exactly one root, refined by the
// safeguarded Newton / Illinois iteration that keeps the bracket (geometry/root_isolation.h).
// So a root is never skipped where p changes sign, and never reported where it does not: a
// grazing ray has two close roots with a critical point between them, and its minimum's sign
// decides the hit. Used by the torus's quartic.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "geometry/quadratic.h"
#include "geometry/root_isolation.h"

namespace raycast {

// c[0] + c[1] x + ... + c[N] x^N.
template <std::size_t N>
struct Polynomial {
    std::array<double, N + 1> c{};

    double operator()(double x) const {
        double v = c[N];
        for (std::size_t i = N; i-- > 0;) v = v * x + c[i];
        return v;
    }
    PointSample at(double x) const {  // value and slope, by Horner's rule for both
        double v = c[N], d = 0;
        for (std::size_t i = N; i-- > 0;) {
            d = d * x + v;
            v = v * x + c[i];
        }
        return {v, d};
    }
    Polynomial<N - 1> derivative() const {
        Polynomial<N - 1> d;
        for (std::size_t i = 1; i <= N; ++i) d.c[i - 1] = static_cast<double>(i) * c[i];
        return d;
    }
};

// The roots of p in [lo, hi], ascending, into `roots`; returns how many (at most N).
template <std::size_t N>
int rootsIn(const Polynomial<N>& p, double lo, double hi, double* roots) {
    static_assert(N >= 2);
    // The ends of the monotone pieces: lo, the critical points inside (lo, hi), hi.
    double ends[N + 1];
    int count = 0;
    ends[count++] = lo;
    if constexpr (N == 2) {
        const auto& c = p.c;
        if (c[2] != 0) {
            const double m = -c[1] / (2 * c[2]);
            if (m > lo && m < hi) ends[count++] = m;
        }
    } else {
        double critical[N - 1];
        const int k = rootsIn(p.derivative(), lo, hi, critical);
        for (int i = 0; i < k; ++i)
            if (critical[i] > ends[count - 1] && critical[i] < hi) ends[count++] = critical[i];
    }
    ends[count++] = hi;
    // Width below which a bracket counts as refined: a few ulps of the interval's magnitude.
    const double tolerance = 4 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(lo), std::fabs(hi));
    int found = 0;
    double fa = p(ends[0]);
    for (int i = 0; i + 1 < count; ++i) {
        const double a = ends[i], b = ends[i + 1];
        const double fb = p(b);
        if (fa == 0) {
            if (found == 0 || roots[found - 1] != a) roots[found++] = a;
        } else if (fb != 0 && (fa < 0) != (fb < 0)) {
            roots[found++] = refineRoot(p, a, b, fa, fb, tolerance);
        }
        fa = fb;
    }
    if (fa == 0 && (found == 0 || roots[found - 1] != ends[count - 1])) roots[found++] = ends[count - 1];
    return found;
}

}  // namespace raycast
