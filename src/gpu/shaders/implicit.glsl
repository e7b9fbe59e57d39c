// Ray-implicit intersection (src/geometry/implicit.cpp): f along the ray's stretch inside the
// box, searched by the root isolation with the generated interval bounds. Record in shapeData:
// [box lo, which (bits)] [box hi, box diagonal].

bool intersectImplicit(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 lo = record(object, 0u), hi = record(object, 1u);
    float t0 = tMin, t1 = tMax;
    if (!clipToBox(lo.xyz, hi.xyz, ray, t0, t1)) return false;
    implicitWhich = floatBitsToUint(lo.w);
    implicitRay = ray;
    // Widths in t relative to the box (so they mean one distance whatever |v| is), and no finer
    // than a few floats at the far end, where halving stops making progress.
    const float scale = hi.w / length(ray.dir);
    const float finest = 4.0 * ULP * max(abs(t0), abs(t1));
    float t;
    if (!implicitFirstRoot(t0, t1, max(IMPLICIT_MIN_WIDTH * scale, finest), max(IMPLICIT_TOLERANCE * scale, ULP * abs(t1)), t))
        return false;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0u;
    return true;
}

// normalize(grad f); zero where the gradient vanishes or is undefined (unlit, as on the CPU).
vec3 normalImplicit(uint object, vec3 p) {
    const vec3 g = implicitValueGradient(floatBitsToUint(record(object, 0u).w), p).yzw;
    const float len = length(g);
    return len > 0.0 && !isinf(len) && !isnan(len) ? g / len : vec3(0.0);
}

float spawnOffsetImplicit(uint object) { return 64.0 * IMPLICIT_MIN_WIDTH * record(object, 1u).w; }
