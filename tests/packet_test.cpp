// Ray packets (accel/wide_packet_traverse.h and the queries built on it): each ray of a packet
// must get exactly the single-ray query's answer, so that pictures do not change by a bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "accel/scene_accel.h"
#include "accel/triangle_bvh.h"
#include "accel/wide_packet_traverse.h"
#include "packet_expect.h"
#include "render_scene.h"
#include "scene/load_mesh.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

TEST(Packets, TransposesTheBitMatrix) {
    std::mt19937_64 rng(3);
    for (int k = 0; k < 1000; ++k) {
        const std::uint64_t x = rng();
        const std::uint64_t t = wide_packet::transpose8x8(x);
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j < 8; ++j) ASSERT_EQ(x >> (8 * i + j) & 1, t >> (8 * j + i) & 1) << i << ' ' << j;
    }
}

// Spheres (some transformed), a box, a torus, a plane and a mesh instance twice: analytic
// leaves, transformed rays and a triangle BVH's packet queries met in one scene BVH.
const char* mixedScene = R"(
Camera { Position = 0, 3, -14; LookAt = 0, 1, 0; FieldOfView = 50; }
Light { Position = 5, 20, -10; Intensity = 1, 1, 1; }
Material { Id = 0; Diffuse = 0.8, 0.8, 0.8; }
Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 0; }
Sphere { Center = -3, 1, 0; Radius = 1; Material.Id = 0; }
Sphere { Center = 0, 1, 0; Radius = 1; Scale = 1, 2, 1; Rotate = 0, 0, 30; Material.Id = 0; }
Sphere { Center = 3, 1, 2; Radius = 1.3; Material.Id = 0; }
Box { Min = -1, 0, -1; Max = 1, 1, 1; Rotate = 0, 40, 0; Translate = 1.5, 0, -3; Material.Id = 0; }
Torus { Center = 0, 0, 0; MajorRadius = 1; MinorRadius = 0.3; Translate = -2, 0.3, -3; Material.Id = 0; }
Mesh { File = "meshes/die.obj"; Translate = 4, 1, -2; Material.Id = 0; }
Mesh { File = "meshes/die.obj"; Scale = 0.7; Rotate = 10, 20, 30; Translate = -4.5, 2.5, 1; Material.Id = 0; }
)";

