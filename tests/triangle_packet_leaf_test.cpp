// The packet leaf test of the triangle BVH (accel/triangle_bvh_packet.cpp): the eight rays'
// watertight set-up in AVX2 (watertightRays) and the leaf's vertices relative to an origin
// shared by the packet's rays (detail::packRelative) must give each ray exactly the single-ray
// query's answer, bit for bit.
#include <gtest/gtest.h>

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include "accel/triangle_bvh.h"
#include "scene/load_mesh.h"

namespace raycast {
namespace {

// Every field of the packet's set-up equals the constructor's, on directions with ties between
// the components' magnitudes (which axis is dominant), zeros of both signs and both signs.
TEST(TrianglePacketLeaf, WatertightRaysAreTheConstructorsLaneByLane) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-2, 2);
    const float pick[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f};
    for (int bundle = 0; bundle < 20000; ++bundle) {
        float origin[8][3], dir[8][3];
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 3; ++k) {
                origin[i][k] = u(rng);
                // Half the components from a few values, so that magnitudes tie and zeros occur.
                dir[i][k] = rng() % 2 ? pick[rng() % 6] : u(rng);
            }
        const unsigned lanes = bundle % 3 == 0 ? (static_cast<unsigned>(rng()) & 0xffu) | 1u : 0xffu;
        WatertightRay packet[8];
        for (WatertightRay& r : packet) r.kx = -1;  // lanes outside `lanes` must stay as they are
        // By axis, as the packet traversal keeps them (wide_frustum::Packet::direction); the
        // lanes outside `lanes` hold directions too, which must not be written out.
        alignas(32) float d[3][8];
        for (int i = 0; i < 8; ++i)
            for (int k = 0; k < 3; ++k) d[k][i] = dir[i][k];
        watertightRays(origin, _mm256_load_ps(d[0]), _mm256_load_ps(d[1]), _mm256_load_ps(d[2]), lanes, packet);
        for (int i = 0; i < 8; ++i) {
            if (!(lanes >> i & 1)) {
                EXPECT_EQ(packet[i].kx, -1);
                continue;
            }
            const WatertightRay single(origin[i], dir[i]);
            ASSERT_EQ(packet[i].kx, single.kx) << bundle << ' ' << i;
            ASSERT_EQ(packet[i].ky, single.ky) << bundle << ' ' << i;
            ASSERT_EQ(packet[i].kz, single.kz) << bundle << ' ' << i;
            // Bit patterns: a zero direction makes infinities and NaNs, which must match too.
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].sx), std::bit_cast<std::uint32_t>(single.sx)) << bundle << ' ' << i;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].sy), std::bit_cast<std::uint32_t>(single.sy)) << bundle << ' ' << i;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].sz), std::bit_cast<std::uint32_t>(single.sz)) << bundle << ' ' << i;
            for (int k = 0; k < 3; ++k) EXPECT_EQ(packet[i].origin[k], single.origin[k]);
        }
    }
}

// 400 triangles that share no vertex or edge, scattered in [-1, 1]^3: a ray through one of
// their vertices meets no other triangle at that distance (on a closed mesh it would meet every
// triangle around the vertex there, and which one a traversal reports first is its order's).
MeshGeometry separateTriangles(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1, 1), small(-0.15f, 0.15f);
    MeshGeometry g;
    for (std::uint32_t t = 0; t < 400; ++t) {
        const float centre[3] = {u(rng), u(rng), u(rng)};
        for (int k = 0; k < 3; ++k) g.positions.push_back({centre[0] + small(rng), centre[1] + small(rng), centre[2] + small(rng)});
        for (std::uint32_t k = 0; k < 3; ++k) g.indices.push_back(3 * t + k);
    }
    return g;
}

