// The first root of f(t) on [t0, t1] with no sign change skipped: the CPU's interval
// subdivision with mean-value clipping, then safeguarded Newton / Illinois false position
// (src/geometry/root_isolation.h, which cites the methods), in float. Included once per function
// it serves, with RI_RANGE(a, b) (a RangeSample over [a, b]), RI_AT(t) (vec2 f, df/dt) and the
// names RI_FIRST_ROOT and RI_REFINE defined before it. A user that brackets its roots itself (the
// torus's critical points) defines RI_AT and RI_REFINE only, and gets the refinement alone.

// What every user shares, once per program.
#ifndef RI_SHARED
#define RI_SHARED
// Pieces pending at once: each level halves a piece and keeps one half pending; floats halve a
// piece of the ray at most about 40 times before its ends meet.
const int RI_STACK = 48;

// f is "inside" (>= 0) at one end and "outside" (< 0) at the other; NaN never is.
bool riSignChange(float fa, float fb) { return (fa < 0.0 && fb >= 0.0) || (fa >= 0.0 && fb < 0.0); }
float riClearance(float f0, float slope) {
    const float c = abs(f0) / abs(slope);
    return c >= 0.0 ? c : 0.0;  // NaN (f or the slope undefined): no clipping
}
#endif

float RI_REFINE(float a, float b, float fa, float fb, float tolerance) {
    const bool aInside = fa >= 0.0;
    const float secant = a - fa * (b - a) / (fb - fa);
    float x = secant > a && secant < b ? secant : 0.5 * (a + b), previousStep = b - a;
    int replaced = 0;
    for (int iteration = 0; iteration < 60; ++iteration) {
        const vec2 s = RI_AT(x);
        if (s.x == 0.0) return x;
        if ((s.x >= 0.0) == aInside) {
            a = x;
            fa = s.x;
            if (replaced == -1) fb *= 0.5;
            replaced = -1;
        } else {
            b = x;
            fb = s.x;
            if (replaced == 1) fa *= 0.5;
            replaced = 1;
        }
        const float newton = x - s.x / s.y;
        const float step = abs(newton - x);
        float next;
        if (newton > a && newton < b && step < 0.5 * previousStep) {
            next = newton;
            previousStep = step;
            if (step <= tolerance) return next;
        } else {
            const float falsePosition = a - fa * (b - a) / (fb - fa);
            next = falsePosition > a && falsePosition < b ? falsePosition : 0.5 * (a + b);
            previousStep = b - a;
        }
        if (b - a <= tolerance || next <= a || next >= b) return 0.5 * (a + b);
        x = next;
    }
    return x;
}

#ifdef RI_RANGE
// The loop only finds the bracket of the first root; it is refined once, after the loop, so that
// the refinement (and the function it evaluates) is compiled once.
bool RI_FIRST_ROOT(float t0, float t1, float minWidth, float tolerance, out float root) {
    const float clipShare = 0.9;
    float stackA[RI_STACK], stackB[RI_STACK];
    stackA[0] = t0;
    stackB[0] = t1;
    int top = 1;
    root = 0.0;
    bool found = false;
    float ba = 0.0, bb = 0.0, fba = 0.0, fbb = 0.0;  // the bracket [ba, bb] and f at its ends
    while (top > 0 && !found) {
        --top;
        const float pa = stackA[top], pb = stackB[top];
        const RangeSample r = RI_RANGE(pa, pb);
        if (!containsZero(r.f)) continue;  // also drops pieces where f is undefined (NaN)
        const bool change = riSignChange(r.fa, r.fb);
        ba = pa;
        bb = pb;
        fba = r.fa;
        fbb = r.fb;
        if (r.df.x > 0.0 || r.df.y < 0.0) {  // monotone: one root or none
            found = change;
            continue;
        }
        // Mean-value clipping: f cannot reach zero before a + |f(a)| / (the slope bound towards
        // zero), nor after b less the same from b; 90% of that is clipped. |f(a)| is the float
        // value's less its error bound: near a root the rounding of a sum of many terms can
        // exceed the tenth the CPU's double spares, and a clip by the rounded value then steps
        // over the root (a protein's surface lost entries, its exits showing as first hits).
        const float a = pa + clipShare * riClearance(max(abs(r.fa) - r.error, 0.0), r.fa < 0.0 ? r.df.y : r.df.x);
        const float b = pb - clipShare * riClearance(max(abs(r.fb) - r.error, 0.0), r.fb < 0.0 ? r.df.x : r.df.y);
        if (!(a < b)) {
            found = change;  // a root within the clipping's rounding
            continue;
        }
        if (b - a < 0.5 * (pb - pa)) {
            stackA[top] = a;
            stackB[top] = b;
            ++top;
            continue;
        }
        const float m = 0.5 * (a + b);
        if (b - a <= minWidth || top + 2 > RI_STACK || m <= a || m >= b) {
            // Narrow enough: a sign change is a root; a zero that f only touches gets one look at
            // the midpoint and is let go.
            if (change) {
                found = true;
                continue;
            }
            const float fm = RI_AT(m).x;
            if (riSignChange(r.fa, fm)) {
                bb = m;
                fbb = fm;
                found = true;
            } else if (riSignChange(fm, r.fb)) {
                ba = m;
                fba = fm;
                found = true;
            }
            continue;
        }
        stackA[top] = m;  // far half below, near half on top
        stackB[top] = b;
        stackA[top + 1] = a;
        stackB[top + 1] = m;
        top += 2;
    }
    if (found) root = RI_REFINE(ba, bb, fba, fbb, tolerance);
    return found;
}
#endif

#undef RI_RANGE
#undef RI_AT
#undef RI_FIRST_ROOT
#undef RI_REFINE
