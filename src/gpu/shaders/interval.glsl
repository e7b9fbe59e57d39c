// Interval arithmetic in float with outward widening (Moore 1966; Knoll et al. 2009, "Fast Ray
// Tracing of Arbitrary Implicit Surfaces with Interval and Affine Arithmetic"), and the forward
// derivatives the generated expression code (src/gpu/glsl_expression.cpp) is written in, as the
// CPU's geometry/interval.h and geometry/dual.h compute them in double.
//
// GLSL has no directed rounding, so every bound is moved outwards past the operation's error
// bound as the GLSL 4.50 specification states it (section 4.7.1): +, -, * are correctly rounded
// (half an ulp: one ulp outwards covers it), 1/x is within 2.5 ulp, exp within 3 + 2|x| ulp, log
// within 3 ulp (2^-21 absolute on [0.5, 2]), sqrt within 5 ulp (1 / inversesqrt). The
// trigonometric functions' precision is left undefined there; they are widened by 2^-11 plus
// 2^-22 |x|, the bound OpenGL ES 3 requires on [-pi, pi] with an allowance for range reduction.
// A bound can only grow: the root isolation that drops a piece whose interval excludes zero
// never drops a root, it may only split a piece more than needed.
//
// Types: an interval is a vec2 (lo, hi); a value with one derivative (along the ray) a vec2
// (v, d); an interval with an interval derivative a vec4 (v.lo, v.hi, d.lo, d.hi); a value
// with the three partials of the gradient a vec4 (v, dx, dy, dz).

const float TINY = 1.17549435e-38;         // the smallest normal float: what a zero may be off by
const vec2 ENTIRE = vec2(-INF, INF);
const float TRIG_ERROR = 1.0 / 2048.0;     // 2^-11
const float TRIG_REDUCTION = 2.3841858e-7; // 2^-22 per unit of |x|

// x moved outwards by k ulps of itself, and past zero by the smallest normal (a result that a
// GPU flushed to zero).
float down(float x, float k) { return x - abs(x) * (k * ULP) - TINY; }
float up(float x, float k) { return x + abs(x) * (k * ULP) + TINY; }
vec2 widen(vec2 a, float k) { return vec2(down(a.x, k), up(a.y, k)); }
vec2 widenBy(vec2 a, float e) { return vec2(a.x - e, a.y + e); }  // by an absolute error

bool containsZero(vec2 a) { return a.x <= 0.0 && 0.0 <= a.y; }  // false for NaN
vec2 hull(vec2 a, vec2 b) { return vec2(min(a.x, b.x), max(a.y, b.y)); }

// ---- intervals -----------------------------------------------------------------------------

vec2 iAdd(vec2 a, vec2 b) { return widen(vec2(a.x + b.x, a.y + b.y), 1.0); }
vec2 iSub(vec2 a, vec2 b) { return widen(vec2(a.x - b.y, a.y - b.x), 1.0); }
vec2 iNeg(vec2 a) { return vec2(-a.y, -a.x); }

// a * b with 0 * inf = 0 (a zero factor bounds the product by zero in the extended reals).
float mulBound(float a, float b) { return (a == 0.0 || b == 0.0) ? 0.0 : a * b; }
vec2 iMul(vec2 a, vec2 b) {
    const float p0 = mulBound(a.x, b.x), p1 = mulBound(a.x, b.y), p2 = mulBound(a.y, b.x), p3 = mulBound(a.y, b.y);
    return widen(vec2(min(min(p0, p1), min(p2, p3)), max(max(p0, p1), max(p2, p3))), 1.0);
}
vec2 iRecip(vec2 b) {  // b must exclude zero
    return widen(vec2(1.0 / b.y, 1.0 / b.x), 3.0);
}
vec2 iDiv(vec2 a, vec2 b) {
    if (containsZero(b)) return ENTIRE;  // a pole may lie inside
    return iMul(a, iRecip(b));
}
vec2 iSquare(vec2 a) {
    if (a.x >= 0.0) return widen(vec2(a.x * a.x, a.y * a.y), 1.0);
    if (a.y <= 0.0) return widen(vec2(a.y * a.y, a.x * a.x), 1.0);
    return vec2(0.0, up(max(a.x * a.x, a.y * a.y), 1.0));
}

// |x|^n by repeated squaring: at most 2 log2(n) + 1 roundings, each half an ulp.
float powAbs(float x, int n) {
    float base = abs(x), r = 1.0;
    for (int e = n; e > 0; e >>= 1) {
        if ((e & 1) != 0) r *= base;
        base *= base;
    }
    return r;
}
float powIntPoint(float x, int n) {  // x^n for n >= 0, negative x too (GLSL's pow is undefined there)
    const float r = powAbs(x, n);
    return x < 0.0 && (n & 1) != 0 ? -r : r;
}
float powUlps(int n) { return 2.0 * float(findMSB(max(n, 1))) + 3.0; }
vec2 iPowNatural(vec2 a, int n) {  // n >= 1 (GLSL has no recursion: negative powers divide after)
    const float k = powUlps(n);
    const float l = powIntPoint(a.x, n), h = powIntPoint(a.y, n);
    if ((n & 1) == 1 || a.x >= 0.0) return widen(vec2(l, h), k);
    if (a.y <= 0.0) return widen(vec2(h, l), k);
    return vec2(0.0, up(max(l, h), k));
}
vec2 iPowInt(vec2 a, int n) {
    if (n == 0) return vec2(1.0);
    return n > 0 ? iPowNatural(a, n) : iDiv(vec2(1.0), iPowNatural(a, -n));
}

