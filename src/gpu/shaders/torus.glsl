// Ray-torus intersection (src/geometry/torus.cpp) in float: the quartic in u, the distance along
// the unit direction from the point of the ray's line nearest the centre,
//   F(u) = u^4 + c2 u^2 + c1 u + c0,
// whose real roots in the bounding sphere's chord are bracketed between its critical points, and
// those between the roots of F'' = 12 u^2 + 2 c2 (critical-point bracketing, Yuksel 2022, as
// geometry/polynomial.h), then refined by the CPU's safeguarded Newton / Illinois iteration
// (root_isolation.glsl's refinement). A grazing ray's two close roots have a critical point
// between them whose sign decides the hit, so none is skipped and none is made up. Record:
// [centre, R] [axis, r].

bool intersectTorus(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 centreR = record(object, 0u), axisR = record(object, 1u);
    const float speed = length(ray.dir);
    if (!(speed > 0.0)) return false;
    const vec3 d = ray.dir / speed;
    const vec3 f = ray.origin - centreR.xyz;
    const float fd = dot(f, d);
    const float tNearest = -fd / speed;
    const vec3 p = f - fd * d;
    const float R = centreR.w, r = axisR.w, outer = R + r;
    const float p2 = dot(p, p);
    if (p2 > outer * outer) return false;
    const float pa = dot(p, axisR.xyz), da = dot(d, axisR.xyz);
    const float R2 = R * R, I = p2 + R2 - r * r;
    torusQuartic = vec3(2.0 * I - 4.0 * R2 * (1.0 - da * da), 8.0 * R2 * pa * da, I * I - 4.0 * R2 * (p2 - pa * pa));
    // Half the bounding sphere's chord, padded past float rounding.
    const float halfChord = sqrt(outer * outer - p2) * (1.0 + 8.0 * ULP) + 8.0 * ULP * outer;
    // The ends of F's monotone pieces: -halfChord, F's critical points inside, halfChord. F' is monotone
    // between the roots +-sqrt(-c2 / 6) of F''; its sign changes there are its roots.
    float ends[5];
    int count = 1;
    ends[0] = -halfChord;
    const float inflection = torusQuartic.x < 0.0 ? sqrt(-torusQuartic.x / 6.0) : 0.0;
    const float tolerance = 4.0 * ULP * halfChord;
    torusSlope = true;
    float a = -halfChord;
    vec2 fa = torusAt(a);
    for (int k = 0; k < 3; ++k) {
        const float b = k == 0 ? -inflection : (k == 1 ? inflection : halfChord);
        if (!(b > a) || b > halfChord) continue;
        const vec2 fb = torusAt(b);
        if (fa.x == 0.0) {
            if (a > ends[count - 1]) ends[count++] = a;
        } else if (fb.x != 0.0 && (fa.x < 0.0) != (fb.x < 0.0)) {
            const float c = torusRefineRoot(a, b, fa.x, fb.x, tolerance);
            if (c > ends[count - 1] && c < halfChord) ends[count++] = c;
        }
        a = b;
        fa = fb;
    }
    ends[count++] = halfChord;
    // F's roots, nearest first: one per monotone piece whose end values differ in sign.
    torusSlope = false;
    float fLo = torusAt(ends[0]).x;
    for (int k = 0; k + 1 < count; ++k) {
        const float lo = ends[k], hi = ends[k + 1];
        const float fHi = torusAt(hi).x;
        float u = INF;
        if (fLo == 0.0) u = lo;
        else if (fHi == 0.0) u = hi;
        else if ((fLo < 0.0) != (fHi < 0.0)) u = torusRefineRoot(lo, hi, fLo, fHi, tolerance);
        fLo = fHi;
        const float t = tNearest + u / speed;
        if (t > tMin && t < tMax) {
            hit.t = t;
            hit.part = 0u;
            return true;
        }
    }
    return false;
}

// The direction from the nearest point of the core circle (the normalised gradient on the
// surface, accurate where the gradient's terms nearly cancel).
vec3 normalTorus(uint object, vec3 p) {
    const vec4 centreR = record(object, 0u), axisR = record(object, 1u);
    const vec3 q = p - centreR.xyz;
    const vec3 radial = q - dot(q, axisR.xyz) * axisR.xyz;
    const float rho = length(radial);
    if (rho == 0.0) return q;
    return q - (centreR.w / rho) * radial;
}
