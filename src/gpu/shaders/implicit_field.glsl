// f(o + t v) of an Implicit surface along a ray, for the root isolation: the generated functions
// (src/gpu/glsl_expression.cpp) evaluate the scene's expression tree as an interval with an
// interval derivative over a piece of the ray (Knoll et al. 2009, sec. 4), as a value with its
// derivative at a point, and as a value with its gradient. The ray and the surface are this
// invocation's globals while its root is sought.

uint implicitWhich;  // which Implicit (the generated functions' index)
Ray  implicitRay;

// x(t) = o + t v over t in [a, b], widened past the two roundings of o + t v.
vec2 implicitCoordinate(float o, float v, float a, float b) {
    const float lo = o + (v >= 0.0 ? a : b) * v, hi = o + (v >= 0.0 ? b : a) * v;
    const float e = (abs(o) + max(abs(a), abs(b)) * abs(v)) * (2.0 * ULP) + TINY;
    return vec2(lo - e, hi + e);
}

vec2 implicitAtT(float t) {
    return implicitAt(implicitWhich, implicitRay.origin + t * implicitRay.dir, implicitRay.dir);
}

RangeSample implicitRangeSample(float a, float b) {
    const vec2 x = implicitCoordinate(implicitRay.origin.x, implicitRay.dir.x, a, b);
    const vec2 y = implicitCoordinate(implicitRay.origin.y, implicitRay.dir.y, a, b);
    const vec2 z = implicitCoordinate(implicitRay.origin.z, implicitRay.dir.z, a, b);
    const vec4 r = implicitRange(implicitWhich, vec3(x.x, y.x, z.x), vec3(x.y, y.y, z.y), implicitRay.dir);
    return RangeSample(r.xy, r.zw, implicitAtT(a).x, implicitAtT(b).x, 0.0);
}

#define RI_RANGE implicitRangeSample
#define RI_AT implicitAtT
#define RI_FIRST_ROOT implicitFirstRoot
#define RI_REFINE implicitRefineRoot
