// The analytic surfaces, in float, following their CPU versions in src/geometry/: each kind's
// intersect sets hit.t and hit.part for the nearest root with tMin < t < tMax, its normal gives
// the unit normal at a hit point (not yet turned to the ray). Records in shapeData
// (src/gpu/scene_buffers.cpp): plane [n, d]; sphere [c, r]; cylinder [start, r] [end, capped];
// triangle [v0] [v1] [v2]; quadric [A B C D] [E F G H] [I J clipped] [box lo] [box hi]; box
// [lo] [hi]; cone [start, start radius] [unit axis, height] [slope, end radius, capped]; disc
// [centre, radius] [unit normal, inner radius]. A transformed object's ray is in its own
// coordinates, its direction not unit length: no kind assumes one.

// Roots of a t^2 + b t + c = 0 with the stable q = -(b + sign(b) sqrt(disc)) / 2 (Numerical
// Recipes 5.6; Ray Tracing Gems ch. 7), t0 <= t1; the caller supplies the discriminant.
bool solveQuadratic(float a, float b, float c, float disc, out float t0, out float t1) {
    t0 = t1 = 0.0;
    if (!(disc >= 0.0)) return false;
    const float q = -0.5 * (b + (b < 0.0 ? -sqrt(disc) : sqrt(disc)));
    if (q == 0.0) return true;
    t0 = c / q;
    t1 = q / a;
    if (t0 > t1) {
        const float s = t0;
        t0 = t1;
        t1 = s;
    }
    return true;
}

// b^2 - 4ac with Kahan's fma difference of products (pbrt-v4 DifferenceOfProducts).
float discriminant(float a, float b, float c) {
    precise float ac4 = 4.0 * a * c;
    precise float error = fma(-4.0 * a, c, ac4);
    return fma(b, b, -ac4) + error;
}

// Ray f + t v against the sphere |x| = r about the origin, with the discriminant
// 4a (r - l)(r + l), l the distance of the centre from the line (Ray Tracing Gems ch. 7, eq. 7.5).
bool solveSphereQuadratic(vec3 f, vec3 v, float r, out float t0, out float t1) {
    t0 = t1 = 0.0;
    const float a = dot(v, v);
    if (a == 0.0) return false;
    const float b = 2.0 * dot(f, v);
    const float c = dot(f, f) - r * r;
    const vec3 perpendicular = f - (0.5 * b / a) * v;
    const float l2 = dot(perpendicular, perpendicular);
    if (l2 > r * r) return false;
    const float l = sqrt(l2);
    return solveQuadratic(a, b, c, 4.0 * a * (r - l) * (r + l), t0, t1);
}

// Narrows [tNear, tFar] to the ray's stretch inside the box (Kay and Kajiya 1986); a ray parallel
// to a slab is inside it everywhere or nowhere.
bool clipToBox(vec3 lo, vec3 hi, Ray ray, inout float tNear, inout float tFar) {
    for (int axis = 0; axis < 3; ++axis) {
        const float o = ray.origin[axis], v = ray.dir[axis];
        if (v == 0.0) {
            if (o < lo[axis] || o > hi[axis]) return false;
            continue;
        }
        float t0 = (lo[axis] - o) / v, t1 = (hi[axis] - o) / v;
        if (t0 > t1) {
            const float s = t0;
            t0 = t1;
            t1 = s;
        }
        tNear = max(tNear, t0);
        tFar = min(tFar, t1);
    }
    return tNear <= tFar;
}

#if HAS_PLANE
bool intersectPlane(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 plane = record(object, 0u);
    const float denominator = dot(plane.xyz, ray.dir);
    if (denominator == 0.0) return false;
    const float t = -(dot(plane.xyz, ray.origin) + plane.w) / denominator;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0u;
    return true;
}
vec3 normalPlane(uint object) { return record(object, 0u).xyz; }
#endif

#if HAS_SPHERE
bool intersectSphere(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 sphere = record(object, 0u);
    float t0, t1;
    if (!solveSphereQuadratic(ray.origin - sphere.xyz, ray.dir, sphere.w, t0, t1)) return false;
    const float t = t0 > tMin && t0 < tMax ? t0 : t1;
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0u;
    return true;
}
vec3 normalSphere(uint object, vec3 p) { return normalize(p - record(object, 0u).xyz); }
#endif

