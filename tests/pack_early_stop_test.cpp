// The pack test's early stop (geometry/watertight_triangle.h): when no lane's edge functions
// agree in sign, detail::packEdges returns no hit before the distance test. It must answer as the
// whole test does, bit for bit: the reference below is the test without the stop (main's code
// at 340cdee, the same intrinsics in the same order). Compiled with -ffp-contract=off, as the
// header requires (tests/CMakeLists.txt), so that neither side fuses its products.
#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "geometry/watertight_triangle.h"

namespace raycast {
namespace {

// The whole watertight test of one pack, without the early stop.
detail::PackEdges wholeTest(const TrianglePack& p, const WatertightRay& r, float tMin, float tMax) {
    const detail::PackRelative d = detail::packRelative(p, r);
    const __m256 sx = _mm256_set1_ps(r.sx), sy = _mm256_set1_ps(r.sy), sz = _mm256_set1_ps(r.sz);
    __m256 x[3], y[3], z[3];
    for (int k = 0; k < 3; ++k) {
        x[k] = _mm256_sub_ps(d.x[k], _mm256_mul_ps(sx, d.z[k]));
        y[k] = _mm256_sub_ps(d.y[k], _mm256_mul_ps(sy, d.z[k]));
        z[k] = _mm256_mul_ps(sz, d.z[k]);
    }
    auto edge = [](__m256 ax, __m256 ay, __m256 bx, __m256 by) {
        return _mm256_sub_ps(_mm256_mul_ps(ax, by), _mm256_mul_ps(ay, bx));
    };
    detail::PackEdges e;
    e.u = edge(x[2], y[2], x[1], y[1]);
    e.v = edge(x[0], y[0], x[2], y[2]);
    e.w = edge(x[1], y[1], x[0], y[0]);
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
    const __m256 negative = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e.u, zero, _CMP_LT_OQ), _mm256_cmp_ps(e.v, zero, _CMP_LT_OQ)),
                                         _mm256_cmp_ps(e.w, zero, _CMP_LT_OQ));
    const __m256 positive = _mm256_or_ps(_mm256_or_ps(_mm256_cmp_ps(e.u, zero, _CMP_GT_OQ), _mm256_cmp_ps(e.v, zero, _CMP_GT_OQ)),
                                         _mm256_cmp_ps(e.w, zero, _CMP_GT_OQ));
    const __m256 det = _mm256_add_ps(_mm256_add_ps(e.u, e.v), e.w);
    const __m256 t = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(e.u, z[0]), _mm256_mul_ps(e.v, z[1])), _mm256_mul_ps(e.w, z[2]));
    const __m256 signMask = _mm256_set1_ps(-0.0f);
    const __m256 detSign = _mm256_and_ps(det, signMask);
    e.det = _mm256_andnot_ps(signMask, det);
    e.t = _mm256_xor_ps(t, detSign);
    const __m256 inRange = _mm256_and_ps(_mm256_cmp_ps(e.t, _mm256_mul_ps(_mm256_set1_ps(tMin), e.det), _CMP_GT_OQ),
                                         _mm256_cmp_ps(e.t, _mm256_mul_ps(_mm256_set1_ps(tMax), e.det), _CMP_LT_OQ));
    const __m256 valid = _mm256_and_ps(_mm256_andnot_ps(_mm256_and_ps(negative, positive), inRange),
                                       _mm256_cmp_ps(e.det, zero, _CMP_NEQ_OQ));
    e.mask = _mm256_movemask_ps(valid);
    return e;
}

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x); }

// Packs of eight triangles around a point the rays aim at, some of them through a vertex or an
// edge of one triangle (edge functions of exactly 0: the double fallback) and some far off (no
// lane agrees: the stop), from origins on all sides: the mask, and where it is set the edge
// functions, |det| and t of every lane, are the whole test's bits.
TEST(PackEarlyStop, AnswersAsTheWholeTest) {
    std::mt19937 rng(14);
    std::uniform_real_distribution<float> u(-1, 1);
    int stopped = 0, hit = 0, fallback = 0;
    for (int round = 0; round < 40000; ++round) {
        TrianglePack pack;
        const float cx = u(rng), cy = u(rng), cz = u(rng);
        const float size = round % 4 == 0 ? 2.0f : 0.2f;
        for (int lane = 0; lane < TrianglePack::lanes; ++lane) {
            pack.id[lane] = static_cast<std::uint32_t>(lane);
            for (int k = 0; k < 3; ++k) {
                pack.v[k][0][lane] = cx + size * u(rng);
                pack.v[k][1][lane] = cy + size * u(rng);
                pack.v[k][2][lane] = cz + size * u(rng);
            }
        }
        const float origin[3] = {4 * u(rng), 4 * u(rng), 4 * u(rng)};
        float target[3];
        const int lane = static_cast<int>(rng() % 8);
        switch (round % 3) {
        case 0:  // a vertex of one lane's triangle
            for (int a = 0; a < 3; ++a) target[a] = pack.v[rng() % 3][a][lane];
            break;
        case 1:  // the middle of one of its edges
            for (int a = 0; a < 3; ++a) target[a] = 0.5f * (pack.v[0][a][lane] + pack.v[1][a][lane]);
            break;
        default:  // anywhere near or beside the pack
            target[0] = cx + 3 * u(rng);
            target[1] = cy + 3 * u(rng);
            target[2] = cz + 3 * u(rng);
        }
        const float dir[3] = {target[0] - origin[0], target[1] - origin[1], target[2] - origin[2]};
        const WatertightRay ray(origin, dir);
        const float tMax = round % 5 == 0 ? 0.5f : INFINITY;
        const detail::PackEdges got = detail::packEdges(pack, ray, 0.0f, tMax), want = wholeTest(pack, ray, 0.0f, tMax);
        ASSERT_EQ(got.mask, want.mask) << "round " << round;
        // The pack test's users read only the mask when it is clear (closestLane, occludesPack).
        if (!got.mask) {
            alignas(32) float w[3][8];
            _mm256_store_ps(w[0], want.u);
            _mm256_store_ps(w[1], want.v);
            _mm256_store_ps(w[2], want.w);
            bool agree = false;  // whether some lane's signs agree: then the whole distance test ran
            for (int i = 0; i < 8; ++i)
                agree |= !((w[0][i] < 0 || w[1][i] < 0 || w[2][i] < 0) && (w[0][i] > 0 || w[1][i] > 0 || w[2][i] > 0));
            stopped += !agree;
            continue;
        }
        ++hit;
        alignas(32) float g[5][8], w[5][8];
        const __m256 gv[5] = {got.u, got.v, got.w, got.det, got.t}, wv[5] = {want.u, want.v, want.w, want.det, want.t};
        for (int f = 0; f < 5; ++f) {
            _mm256_store_ps(g[f], gv[f]);
            _mm256_store_ps(w[f], wv[f]);
        }
        for (int f = 0; f < 5; ++f)
            for (int i = 0; i < 8; ++i) {
                if (f < 3 && (g[f][i] == 0.0f)) ++fallback;
                ASSERT_EQ(bits(g[f][i]), bits(w[f][i])) << "round " << round << " field " << f << " lane " << i;
            }
    }
    // Each path is taken often enough to mean something.
    EXPECT_GT(stopped, 5000);
    EXPECT_GT(hit, 5000);
    EXPECT_GT(fallback, 100);
}

}  // namespace
}  // namespace raycast