// Packets from one eye: the shared-origin leaf test (the origin and the axes of the first ray
// for all) against each ray's single query. Some bundles aim at vertices exactly (edge
// functions of 0, the test's double fallback), some have one ray whose dominant axis differs
// from the others' or whose origin is one ulp off (the per-ray test then), some are partial.
TEST(TrianglePacketLeaf, SharedOriginPacketsAnswerAsSingleRays) {
    std::mt19937 rng(23);
    const MeshGeometry globe = loadMeshFile(std::string(RAYCAST_SOURCE_DIR) + "/scenes/meshes/globe.ply");
    const MeshGeometry scattered = separateTriangles(rng);
    const TriangleBvh globeBvh(globe), scatteredBvh(scattered);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, shared = 0, throughVertex = 0;
    for (int bundle = 0; bundle < 8000; ++bundle) {
        float origin[8][3], dir[8][3], far[8];
        const float eye[3] = {0.5f * u(rng), 0.5f * u(rng), -3 + u(rng)};
        const float aim[3] = {0.6f * u(rng), 0.6f * u(rng), 0};
        const int kind = bundle % 4;
        const MeshGeometry& mesh = kind == 1 ? scattered : globe;
        const TriangleBvh& bvh = kind == 1 ? scatteredBvh : globeBvh;
        for (int i = 0; i < 8; ++i) {
            const Float3& vertex = mesh.positions[rng() % mesh.positions.size()];
            for (int k = 0; k < 3; ++k) {
                origin[i][k] = eye[k];
                dir[i][k] = aim[k] - eye[k] + (k < 2 ? 0.05f * u(rng) : 0.0f);
            }
            if (kind == 1) {  // through a vertex
                const float d[3] = {vertex.x - eye[0], vertex.y - eye[1], vertex.z - eye[2]};
                std::copy_n(d, 3, dir[i]);
                // The vertex sheared as the test shears it lands on the ray's axis: two edge
                // functions of 0. Each product rounded on its own, as in the test (volatile: no
                // fused multiply-add here).
                const WatertightRay r(origin[i], dir[i]);
                volatile float px = r.sx * d[r.kz], py = r.sy * d[r.kz];
                throughVertex += d[r.kx] - px == 0 && d[r.ky] - py == 0;
            }
            far[i] = bundle % 5 == 0 ? 2.5f + u(rng) : INFINITY;
        }
        if (kind == 2) {  // one ray along x: another dominant axis (and octant, maybe)
            dir[3][0] = 4 * std::fabs(dir[3][2]);
        } else if (kind == 3) {  // one origin an ulp away
            origin[5][1] = std::nextafter(origin[5][1], INFINITY);
        }
        const unsigned active = bundle % 6 == 0 ? (static_cast<unsigned>(rng()) & 0xffu) | 2u : 0xffu;
        // Whether the packet's rays take the shared test: one origin and one set of axes.
        bool one = active == 0xffu;
        for (int i = 1; i < 8; ++i) {
            const WatertightRay a(origin[0], dir[0]), b(origin[i], dir[i]);
            one = one && a.kx == b.kx && a.ky == b.ky && a.kz == b.kz && std::memcmp(origin[0], origin[i], sizeof origin[0]) == 0;
        }
        shared += one;
        TriangleHit packet[8];
        const unsigned found = bvh.intersect8(origin, dir, active, 0.0f, far, packet);
        ASSERT_EQ(found & ~active, 0u);
        for (int i = 0; i < 8; ++i) {
            if (!(active >> i & 1)) continue;
            TriangleHit single;
            const bool any = bvh.intersect(origin[i], dir[i], 0.0f, far[i], single);
            ASSERT_EQ(bool(found >> i & 1), any) << bundle << ' ' << i;
            if (!any) continue;
            ++hits;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].t), std::bit_cast<std::uint32_t>(single.t)) << bundle << ' ' << i;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].u), std::bit_cast<std::uint32_t>(single.u)) << bundle << ' ' << i;
            EXPECT_EQ(std::bit_cast<std::uint32_t>(packet[i].v), std::bit_cast<std::uint32_t>(single.v)) << bundle << ' ' << i;
            EXPECT_EQ(packet[i].triangle, single.triangle) << bundle << ' ' << i;
            EXPECT_EQ(packet[i].slot, single.slot) << bundle << ' ' << i;
        }
    }
    EXPECT_GT(hits, 20000);
    EXPECT_GT(shared, 2500);
    EXPECT_GT(throughVertex, 4000);
}

}  // namespace
}  // namespace raycast