#if HAS_CYLINDER
const uint CYLINDER_SIDE = 0u, CYLINDER_START_CAP = 1u, CYLINDER_END_CAP = 2u;

// The side is the circle of radius r in the plane perpendicular to the axis, clipped to the slab
// between the caps; each cap is a disc (src/geometry/cylinder.cpp).
bool intersectCylinder(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 start = record(object, 0u), end = record(object, 1u);
    const vec3 axis = end.xyz - start.xyz;
    const float height = length(axis);
    const vec3 a = axis / height;
    const vec3 f = ray.origin - start.xyz;
    const float fAxial = dot(f, a), vAxial = dot(ray.dir, a);
    const vec3 fRadial = f - fAxial * a, vRadial = ray.dir - vAxial * a;
    const float r = start.w;
    bool found = false;
    float t0, t1;
    if (solveSphereQuadratic(fRadial, vRadial, r, t0, t1)) {
        for (int k = 0; k < 2; ++k) {
            const float root = k == 0 ? t0 : t1;
            const float h = fAxial + root * vAxial;
            if (root > tMin && root < tMax && h >= 0.0 && h <= height) {
                hit.t = tMax = root;
                hit.part = CYLINDER_SIDE;
                found = true;
                break;
            }
        }
    }
    if (end.w != 0.0 && vAxial != 0.0) {
        for (int k = 0; k < 2; ++k) {
            const float tCap = ((k == 0 ? 0.0 : height) - fAxial) / vAxial;
            const vec3 q = fRadial + tCap * vRadial;
            if (tCap > tMin && tCap < tMax && dot(q, q) <= r * r) {
                hit.t = tMax = tCap;
                hit.part = k == 0 ? CYLINDER_START_CAP : CYLINDER_END_CAP;
                found = true;
            }
        }
    }
    return found;
}
vec3 normalCylinder(uint object, vec3 p, uint part) {
    const vec3 start = record(object, 0u).xyz;
    const vec3 a = normalize(record(object, 1u).xyz - start);
    if (part == CYLINDER_START_CAP) return -a;
    if (part == CYLINDER_END_CAP) return a;
    const vec3 q = p - start;
    return normalize(q - dot(q, a) * a);
}
#endif

#if HAS_TRIANGLE
// Moller and Trumbore (JGT 1997), with the parallel test relative to the triangle's and the
// ray's scale (src/geometry/triangle.cpp).
bool intersectTriangle(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec3 v0 = record(object, 0u).xyz;
    const vec3 e1 = record(object, 1u).xyz - v0, e2 = record(object, 2u).xyz - v0;
    const vec3 h = cross(ray.dir, e2);
    const float det = dot(e1, h);
    const float scale = length(e1) * length(e2) * length(ray.dir);
    if (!(abs(det) > 8.0 * 1.1920929e-7 * scale)) return false;
    const float inverse = 1.0 / det;
    const vec3 s = ray.origin - v0;
    const float u = inverse * dot(s, h);
    if (u < 0.0 || u > 1.0) return false;
    const vec3 q = cross(s, e1);
    const float v = inverse * dot(ray.dir, q);
    if (v < 0.0 || u + v > 1.0) return false;
    const float t = inverse * dot(e2, q);
    if (!(t > tMin && t < tMax)) return false;
    hit.t = t;
    hit.part = 0u;
    return true;
}
vec3 normalTriangle(uint object) {
    const vec3 v0 = record(object, 0u).xyz;
    return normalize(cross(record(object, 1u).xyz - v0, record(object, 2u).xyz - v0));
}
#endif

#if HAS_QUADRIC
// M w for the symmetric matrix of Ax^2 + 2Bxy + 2Cxz + 2Dx + Ey^2 + 2Fyz + 2Gy + Hz^2 + 2Iz + J.
vec4 quadricApply(vec4 abcd, vec4 efgh, vec4 ij, vec3 p, float w) {
    return vec4(abcd.x * p.x + abcd.y * p.y + abcd.z * p.z + abcd.w * w,
                abcd.y * p.x + efgh.x * p.y + efgh.y * p.z + efgh.z * w,
                abcd.z * p.x + efgh.y * p.y + efgh.w * p.z + ij.x * w,
                abcd.w * p.x + efgh.z * p.y + ij.x * p.z + ij.y * w);
}

