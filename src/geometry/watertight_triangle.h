// Watertight ray/triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013), four triangles at a time in SSE, in float.
//
// The ray is translated to the origin and sheared so that it runs along +z; the 2D edge functions
// U, V, W of the sheared vertices then decide the hit. Two triangles sharing an edge compute that
// edge's function from the same two rounded vertices, so one gets exactly the negation of the
// other: a ray through the edge hits at least one of them, and no ray slips through. When an edge
// function rounds to exactly 0 it is recomputed in double (the paper's fallback), so the sign
// of a tiny but non-zero value is not lost.
//
// The exact negation needs each product rounded on its own: a fused multiply-add would round
// Cx*By and Cy*Bx differently in the two triangles. The files that include this header are
// compiled with -ffp-contract=off (cmake/sources_mesh.cmake); GCC fuses even SSE intrinsics.
#pragma once

#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <utility>

namespace raycast {

// Four triangles as a structure of arrays: coordinate `axis` of vertex `k` of lane i is
// v[k][axis][i]. Lanes past the last triangle repeat it, so they can only hit what it hits.
struct alignas(16) TrianglePack {
    float v[3][3][4];
    std::uint32_t id[4];  // triangle index in the mesh
};
static_assert(sizeof(TrianglePack) == 160);

// The per-ray part of the test (the paper's section 3): the dominant axis kz of the direction,
// the two others kx, ky (swapped when dir[kz] < 0 to keep the winding), and the shear.
struct WatertightRay {
    float origin[3];
    int kx, ky, kz;
    float sx, sy, sz;