// Bundles of eight rays from one eye through neighbouring points (coherent, as a tile's) and
// from scattered points in scattered directions (incoherent): each ray's packet answers equal
// its single-ray answers.
TEST(Packets, SceneQueriesAnswerAsSingleRays) {
    const Scene scene = loadSceneText(mixedScene, "mixed.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
    const SceneAccel accel(scene);
    ASSERT_TRUE(accel.packetQueries());
    TraversalScratch scratch;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    PacketTally tally;
    for (int bundle = 0; bundle < 3000; ++bundle) {
        SCOPED_TRACE(bundle);
        const bool coherent = bundle % 2 == 0;
        Ray rays[8];
        const Vec3 eye{u(rng) * 6, 3 + u(rng) * 2, -14};
        const Vec3 aim{u(rng) * 6, 1 + u(rng), 0};
        for (Ray& r : rays) {
            if (coherent) {
                r = {eye, normalize(aim + 0.05 * Vec3{u(rng), u(rng), u(rng)} - eye)};
            } else {
                r = {Vec3{u(rng), u(rng), u(rng)} * 6 + Vec3{0, 2, 0}, normalize(Vec3{u(rng), u(rng), u(rng)})};
            }
        }
        const unsigned active = bundle % 7 == 0 ? 0x5a : 0xff;
        double tMax[8];
        for (int i = 0; i < 8; ++i) tMax[i] = 2 + 6 * (u(rng) + 1);
        expectBundleAnswersAsSingleRays(accel, rays, active, tMax, scratch, tally, [](const Hit (&)[8], unsigned) {},
                                        [](int, const Hit& packet, const Hit& single) {
                                            EXPECT_EQ(packet.surface.u, single.surface.u);
                                            EXPECT_EQ(packet.surface.v, single.surface.v);
                                        });
        if (testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(tally.hits, 10000);  // the test meets the objects, not only the background
    EXPECT_GT(tally.blocked, 3000);
}

// A lone mesh: the packet goes straight into the triangle BVH, from a tile's entry.
TEST(Packets, LoneMeshAnswersAsSingleRays) {
    const Scene scene = loadSceneText(R"(
Camera { Position = 0, 0, -5; LookAt = 0, 0, 0; }
Light { Position = 5, 20, -10; Intensity = 1, 1, 1; }
Material { Id = 0; Diffuse = 0.8, 0.8, 0.8; }
Mesh { File = "meshes/globe.ply"; Material.Id = 0; }
)", "lone.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
    const SceneAccel accel(scene);
    ASSERT_TRUE(accel.packetQueries());
    TraversalScratch scratch;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    PacketTally tally;
    for (int bundle = 0; bundle < 2000; ++bundle) {
        SCOPED_TRACE(bundle);
        const Vec3 eye{u(rng), u(rng), -5};
        const Vec3 aim{u(rng), u(rng), 0};
        Ray rays[8];
        for (Ray& r : rays) r = {eye, normalize(aim + 0.03 * Vec3{u(rng), u(rng), 0} - eye)};
        const double far[8] = {2, 3, 4, 5, 6, 7, 8, 9};
        expectBundleAnswersAsSingleRays(accel, rays, 0xff, far, scratch, tally, [](const Hit (&)[8], unsigned) {},
                                        [](int, const Hit&, const Hit&) {});
        if (testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(tally.hits, 2000);
}

// The triangle BVH's frustum packets (accel/wide_frustum_traverse.h) against its single-ray
// queries, ray by ray, to the bit (t, barycentrics, triangle, leaf slot): bundles from one eye,
// bundles whose origins are spread and whose rays converge on a point (as shadow rays towards a
// light), bundles that span several octants, rays with a zero direction component (which the
// frustum cannot hold), and partial packets.
TEST(Packets, TriangleBvhFrustumAnswersAsSingleRays) {
    const MeshGeometry mesh = loadMeshFile(std::string(RAYCAST_SOURCE_DIR) + "/scenes/meshes/globe.ply");
    const TriangleBvh bvh(mesh);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, blocked = 0;
    for (int bundle = 0; bundle < 6000; ++bundle) {
        float origin[8][3], dir[8][3], far[8];
        const int kind = bundle % 3;
        const float eye[3] = {u(rng), u(rng), -4 + u(rng)};
        const float aim[3] = {0.8f * u(rng), 0.8f * u(rng), 0};
        for (int i = 0; i < 8; ++i) {
            for (int k = 0; k < 3; ++k) {
                if (kind == 0) {  // coherent, from one eye
                    origin[i][k] = eye[k];
                    dir[i][k] = aim[k] - eye[k] + (k < 2 ? 0.04f * u(rng) : 0.0f);
                } else if (kind == 1) {  // spread origins converging on a point
                    origin[i][k] = 1.5f * u(rng);
                    dir[i][k] = 3 * aim[k] + (k == 1 ? 5.0f : 0.0f) - origin[i][k];
                } else {  // from near the centre in all directions: several octants
                    origin[i][k] = 0.1f * u(rng);
                    dir[i][k] = u(rng);
                }
            }
            if (bundle % 5 == 0 && i % 3 == 1) dir[i][i % 3] = 0;  // not finite as a reciprocal
            far[i] = kind == 1 ? 1.0f + 2 * (u(rng) + 1) : INFINITY;
        }
        const unsigned active = bundle % 4 == 0 ? static_cast<unsigned>(rng() & 0xff) : 0xffu;
        TriangleHit packet[8];
        const unsigned found = bvh.intersect8(origin, dir, active, 0.0f, far, packet);
        const unsigned shadowed = bvh.occluded8(origin, dir, active, 0.0f, far);
        ASSERT_EQ(found & ~active, 0u);
        ASSERT_EQ(shadowed & ~active, 0u);
        for (int i = 0; i < 8; ++i) {
            if (!(active >> i & 1)) continue;
            TriangleHit single;
            const bool any = bvh.intersect(origin[i], dir[i], 0.0f, far[i], single);
            ASSERT_EQ(bool(found >> i & 1), any) << bundle << ' ' << i;
            if (any) {
                ++hits;
                EXPECT_EQ(packet[i].t, single.t) << bundle << ' ' << i;
                EXPECT_EQ(packet[i].u, single.u);
                EXPECT_EQ(packet[i].v, single.v);
                EXPECT_EQ(packet[i].triangle, single.triangle);
                EXPECT_EQ(packet[i].slot, single.slot);
            }
            const bool occluded = bvh.occluded(origin[i], dir[i], 0.0f, far[i]);
            blocked += occluded;
            ASSERT_EQ(bool(shadowed >> i & 1), occluded) << bundle << ' ' << i;
        }
    }
    EXPECT_GT(hits, 15000);
    EXPECT_GT(blocked, 15000);
}

// Every shipped scene: the same film, to the bit, with and without packets, and with packets on
// one thread and two.
TEST(Packets, ShippedScenesRenderTheSameFilm) {
    int packetScenes = 0;
    for (const auto& file : std::filesystem::directory_iterator(std::string(RAYCAST_SOURCE_DIR) + "/scenes")) {
        if (file.path().extension() != ".scene") continue;
        const std::string name = file.path().filename().string();
        const bool big = name == "cluster-10000.scene";  // 10,000 atoms: single rays either way
        const Scene scene = shippedScene(name, big ? 32 : 160, big ? 18 : 90);
        packetScenes += SceneAccel(scene).packetQueries();
        const Image packets = renderScene(scene, 2, true), single = renderScene(scene, 2, false);
        ASSERT_EQ(packets.rgb.size(), single.rgb.size());
        EXPECT_TRUE(packets.rgb == single.rgb) << name;
        EXPECT_TRUE(renderScene(scene, 1, true).rgb == packets.rgb) << name;
    }
    EXPECT_GE(packetScenes, 8);
}

// A picture whose tiles hold a number of pixels that is not a multiple of eight (37 x 23: tiles
// of 16 x 7, 5 x 16 and 5 x 7 pixels), so that tiles end in packets of fewer than eight rays,
// whose unused lanes the packet path leaves unset (render/uninitialised_lanes.h): the same film
// as single rays, with a reflection, two lights and misses in the packets.
TEST(Packets, PartialPacketsRenderTheSameFilm) {
    for (const char* name : {"notes-style.scene", "gallery.scene", "primitives.scene"}) {
        const Scene scene = shippedScene(name, 37, 23);
        ASSERT_TRUE(SceneAccel(scene).packetQueries()) << name;
        const Image packets = renderScene(scene, 2, true), single = renderScene(scene, 1, false);
        ASSERT_EQ(packets.rgb.size(), single.rgb.size());
        EXPECT_TRUE(packets.rgb == single.rgb) << name;
        EXPECT_TRUE(renderScene(scene, 1, true).rgb == packets.rgb) << name;
    }
}

}  // namespace
}  // namespace raycast
