// The first root of f(t) = f(o + t v) on [t0, t1], found so that no sign change is skipped:
// interval subdivision (Mitchell 1990, "Robust Ray Intersection with Interval Arithmetic";
// Knoll et al. 2009, "Fast Ray Tracing of Arbitrary Implicit Surfaces with Interval and Affine
// Arithmetic") followed by safeguarded Newton iteration (Numerical Recipes 9.4, rtsafe).
//
// Pieces of the ray are taken nearest first from a stack. A piece whose interval value F(T)
// excludes 0 holds no root and is dropped. Where the derivative bound F'(T) excludes 0, f is
// monotone on T and has exactly one root when its end values differ in sign, none otherwise;
// that root is refined. Otherwise the ends of T where the mean value theorem keeps f away from
// zero are clipped off (the second-order "mean value form" of Moore 1966, which prunes far
// better than F(T) alone), and what is left is bounded again or halved. A piece narrower than `minWidth` that still
// may hold a zero without a sign change at its ends (a tangent or touching ray, or interval
// over-estimation) is checked at its midpoint too and then dropped: a zero narrower than
// minWidth that f only touches is no visible surface. The caller picks minWidth relative to the
// surface's size, so the result does not depend on the scene's units.
//
// The same code serves Implicit (F from the compiled expression, evaluated on
// Dual<Interval, 1>) and Blob (F summed from Gaussian bounds), so neither can skip a thin part.
#pragma once

#include <algorithm>
#include <cmath>

#include "geometry/interval.h"

namespace raycast {

struct RangeSample {
    Interval f;       // bounds of f over the piece [a, b]
    Interval df;      // bounds of df/dt over the piece
    double   fa, fb;  // f(a) and f(b) (the blob gets them from the same exponentials)
};

// f's range widened to hold f(a) and f(b) as the caller computed them, so that a piece whose range
// excludes 0 never has an end whose computed sign says otherwise (the range and the point values
// round differently); a NaN range (f undefined over the piece) stays NaN.
inline Interval holdingEnds(const Interval& f, double fa, double fb) {
    if (!(f.lo <= f.hi)) return f;
    return {std::min({f.lo, fa, fb}), std::max({f.hi, fa, fb})};
}

struct PointSample {
    double f;   // f(t)
    double df;  // df/dt
};

namespace detail {
// f is "inside" (>= 0) at one end and "outside" (< 0) at the other; NaN (f undefined) never is.
inline bool signChange(double fa, double fb) { return (fa < 0 && fb >= 0) || (fa >= 0 && fb < 0); }
// How far f, now f0, must travel at a slope of at most |slope| to reach zero: infinite for a
// zero slope, and 0 (no clipping) where f or the slope bound is undefined.
inline double clearance(double f0, double slope) {
    const double c = std::fabs(f0) / std::fabs(slope);
    return c >= 0 ? c : 0.0;
}
}  // namespace detail

// Safeguarded Newton on a bracket [a, b] with signChange(fa, fb), from the secant's root: a Newton step where it stays
// inside the bracket and shrinks the step, a false-position step (Illinois) otherwise, until the
// bracket or the step is below `tolerance` or the doubles run out between its ends. Every step
// stays inside the bracket, which keeps the sign change, so the root is never lost.
template <class Fn>
double refineRoot(const Fn& fn, double a, double b, double fa, double fb, double tolerance) {
    const bool aInside = fa >= 0;
    // Start at the secant's root (regula falsi), far better than the midpoint for a smooth f.
    const double secant = a - fa * (b - a) / (fb - fa);
    double x = secant > a && secant < b ? secant : 0.5 * (a + b), previousStep = b - a;
    int replaced = 0;  // the end the last sample replaced: -1 for a, +1 for b, 0 for none yet
    for (int iteration = 0; iteration < 100; ++iteration) {
        const PointSample s = fn.at(x);
        if (s.f == 0) return x;
        // The Illinois modification of regula falsi (Dowell and Jarratt 1971): an end kept
        // twice in a row has its value halved, so the false position moves off it instead of
        // creeping towards the root from one side.
        if ((s.f >= 0) == aInside) {
            a = x;
            fa = s.f;
            if (replaced == -1) fb *= 0.5;
            replaced = -1;
        } else {
            b = x;
            fb = s.f;
            if (replaced == 1) fa *= 0.5;
            replaced = 1;
        }
        const double newton = x - s.f / s.df;
        const double step = std::fabs(newton - x);
        double next;
        if (newton > a && newton < b && step < 0.5 * previousStep) {
            next = newton;
            previousStep = step;
            if (step <= tolerance) return next;
        } else {
            const double falsePosition = a - fa * (b - a) / (fb - fa);
            next = falsePosition > a && falsePosition < b ? falsePosition : 0.5 * (a + b);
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
    struct Piece { double a, b; };
    constexpr int maxDepth = 96;
    constexpr double clipShare = 0.9;
    Piece stack[maxDepth];
    int top = 0;
    stack[top++] = {t0, t1};
    while (top > 0) {
        const Piece p = stack[--top];
        const RangeSample r = fn.range(p.a, p.b);
        if (!r.f.containsZero()) continue;  // also drops pieces where f is undefined (NaN)
        const bool change = signChange(r.fa, r.fb);
        if (r.df.lo > 0 || r.df.hi < 0) {  // monotone: one root or none
            if (!change) continue;
            root = refineRoot(fn, p.a, p.b, r.fa, r.fb, tolerance);
            return true;
        }
        // Mean-value clipping: f(t) = f(a) + f'(xi) (t - a) with f' bounded by r.df cannot reach
        // zero before t = a + |f(a)| / (the bound of the slope towards zero); likewise back from
        // b. Only 90% of that is clipped, so that f keeps a tenth of |f(a)| at the new end and its
        // sign there is not lost to rounding (a clip landing on the root itself would hide it).
        // What is left may hold a root; a piece that shrank a lot is bounded again.
        const double a = p.a + clipShare * detail::clearance(r.fa, r.fa < 0 ? r.df.hi : r.df.lo);
        const double b = p.b - clipShare * detail::clearance(r.fb, r.fb < 0 ? r.df.lo : r.df.hi);
        if (!(a < b)) {
            if (!change) continue;
            root = refineRoot(fn, p.a, p.b, r.fa, r.fb, tolerance);  // a root within the clipping's rounding
            return true;
        }
        if (b - a < 0.5 * (p.b - p.a)) {
            stack[top++] = {a, b};
            continue;
        }
        const double m = 0.5 * (a + b);
        if (b - a <= minWidth || top + 2 > maxDepth || m <= a || m >= b) {
            // Narrow enough: a sign change is a root; a zero that f only touches gets one last
            // look at the midpoint, and is then let go.
            if (change) {
                root = refineRoot(fn, p.a, p.b, r.fa, r.fb, tolerance);
                return true;
            }
            const double fm = fn.at(m).f;
            if (signChange(r.fa, fm)) { root = refineRoot(fn, p.a, m, r.fa, fm, tolerance); return true; }
            if (signChange(fm, r.fb)) { root = refineRoot(fn, m, p.b, fm, r.fb, tolerance); return true; }
            continue;
        }
        stack[top++] = {m, b};  // far half below, near half on top
        stack[top++] = {a, m};
    }
    return false;
}

}  // namespace raycast