    WatertightRay(const float org[3], const float dir[3]) {
        kz = 0;
        if (std::fabs(dir[1]) > std::fabs(dir[kz])) kz = 1;
        if (std::fabs(dir[2]) > std::fabs(dir[kz])) kz = 2;
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        if (dir[kz] < 0) std::swap(kx, ky);
        sx = dir[kx] / dir[kz];
        sy = dir[ky] / dir[kz];
        sz = 1.0f / dir[kz];
        for (int a = 0; a < 3; ++a) origin[a] = org[a];
    }
};

// Nearest hit within one pack: lane, distance and barycentrics.
struct PackHit {
    int lane;
    float t;
    float u, v;  // weights of vertices 1 and 2 (vertex 0 gets 1 - u - v), as in Triangle
};

namespace detail {

// U, V, W, det and T for four triangles, and the lanes whose hit lies within (tMin, tMax):
// the paper's algorithm with the distance test done on T and det before any division.
struct PackEdges {
    __m128 u, v, w, det, t;  // t is T with det's sign folded in, det is |det|
    int mask;
};

inline PackEdges packEdges(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax) {
    const __m128 ox = _mm_set1_ps(r.origin[r.kx]), oy = _mm_set1_ps(r.origin[r.ky]), oz = _mm_set1_ps(r.origin[r.kz]);
    const __m128 sx = _mm_set1_ps(r.sx), sy = _mm_set1_ps(r.sy), sz = _mm_set1_ps(r.sz);
    // Vertex k relative to the origin, sheared: (x - sx z, y - sy z, sz z).
    __m128 x[3], y[3], z[3];
    for (int k = 0; k < 3; ++k) {
        const __m128 az = _mm_sub_ps(_mm_load_ps(p.v[k][r.kz]), oz);
        x[k] = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p.v[k][r.kx]), ox), _mm_mul_ps(sx, az));
        y[k] = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p.v[k][r.ky]), oy), _mm_mul_ps(sy, az));
        z[k] = _mm_mul_ps(sz, az);
    }
    auto edge = [](__m128 ax, __m128 ay, __m128 bx, __m128 by) {
        return _mm_sub_ps(_mm_mul_ps(ax, by), _mm_mul_ps(ay, bx));
    };
    PackEdges e;
    e.u = edge(x[2], y[2], x[1], y[1]);  // C x B: the edge opposite A
    e.v = edge(x[0], y[0], x[2], y[2]);  // A x C
    e.w = edge(x[1], y[1], x[0], y[0]);  // B x A
    const __m128 zero = _mm_setzero_ps();
    const __m128 anyZero = _mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(e.u, zero), _mm_cmpeq_ps(e.v, zero)), _mm_cmpeq_ps(e.w, zero));
    if (_mm_movemask_ps(anyZero)) {
        auto edgeDouble = [](__m128 ax, __m128 ay, __m128 bx, __m128 by) {
            const __m256d p0 = _mm256_mul_pd(_mm256_cvtps_pd(ax), _mm256_cvtps_pd(by));
            const __m256d p1 = _mm256_mul_pd(_mm256_cvtps_pd(ay), _mm256_cvtps_pd(bx));
            return _mm256_cvtpd_ps(_mm256_sub_pd(p0, p1));
        };
        e.u = edgeDouble(x[2], y[2], x[1], y[1]);
        e.v = edgeDouble(x[0], y[0], x[2], y[2]);
        e.w = edgeDouble(x[1], y[1], x[0], y[0]);
    }
    // A hit needs U, V, W of one sign (zeros allowed: a ray through an edge hits both sides).
    const __m128 negative = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(e.u, zero), _mm_cmplt_ps(e.v, zero)), _mm_cmplt_ps(e.w, zero));
    const __m128 positive = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(e.u, zero), _mm_cmpgt_ps(e.v, zero)), _mm_cmpgt_ps(e.w, zero));
    const __m128 det = _mm_add_ps(_mm_add_ps(e.u, e.v), e.w);
    const __m128 t = _mm_add_ps(_mm_add_ps(_mm_mul_ps(e.u, z[0]), _mm_mul_ps(e.v, z[1])), _mm_mul_ps(e.w, z[2]));
    const __m128 signMask = _mm_set1_ps(-0.0f);
    const __m128 detSign = _mm_and_ps(det, signMask);
    e.det = _mm_andnot_ps(signMask, det);
    e.t = _mm_xor_ps(t, detSign);
    // tMin < T/det < tMax without dividing; det != 0 rejects degenerate and edge-on triangles.
    const __m128 inRange = _mm_and_ps(_mm_cmpgt_ps(e.t, _mm_mul_ps(_mm_set1_ps(tMin), e.det)),
                                      _mm_cmplt_ps(e.t, _mm_mul_ps(_mm_set1_ps(tMax), e.det)));
    const __m128 valid = _mm_and_ps(_mm_andnot_ps(_mm_and_ps(negative, positive), inRange), _mm_cmpneq_ps(e.det, zero));
    e.mask = _mm_movemask_ps(valid);
    return e;
}

}  // namespace detail

// Nearest hit with tMin < t < tMax among the pack's four triangles.
inline bool intersectPack(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax, PackHit& hit) {
    const detail::PackEdges e = detail::packEdges(p, r, tMin, tMax);
    if (!e.mask) return false;
    alignas(16) float t[4], u[4], v[4], w[4], det[4];
    _mm_store_ps(t, e.t);
    _mm_store_ps(u, e.u);
    _mm_store_ps(v, e.v);
    _mm_store_ps(w, e.w);
    _mm_store_ps(det, e.det);
    hit.lane = -1;
    for (int lane = 0; lane < 4; ++lane) {
        if (!(e.mask >> lane & 1)) continue;
        const float tl = t[lane] / det[lane];
        if (hit.lane >= 0 && !(tl < hit.t)) continue;
        // U, V, W carry det's sign, so the ratios are the non-negative barycentrics.
        const float inverse = 1.0f / (u[lane] + v[lane] + w[lane]);
        hit = {lane, tl, v[lane] * inverse, w[lane] * inverse};
    }
    return true;
}

// Whether any of the pack's triangles is hit with tMin < t < tMax (shadow rays).
inline bool occludesPack(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax) {
    return detail::packEdges(p, r, tMin, tMax).mask != 0;
}

}  // namespace raycast