vec2 iExp(vec2 a) { return vec2(down(exp(a.x), 4.0 + 2.0 * abs(a.x)), up(exp(a.y), 4.0 + 2.0 * abs(a.y))); }

float logError(float x, float y) { return abs(y) * (4.0 * ULP) + 4.8e-7 + TINY; }  // 3 ulp, or 2^-21 near 1
vec2 iLog(vec2 a) {  // restricted to x > 0, where log is defined
    if (!(a.y > 0.0)) return vec2(uintBitsToFloat(0x7fc00000u));
    const float h = log(a.y);
    const float l = a.x > 0.0 ? log(a.x) : -INF;
    return vec2(l - logError(a.x, l), h + logError(a.y, h));
}
vec2 iSqrt(vec2 a) {  // restricted to x >= 0
    if (!(a.y >= 0.0)) return vec2(uintBitsToFloat(0x7fc00000u));
    return vec2(a.x > 0.0 ? max(0.0, down(sqrt(a.x), 6.0)) : 0.0, up(sqrt(a.y), 6.0));
}
vec2 iAbs(vec2 a) {
    if (a.x >= 0.0) return a;
    if (a.y <= 0.0) return iNeg(a);
    return vec2(0.0, max(-a.x, a.y));
}
vec2 iMin(vec2 a, vec2 b) { return vec2(min(a.x, b.x), min(a.y, b.y)); }
vec2 iMax(vec2 a, vec2 b) { return vec2(max(a.x, b.x), max(a.y, b.y)); }

const float PI = 3.14159265358979;
const float TWO_PI = 6.28318530717959;

float trigError(vec2 a) { return TRIG_ERROR + TRIG_REDUCTION * max(abs(a.x), abs(a.y)); }
// sin over [lo, hi]: the end values, widened to +-1 where the interval holds a crest or a trough.
vec2 iSin(vec2 a) {
    if (!(a.y - a.x < TWO_PI)) return vec2(-1.0, 1.0);  // also for infinite or NaN bounds
    const float s0 = sin(a.x), s1 = sin(a.y);
    vec2 r = vec2(min(s0, s1), max(s0, s1));
    const float crest = PI / 2.0 + TWO_PI * ceil((a.x - PI / 2.0) / TWO_PI);
    if (crest <= a.y) r.y = 1.0;
    const float trough = -PI / 2.0 + TWO_PI * ceil((a.x + PI / 2.0) / TWO_PI);
    if (trough <= a.y) r.x = -1.0;
    return widenBy(r, trigError(a));
}
vec2 iCos(vec2 a) { return iSin(iAdd(a, vec2(PI / 2.0))); }
// tan is monotone between its poles pi/2 + k pi; an interval holding a pole is unbounded.
vec2 iTan(vec2 a) {
    if (!(a.y - a.x < PI)) return ENTIRE;
    const float pole = PI / 2.0 + PI * ceil((a.x - PI / 2.0) / PI);
    if (pole <= a.y) return ENTIRE;
    const float l = tan(a.x), h = tan(a.y);
    return vec2(l - trigError(a) * (1.0 + l * l), h + trigError(a) * (1.0 + h * h));
}
vec2 iPow(vec2 x, vec2 y) { return iExp(iMul(y, iLog(x))); }  // x^y = exp(y log x) on x > 0

// ---- values with derivatives: one along the ray (vec2, Newton steps), the gradient (vec4, normals)

