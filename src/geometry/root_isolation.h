// The first root of f(t) = f(o + t v) on [t0, t1], found so that no sign change is skipped:
// interval subdivision (Mitchell 1990, "Robust Ray Intersection with Interval Arithmetic";
// Knoll et al. 2009, "Fast Ray Tracing of Arbitrary Implicit Surfaces with Interval and Affine
// Arithmetic") followed by safeguarded Newton iteration (Numerical Recipes 9.4, rtsafe).
//
// Pieces of the ray are taken nearest first from a stack. A piece whose interval value F(T)
// excludes 0 holds no root and is dropped. Where the derivative bound F'(T) also excludes 0, f is
// monotone on T and has exactly one root when its end values differ in sign, none otherwise;
// that root is refined. Any other piece is halved. A piece narrower than `minWidth` that still
// may hold a zero without a sign change at its ends (a tangent or touching ray, or interval
// over-estimation) is checked at its midpoint too and then dropped: a zero narrower than
// minWidth that f only touches is no visible surface. The caller picks minWidth relative to the
// surface's size, so the result does not depend on the scene's units.
//
// The same code serves Implicit (F from the compiled expression, evaluated on
// Dual<Interval, 1>) and Blob (F summed from Gaussian bounds), so neither can skip a thin part.
#pragma once

#include <cmath>

#include "geometry/interval.h"

namespace raycast {

struct RangeSample {
    Interval f;   // bounds of f over the piece
    Interval df;  // bounds of df/dt over the piece
};

struct PointSample {
    double f;   // f(t)
    double df;  // df/dt
};

namespace detail {
// f is "inside" (>= 0) at one end and "outside" (< 0) at the other; NaN (f undefined) never is.
inline bool signChange(double fa, double fb) { return (fa < 0 && fb >= 0) || (fa >= 0 && fb < 0); }
}  // namespace detail

// Safeguarded Newton on a bracket [a, b] with signChange(fa, fb): a Newton step where it stays
// inside the bracket and shrinks the step, bisection otherwise, until the bracket or the step
// is below `tolerance` or the doubles run out between its ends.
template <class Fn>
double refineRoot(const Fn& fn, double a, double b, double fa, double tolerance) {
    const bool aInside = fa >= 0;
    double x = 0.5 * (a + b), previousStep = b - a;
    for (int iteration = 0; iteration < 100; ++iteration) {
        const PointSample s = fn.at(x);
        if (s.f == 0) return x;
        if ((s.f >= 0) == aInside) a = x;
        else b = x;
        const double newton = x - s.f / s.df;
        const double step = std::fabs(newton - x);
        double next;
        if (newton > a && newton < b && step < 0.5 * previousStep) {
            next = newton;
            previousStep = step;
            if (step <= tolerance) return next;
        } else {
            next = 0.5 * (a + b);
            previousStep = b - a;
        }
        if (b - a <= tolerance || next <= a || next >= b) return 0.5 * (a + b);
        x = next;
    }
    return x;
}

// `fn.range(a, b)` gives a RangeSample over [a, b], `fn.at(t)` a PointSample. Returns whether
// [t0, t1] holds a root, and the first one in `root`.
template <class Fn>
bool firstRoot(const Fn& fn, double t0, double t1, double minWidth, double tolerance, double& root) {
    using detail::signChange;
    struct Piece { double a, b, fa, fb; };
    constexpr int maxDepth = 96;
    Piece stack[maxDepth];
    int top = 0;
    stack[top++] = {t0, t1, fn.at(t0).f, fn.at(t1).f};
    while (top > 0) {
        const Piece p = stack[--top];
        const RangeSample r = fn.range(p.a, p.b);
        if (!r.f.containsZero()) continue;  // also drops pieces where f is undefined (NaN)
        const bool change = signChange(p.fa, p.fb);
        if (r.df.lo > 0 || r.df.hi < 0) {  // monotone: one root or none
            if (!change) continue;
            root = refineRoot(fn, p.a, p.b, p.fa, tolerance);
            return true;
        }
        const double m = 0.5 * (p.a + p.b);
        const bool narrow = p.b - p.a <= minWidth || top + 2 > maxDepth || m <= p.a || m >= p.b;
        if (narrow && change) {
            root = refineRoot(fn, p.a, p.b, p.fa, tolerance);
            return true;
        }
        const double fm = fn.at(m).f;
        if (narrow) {  // a touching zero: one last look at the midpoint, then let it go
            if (signChange(p.fa, fm)) { root = refineRoot(fn, p.a, m, p.fa, tolerance); return true; }
            if (signChange(fm, p.fb)) { root = refineRoot(fn, m, p.b, fm, tolerance); return true; }
            continue;
        }
        stack[top++] = {m, p.b, fm, p.fb};  // far half below, near half on top
        stack[top++] = {p.a, m, p.fa, fm};
    }
    return false;
}

}  // namespace raycast