// Substituting o + t d (o = (o, 1), d = (d, 0)) into v^T M v = 0: a = d^T M d, b = 2 d^T M o,
// c = o^T M o; linear where a vanishes within its own rounding (src/geometry/quadric.cpp).
bool intersectQuadric(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 abcd = record(object, 0u), efgh = record(object, 1u), ij = record(object, 2u);
    float tNear = -INF, tFar = INF;
    if (ij.z != 0.0 && !clipToBox(record(object, 3u).xyz, record(object, 4u).xyz, ray, tNear, tFar)) return false;
    if (max(tMin, tNear) > min(tMax, tFar)) return false;
    const vec3 o = ray.origin, d = ray.dir;
    const vec4 md = quadricApply(abcd, efgh, ij, d, 0.0);
    const float a = dot(d, md.xyz);
    const float b = 2.0 * dot(vec4(o, 1.0), md);
    const float c = dot(vec4(o, 1.0), quadricApply(abcd, efgh, ij, o, 1.0));
    const vec3 ad = abs(d);
    const float aScale = abs(abcd.x) * ad.x * ad.x + abs(efgh.x) * ad.y * ad.y + abs(efgh.w) * ad.z * ad.z +
                         2.0 * (abs(abcd.y) * ad.x * ad.y + abs(abcd.z) * ad.x * ad.z + abs(efgh.y) * ad.y * ad.z);
    float t0, t1;
    if (abs(a) <= 16.0 * 1.1920929e-7 * aScale) {
        if (b == 0.0) return false;
        t0 = t1 = -c / b;
    } else if (!solveQuadratic(a, b, c, discriminant(a, b, c), t0, t1)) {
        return false;
    }
    for (int k = 0; k < 2; ++k) {
        const float t = k == 0 ? t0 : t1;
        if (t > tMin && t < tMax && t >= tNear && t <= tFar) {
            hit.t = t;
            hit.part = 0u;
            return true;
        }
    }
    return false;
}
// The normalised gradient, the xyz of M v; zero where it vanishes (a cone's apex), unlit.
vec3 normalQuadric(uint object, vec3 p) {
    const vec3 n = quadricApply(record(object, 0u), record(object, 1u), record(object, 2u), p, 1.0).xyz;
    const float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0);
}
#endif

#if HAS_BOX
// Slabs (src/geometry/box.cpp): inside between the largest entry and the smallest exit; the
// face is the axis whose slab gave it, 2 axis + (0 for the lo face, 1 for the hi face).
bool intersectBox(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec3 lo = record(object, 0u).xyz, hi = record(object, 1u).xyz;
    float tNear = -INF, tFar = INF;
    uint nearFace = 0u, farFace = 0u;
    for (int axis = 0; axis < 3; ++axis) {
        const float o = ray.origin[axis], v = ray.dir[axis];
        if (v == 0.0) {
            if (o < lo[axis] || o > hi[axis]) return false;
            continue;
        }
        const float tLo = (lo[axis] - o) / v, tHi = (hi[axis] - o) / v;
        const bool entersLow = v > 0.0;
        const float t0 = entersLow ? tLo : tHi, t1 = entersLow ? tHi : tLo;
        if (t0 > tNear) {
            tNear = t0;
            nearFace = 2u * uint(axis) + (entersLow ? 0u : 1u);
        }
        if (t1 < tFar) {
            tFar = t1;
            farFace = 2u * uint(axis) + (entersLow ? 1u : 0u);
        }
    }
    if (!(tNear <= tFar)) return false;
    if (tNear > tMin && tNear < tMax) {
        hit.t = tNear;
        hit.part = nearFace;
    } else if (tFar > tMin && tFar < tMax) {
        hit.t = tFar;
        hit.part = farFace;
    } else {
        return false;
    }
    return true;
}
vec3 normalBox(uint part) {
    vec3 n = vec3(0.0);
    n[part / 2u] = (part & 1u) != 0u ? 1.0 : -1.0;
    return n;
}
#endif