// The value in x, its derivatives in the swizzle D (y; yzw); ONE is the constant 1 of type T. One
// definition of the rules for both types, which GLSL tells apart by overloading.
#define DUAL_ARITHMETIC(T, D, ONE) \
T dAdd(T a, T b) { return a + b; } \
T dSub(T a, T b) { return a - b; } \
T dNeg(T a) { return -a; } \
T dMul(T a, T b) { T m = a * b.x; m.D += a.x * b.D; return m; } \
T dDiv(T a, T b) { \
    const float r = a.x / b.x; \
    T q = a; \
    q.x = r; \
    q.D = (a.D - r * b.D) / b.x; \
    return q; \
} \
T dChain(float value, float outer, T u) { T c = outer * u; c.x = value; return c; } \
T dSquare(T a) { return dChain(a.x * a.x, 2.0 * a.x, a); } \
T dPowNatural(T a, int n) { return dChain(powIntPoint(a.x, n), float(n) * powIntPoint(a.x, n - 1), a); } \
T dPowInt(T a, int n) { \
    if (n == 0) return ONE; \
    return n > 0 ? dPowNatural(a, n) : dDiv(ONE, dPowNatural(a, -n)); \
} \
T dExp(T a) { const float e = exp(a.x); return dChain(e, e, a); } \
T dLog(T a) { return dChain(log(a.x), 1.0 / a.x, a); } \
T dSqrt(T a) { const float s = sqrt(a.x); return dChain(s, 0.5 / s, a); } \
T dSin(T a) { return dChain(sin(a.x), cos(a.x), a); } \
T dCos(T a) { return dChain(cos(a.x), -sin(a.x), a); } \
T dTan(T a) { const float t = tan(a.x); return dChain(t, 1.0 + t * t, a); } \
T dAbs(T a) { return a.x < 0.0 ? -a : a; } \
T dMin(T a, T b) { return b.x < a.x ? b : a; } \
T dMax(T a, T b) { return b.x > a.x ? b : a; } \
T dPow(T x, T y) { return dExp(dMul(y, dLog(x))); }

DUAL_ARITHMETIC(vec2, y, vec2(1.0, 0.0))
DUAL_ARITHMETIC(vec4, yzw, vec4(1.0, 0.0, 0.0, 0.0))
#undef DUAL_ARITHMETIC

// ---- intervals with an interval derivative (the root isolation's bounds) -------------------

vec4 idAdd(vec4 a, vec4 b) { return vec4(iAdd(a.xy, b.xy), iAdd(a.zw, b.zw)); }
vec4 idSub(vec4 a, vec4 b) { return vec4(iSub(a.xy, b.xy), iSub(a.zw, b.zw)); }
vec4 idNeg(vec4 a) { return vec4(iNeg(a.xy), iNeg(a.zw)); }
vec4 idMul(vec4 a, vec4 b) { return vec4(iMul(a.xy, b.xy), iAdd(iMul(a.zw, b.xy), iMul(a.xy, b.zw))); }
vec4 idDiv(vec4 a, vec4 b) {  // (a / b)' = (a' - (a / b) b') / b
    const vec2 r = iDiv(a.xy, b.xy);
    return vec4(r, iDiv(iSub(a.zw, iMul(r, b.zw)), b.xy));
}
vec4 idChain(vec2 value, vec2 outer, vec4 u) { return vec4(value, iMul(outer, u.zw)); }
vec4 idSquare(vec4 a) { return idChain(iSquare(a.xy), iMul(vec2(2.0), a.xy), a); }
vec4 idPowNatural(vec4 a, int n) { return idChain(iPowNatural(a.xy, n), iMul(vec2(float(n)), iPowInt(a.xy, n - 1)), a); }
vec4 idPowInt(vec4 a, int n) {
    if (n == 0) return vec4(1.0, 1.0, 0.0, 0.0);
    return n > 0 ? idPowNatural(a, n) : idDiv(vec4(1.0, 1.0, 0.0, 0.0), idPowNatural(a, -n));
}
vec4 idExp(vec4 a) { const vec2 e = iExp(a.xy); return idChain(e, e, a); }
vec4 idLog(vec4 a) { return idChain(iLog(a.xy), iDiv(vec2(1.0), a.xy), a); }
vec4 idSqrt(vec4 a) { const vec2 s = iSqrt(a.xy); return idChain(s, iDiv(vec2(0.5), s), a); }
vec4 idSin(vec4 a) { return idChain(iSin(a.xy), iCos(a.xy), a); }
vec4 idCos(vec4 a) { return idChain(iCos(a.xy), iNeg(iSin(a.xy)), a); }
vec4 idTan(vec4 a) { const vec2 t = iTan(a.xy); return idChain(t, iAdd(vec2(1.0), iSquare(t)), a); }
// abs, min and max: over a kink the derivative bounds cover both sides.
vec4 idAbs(vec4 a) {
    if (a.x >= 0.0) return a;
    if (a.y <= 0.0) return idNeg(a);
    return vec4(iAbs(a.xy), hull(a.zw, iNeg(a.zw)));
}
vec4 idMin(vec4 a, vec4 b) {
    if (a.y <= b.x) return a;
    if (b.y <= a.x) return b;
    return vec4(iMin(a.xy, b.xy), hull(a.zw, b.zw));
}
vec4 idMax(vec4 a, vec4 b) {
    if (a.x >= b.y) return a;
    if (b.x >= a.y) return b;
    return vec4(iMax(a.xy, b.xy), hull(a.zw, b.zw));
}
vec4 idPow(vec4 x, vec4 y) { return idExp(idMul(y, idLog(x))); }

// What the root isolation (src/gpu/shaders/root_isolation.glsl) asks of a function over a piece.
struct RangeSample {
    vec2  f;   // bounds of f over [a, b]
    vec2  df;  // bounds of df/dt over [a, b]
    float fa;  // f(a)
    float fb;  // f(b)
    float error;  // how far fa and fb may lie from f(a) and f(b) by float rounding (0: not bounded)
};
