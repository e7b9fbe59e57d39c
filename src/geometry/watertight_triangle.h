// Watertight ray/triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013), eight triangles at a time in AVX2, in float.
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

// Eight triangles as a structure of arrays: coordinate `axis` of vertex `k` of lane i is
// v[k][axis][i]. Lanes past the last triangle repeat it, so they can only hit what it hits.
// Eight, not four: one AVX2 pass tests eight in about the time SSE tests four, and leaves of
// up to eight triangles take one level of wide nodes off every path.
struct alignas(32) TrianglePack {
    static constexpr int lanes = 8;
    float v[3][3][lanes];
    std::uint32_t id[lanes];  // triangle index in the mesh
};
static_assert(sizeof(TrianglePack) == 320);

// The per-ray part of the test (the paper's section 3): the dominant axis kz of the direction,
// the two others kx, ky (swapped when dir[kz] < 0 to keep the winding), and the shear.
struct WatertightRay {
    float origin[3];
    int kx, ky, kz;
    float sx, sy, sz;

    WatertightRay() = default;  // unset, for arrays of a packet's rays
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

// WatertightRay of each ray of `lanes` (not empty) of a packet, ray i from origin[i] along the
// direction in lane i of d0, d1, d2 (by axis, as the packet traversal keeps them:
// wide_frustum::Packet::direction; lanes outside `lanes` may hold any values: they are computed
// and not written out), into out[i]: the constructor's choices and IEEE divisions for eight rays
// at once in AVX2, lane by lane the same bits (the packets set up 8 rays a leaf query, and the
// scalar constructor's three divisions and branches per ray were a tenth of a packet query).
inline void watertightRays(const float (*origin)[3], __m256 d0, __m256 d1, __m256 d2, unsigned lanes,
                           WatertightRay (&out)[8]) {
    const __m256 magnitude = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
    const __m256 a0 = _mm256_and_ps(d0, magnitude), a1 = _mm256_and_ps(d1, magnitude), a2 = _mm256_and_ps(d2, magnitude);
    // kz = 0; 1 where |d1| > |d0|; 2 where |d2| > |d[kz]|, as the constructor decides.
    const __m256 z1 = _mm256_cmp_ps(a1, a0, _CMP_GT_OQ);
    const __m256 z2 = _mm256_cmp_ps(a2, _mm256_blendv_ps(a0, a1, z1), _CMP_GT_OQ);
    const __m256 dz = _mm256_blendv_ps(_mm256_blendv_ps(d0, d1, z1), d2, z2);
    // (kz, kx, ky) is (0, 1, 2), (1, 2, 0) or (2, 0, 1); kx and ky swap where dir[kz] < 0.
    __m256 dx = _mm256_blendv_ps(_mm256_blendv_ps(d1, d2, z1), d0, z2);
    __m256 dy = _mm256_blendv_ps(_mm256_blendv_ps(d2, d0, z1), d1, z2);
    const __m256 negative = _mm256_cmp_ps(dz, _mm256_setzero_ps(), _CMP_LT_OQ);
    const __m256 swappedX = _mm256_blendv_ps(dx, dy, negative);
    dy = _mm256_blendv_ps(dy, dx, negative);
    dx = swappedX;
    alignas(32) float sx[8], sy[8], sz[8];
    _mm256_store_ps(sx, _mm256_div_ps(dx, dz));
    _mm256_store_ps(sy, _mm256_div_ps(dy, dz));
    _mm256_store_ps(sz, _mm256_div_ps(_mm256_set1_ps(1.0f), dz));
    const unsigned one = static_cast<unsigned>(_mm256_movemask_ps(z1)), two = static_cast<unsigned>(_mm256_movemask_ps(z2)),
                   flip = static_cast<unsigned>(_mm256_movemask_ps(negative));
    for (unsigned m = lanes; m; m &= m - 1) {
        const int i = __builtin_ctz(m);
        WatertightRay& r = out[i];
        r.kz = (two >> i & 1) ? 2 : (one >> i & 1) ? 1 : 0;
        r.kx = r.kz == 2 ? 0 : r.kz + 1;
        r.ky = r.kx == 2 ? 0 : r.kx + 1;
        if (flip >> i & 1) std::swap(r.kx, r.ky);
        r.sx = sx[i];
        r.sy = sy[i];
        r.sz = sz[i];
        for (int a = 0; a < 3; ++a) r.origin[a] = origin[i][a];
    }
}

// Nearest hit within one pack: lane, distance and barycentrics.
struct PackHit {
    int lane;
    float t;
    float u, v;  // weights of vertices 1 and 2 (vertex 0 gets 1 - u - v), as in Triangle
};

namespace detail {

// U, V, W, det and T for eight triangles, and the lanes whose hit lies within (tMin, tMax):
// the paper's algorithm with the distance test done on T and det before any division.
struct PackEdges {
    __m256 u, v, w, det, t;  // t is T with det's sign folded in, det is |det|
    int mask;
};

// The pack's vertices relative to the ray's origin along the ray's axes kx, ky, kz, the test's
// first step (9 of its ~75 operations): x[k], y[k], z[k] for vertex k. It depends on the origin
// and the axes alone, so rays that share both bit for bit (a packet of primary rays from a
// pinhole camera, most of whose directions share their dominant axis) share it:
// TriangleBvh::intersect8 computes it once per leaf for them (triangle_bvh_packet.cpp).
struct PackRelative {
    __m256 x[3], y[3], z[3];
};

[[gnu::always_inline]] inline PackRelative packRelative(const TrianglePack& p, const WatertightRay& r) {
    const __m256 ox = _mm256_set1_ps(r.origin[r.kx]), oy = _mm256_set1_ps(r.origin[r.ky]), oz = _mm256_set1_ps(r.origin[r.kz]);
    PackRelative d;
    for (int k = 0; k < 3; ++k) {
        d.x[k] = _mm256_sub_ps(_mm256_load_ps(p.v[k][r.kx]), ox);
        d.y[k] = _mm256_sub_ps(_mm256_load_ps(p.v[k][r.ky]), oy);
        d.z[k] = _mm256_sub_ps(_mm256_load_ps(p.v[k][r.kz]), oz);
    }
    return d;
}

// The rest of the test from the relative vertices, for a ray with the origin and axes they were
// computed for: the same operations in the same order as ever, so the same bits.
[[gnu::always_inline]] inline PackEdges packEdges(const PackRelative& d, const WatertightRay& r, float tMin, float tMax) {
    const __m256 sx = _mm256_set1_ps(r.sx), sy = _mm256_set1_ps(r.sy), sz = _mm256_set1_ps(r.sz);
    // Vertex k relative to the origin, sheared: (x - sx z, y - sy z, sz z).
    __m256 x[3], y[3], z[3];
    for (int k = 0; k < 3; ++k) {
        x[k] = _mm256_sub_ps(d.x[k], _mm256_mul_ps(sx, d.z[k]));
        y[k] = _mm256_sub_ps(d.y[k], _mm256_mul_ps(sy, d.z[k]));
        z[k] = _mm256_mul_ps(sz, d.z[k]);
    }
    auto edge = [](__m256 ax, __m256 ay, __m256 bx, __m256 by) {
        return _mm256_sub_ps(_mm256_mul_ps(ax, by), _mm256_mul_ps(ay, bx));
    };
    PackEdges e;
    e.u = edge(x[2], y[2], x[1], y[1]);  // C x B: the edge opposite A
    e.v = edge(x[0], y[0], x[2], y[2]);  // A x C
    e.w = edge(x[1], y[1], x[0], y[0]);  // B x A
    const __m256 zero = _mm256_setzero_ps();
    const __m256 anyZero = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e.u, zero, _CMP_EQ_OQ), _mm256_cmp_ps(e.v, zero, _CMP_EQ_OQ)),
                                        _mm256_cmp_ps(e.w, zero, _CMP_EQ_OQ));
    if (_mm256_movemask_ps(anyZero)) {
        auto half = [](__m256 a, int upper) { return _mm256_cvtps_pd(upper ? _mm256_extractf128_ps(a, 1) : _mm256_castps256_ps128(a)); };
        auto edgeDouble = [&](__m256 ax, __m256 ay, __m256 bx, __m256 by) {
            __m128 out[2];
            for (int h = 0; h < 2; ++h) {
                const __m256d p0 = _mm256_mul_pd(half(ax, h), half(by, h));
                const __m256d p1 = _mm256_mul_pd(half(ay, h), half(bx, h));
                out[h] = _mm256_cvtpd_ps(_mm256_sub_pd(p0, p1));
            }
            return _mm256_set_m128(out[1], out[0]);
        };
        e.u = edgeDouble(x[2], y[2], x[1], y[1]);
        e.v = edgeDouble(x[0], y[0], x[2], y[2]);
        e.w = edgeDouble(x[1], y[1], x[0], y[0]);
    }
    // A hit needs U, V, W of one sign (zeros allowed: a ray through an edge hits both sides).
    const __m256 negative = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e.u, zero, _CMP_LT_OQ), _mm256_cmp_ps(e.v, zero, _CMP_LT_OQ)),
                                         _mm256_cmp_ps(e.w, zero, _CMP_LT_OQ));
    const __m256 positive = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e.u, zero, _CMP_GT_OQ), _mm256_cmp_ps(e.v, zero, _CMP_GT_OQ)),
                                         _mm256_cmp_ps(e.w, zero, _CMP_GT_OQ));
    // Most rays that reach a leaf miss all of its triangles (the leaf's box is larger than they
    // are; 60% of the tests on the bench's 70k mesh, docs/speed.md, "Mesh packets, seventh
    // round"): when no lane's edge functions agree in sign, the distance test below cannot pass.
    // det and t are then left unset; the test's users read only the mask when it is clear.
    const __m256 mixed = _mm256_and_ps(negative, positive);
    if (_mm256_movemask_ps(mixed) == 0xff) {
        e.mask = 0;
        return e;
    }
    const __m256 det = _mm256_add_ps(_mm256_add_ps(e.u, e.v), e.w);
    const __m256 t = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(e.u, z[0]), _mm256_mul_ps(e.v, z[1])), _mm256_mul_ps(e.w, z[2]));
    const __m256 signMask = _mm256_set1_ps(-0.0f);
    const __m256 detSign = _mm256_and_ps(det, signMask);
    e.det = _mm256_andnot_ps(signMask, det);
    e.t = _mm256_xor_ps(t, detSign);
    // tMin < T/det < tMax without dividing; det != 0 rejects degenerate and edge-on triangles.
    const __m256 inRange = _mm256_and_ps(_mm256_cmp_ps(e.t, _mm256_mul_ps(_mm256_set1_ps(tMin), e.det), _CMP_GT_OQ),
                                         _mm256_cmp_ps(e.t, _mm256_mul_ps(_mm256_set1_ps(tMax), e.det), _CMP_LT_OQ));
    const __m256 valid = _mm256_and_ps(_mm256_andnot_ps(mixed, inRange),
                                       _mm256_cmp_ps(e.det, zero, _CMP_NEQ_OQ));
    e.mask = _mm256_movemask_ps(valid);
    return e;
}