#if HAS_CONE
const uint CONE_SIDE = 0u, CONE_START_CAP = 1u, CONE_END_CAP = 2u;

// src/geometry/cone.cpp: with the ray split into axial (fa, va) and radial (fr, vr) parts, the
// side is rho^2 = (r0 + k h)^2, a quadratic in t, kept for 0 <= h <= H; a ray along a generator
// leaves its linear part. Caps of nonzero radius are discs; a radius of 0 is the apex, a point.
bool intersectCone(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 start = record(object, 0u), axisHeight = record(object, 1u), slopeEnd = record(object, 2u);
    const vec3 a = axisHeight.xyz;
    const float height = axisHeight.w, k = slopeEnd.x, r0 = start.w;
    const vec3 f = ray.origin - start.xyz;
    const float fa = dot(f, a), va = dot(ray.dir, a);
    const vec3 fr = f - fa * a, vr = ray.dir - va * a;
    const float rf = r0 + k * fa;
    const float vr2 = dot(vr, vr), kva2 = k * k * va * va;
    const float A = vr2 - kva2;
    const float B = 2.0 * (dot(fr, vr) - k * va * rf);
    const float C = dot(fr, fr) - rf * rf;
    bool found = false;
    float t0, t1;
    bool roots;
    if (abs(A) <= 16.0 * ULP * (vr2 + kva2)) {  // rounding: along a generator
        roots = B != 0.0;
        t0 = t1 = -C / B;
    } else {
        roots = solveQuadratic(A, B, C, discriminant(A, B, C), t0, t1);
    }
    for (int i = 0; i < 2 && roots; ++i) {
        const float t = i == 0 ? t0 : t1;
        const float h = fa + t * va;
        if (t > tMin && t < tMax && h >= 0.0 && h <= height) {
            hit.t = tMax = t;
            hit.part = CONE_SIDE;
            found = true;
            break;
        }
    }
    if (slopeEnd.z != 0.0 && va != 0.0) {
        for (int i = 0; i < 2; ++i) {
            const float radius = i == 0 ? r0 : slopeEnd.y;
            if (radius == 0.0) continue;
            const float tCap = ((i == 0 ? 0.0 : height) - fa) / va;
            const vec3 q = fr + tCap * vr;
            if (tCap > tMin && tCap < tMax && dot(q, q) <= radius * radius) {
                hit.t = tMax = tCap;
                hit.part = i == 0 ? CONE_START_CAP : CONE_END_CAP;
                found = true;
            }
        }
    }
    return found;
}
// The side's outward normal, the unit radial direction minus k times the axis; at the apex the
// axis's direction away from the cone.
vec3 normalCone(uint object, vec3 p, uint part) {
    const vec3 a = record(object, 1u).xyz;
    const float k = record(object, 2u).x;
    if (part == CONE_START_CAP) return -a;
    if (part == CONE_END_CAP) return a;
    const vec3 q = p - record(object, 0u).xyz;
    const vec3 radial = q - dot(q, a) * a;
    const float rho = length(radial);
    if (rho == 0.0) return k > 0.0 ? -a : a;
    return radial / rho - k * a;
}
#endif

#if HAS_DISC
// The crossing of the disc's plane, kept between the radii (src/geometry/disc.cpp).
bool intersectDisc(uint object, Ray ray, float tMin, float tMax, inout Hit hit) {
    const vec4 centre = record(object, 0u), normal = record(object, 1u);
    const float along = dot(normal.xyz, ray.dir);
    if (along == 0.0) return false;
    const float t = dot(normal.xyz, centre.xyz - ray.origin) / along;
    if (!(t > tMin && t < tMax)) return false;
    const vec3 q = ray.origin + t * ray.dir - centre.xyz;
    const float r2 = dot(q, q);
    if (r2 > centre.w * centre.w || r2 < normal.w * normal.w) return false;
    hit.t = t;
    hit.part = 0u;
    return true;
}
vec3 normalDisc(uint object) { return record(object, 1u).xyz; }
#endif