// The whole test for one ray (always inlined: out of line, its result goes through memory and
// the caller's vectors are spilled around the call).
[[gnu::always_inline]] inline PackEdges packEdges(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax) {
    return packEdges(packRelative(p, r), r, tMin, tMax);
}

// The nearest of the lanes `e` found hit: the lowest lane among those of the least t.
inline bool closestLane(const PackEdges& e, PackHit& hit) {
    if (!e.mask) return false;
    alignas(32) float t[8], u[8], v[8], w[8], det[8];
    _mm256_store_ps(t, e.t);
    _mm256_store_ps(u, e.u);
    _mm256_store_ps(v, e.v);
    _mm256_store_ps(w, e.w);
    _mm256_store_ps(det, e.det);
    hit.lane = -1;
    for (unsigned mask = static_cast<unsigned>(e.mask); mask; mask &= mask - 1) {
        const int lane = __builtin_ctz(mask);
        const float tl = t[lane] / det[lane];
        if (hit.lane >= 0 && !(tl < hit.t)) continue;
        // U, V, W carry det's sign, so the ratios are the non-negative barycentrics.
        const float inverse = 1.0f / (u[lane] + v[lane] + w[lane]);
        hit = {lane, tl, v[lane] * inverse, w[lane] * inverse};
    }
    return true;
}

}  // namespace detail

// Nearest hit with tMin < t < tMax among the pack's eight triangles.
inline bool intersectPack(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax, PackHit& hit) {
    return detail::closestLane(detail::packEdges(p, r, tMin, tMax), hit);
}

// Whether any of the pack's triangles is hit with tMin < t < tMax (shadow rays).
inline bool occludesPack(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax) {
    return detail::packEdges(p, r, tMin, tMax).mask != 0;
}

}  // namespace raycast
