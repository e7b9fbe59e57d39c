// Ray packets in scenes with CSG objects (packet_queries::exactInOrder): where the packet asks
// the objects in each ray's single-ray order (a lone bounded object, a one-leaf tree), each lane
// must get the single-ray query's answer, and the shading of each lane's hit, made after the
// whole packet's queries (Shader::shadePacket), the surface the single ray's shading sees.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "accel/scene_accel.h"
#include "packet_expect.h"
#include "render_scene.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Scene sceneText(const std::string& objects) {
    return loadSceneText(R"(
Camera { Position = 0, 4.5, -9; LookAt = 0, 0.6, 0; FieldOfView = 40; }
Light  { Position = -6, 10, -8; Intensity = 0.85, 0.85, 0.85; }
Material { Id = 0; Diffuse = 0.85, 0.85, 0.8; Pattern = Checker; Diffuse2 = 0.25, 0.3, 0.35; Reflection = 0.15; }
Material { Id = 1; Diffuse = 0.9, 0.9, 0.85; Specular = 0.5; Shininess = 60; }
Material { Id = 2; Diffuse = 0.1, 0.1, 0.1; }
Plane { Normal = 0, 1, 0; Distance = 0.5; Translate = 0, 0.5, 0; Material.Id = 0; }
)" + objects,
                         "csg-packets.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
}

// A die-like CSG: a box minus spheres of another material, intersected with a sphere.
std::string die(double x, double z) {
    return "Intersection { Material.Id = 1; Difference { Box { Min = -1, -1, -1; Max = 1, 1, 1; }"
           " Sphere { Center = 0, 0, -1.05; Radius = 0.3; Material.Id = 2; }"
           " Sphere { Center = 0, 1.05, 0; Radius = 0.3; Material.Id = 2; } }"
           " Sphere { Center = 0, 0, 0; Radius = 1.45; } Rotate = 0, -25, 0; Translate = " +
           std::to_string(x) + ", 1, " + std::to_string(z) + "; }\n";
}

// Bundles of eight rays from the camera through neighbouring points (coherent, as a tile's) and
// from scattered points in scattered directions: each lane's hit, surface and shadow answer
// equal the single ray's, the surfaces taken after the whole packet's query as shadePacket
// takes them (the lanes' queries made in between).
void expectPacketsAnswerAsSingleRays(const Scene& scene, int bundles, int leastCsgHits) {
    const SceneAccel accel(scene);
    ASSERT_TRUE(accel.packetQueries());
    TraversalScratch scratch;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    PacketTally tally;
    int csgHits = 0;
    for (int bundle = 0; bundle < bundles; ++bundle) {
        SCOPED_TRACE(bundle);
        const bool coherent = bundle % 2 == 0;
        const Vec3 eye{0, 4.5, -9};
        const Vec3 aim{u(rng) * 4, 1 + u(rng), u(rng) * 2};
        Ray rays[8];
        for (Ray& r : rays) {
            r = coherent ? Ray{eye, normalize(aim + 0.04 * Vec3{u(rng), u(rng), u(rng)} - eye)}
                         : Ray{Vec3{u(rng) * 5, 1.5 + u(rng) * 2, u(rng) * 4 - 4}, normalize(Vec3{u(rng), u(rng), u(rng)})};
        }
        const unsigned active = bundle % 5 == 0 ? 0xb6 : 0xff;
        double tMax[8];
        for (double& t : tMax) t = 1 + 5 * (u(rng) + 1);
        SurfaceDetail packetSurface[8];
        expectBundleAnswersAsSingleRays(
            accel, rays, active, tMax, scratch, tally,
            [&](const Hit (&packet)[8], unsigned found) {
                for (unsigned a = found; a; a &= a - 1) {
                    const int i = __builtin_ctz(a);
                    packetSurface[i] = accel.surfaceAt(packet[i], rays[i].at(packet[i].surface.t), scratch);
                }
            },
            [&](int i, const Hit& packet, const Hit& single) {
                EXPECT_EQ(packet.surface.leaf, single.surface.leaf);
                const SurfaceDetail s = accel.surfaceAt(single, rays[i].at(single.surface.t), scratch);
                EXPECT_TRUE(sameBits(packetSurface[i].normal, s.normal)) << i;
                EXPECT_TRUE(sameBits(packetSurface[i].shadingNormal, s.shadingNormal)) << i;
                EXPECT_TRUE(sameBits(packetSurface[i].diffuse, s.diffuse)) << i;
                EXPECT_EQ(packetSurface[i].material, s.material) << i;
                EXPECT_EQ(packetSurface[i].offset, s.offset);
                csgHits += scene.objects[single.object].shape.kind == ShapeKind::Csg;
            });
        if (testing::Test::HasFatalFailure()) return;
    }
    EXPECT_GT(csgHits, leastCsgHits);  // the rays meet the CSGs, not only the floor
    EXPECT_GT(tally.blocked, bundles);
}

TEST(CsgPackets, ShippedSceneAnswersAsSingleRays) {
    expectPacketsAnswerAsSingleRays(shippedScene("csg.scene", 96, 54), 4000, 5000);
}

TEST(CsgPackets, LoneCsgAnswersAsSingleRays) {
    expectPacketsAnswerAsSingleRays(sceneText(die(0, 0)), 3000, 3000);
}

// The film to the bit with and without packets: the shipped CSG scene, at a size whose tiles end
// in partial packets, and a lone CSG on the floor.
TEST(CsgPackets, RenderTheSameFilm) {
    for (Scene scene : {shippedScene("csg.scene", 120, 67), sceneText(die(0.3, 0))}) {
        ASSERT_TRUE(SceneAccel(scene).packetQueries());
        const Image packets = renderScene(scene, 2, true), single = renderScene(scene, 2, false);
        ASSERT_EQ(packets.rgb.size(), single.rgb.size());
        EXPECT_TRUE(packets.rgb == single.rgb);
    }
}

// Where the packet would not ask the objects in each ray's order (more than one leaf of them:
// the BVH's packets), or a CSG's operand leaves state for the shading in the scratch (a blob's
// terms), the rays stay single.
TEST(CsgPackets, StaySingleOutOfOrderOrWithScratchOperands) {
    std::string five;
    for (int k = 0; k < 5; ++k) five += die(3.0 * k - 6, 0);
    EXPECT_FALSE(SceneAccel(sceneText(five)).packetQueries());
    EXPECT_TRUE(SceneAccel(sceneText(die(-3, 0) + die(0, 0) + die(3, 0) + die(0, 3))).packetQueries());
    const Scene blob = sceneText("Difference { Material.Id = 1; Blob { Threshold = 0.5; Atom { Center = 0, 1, 0; Sigma = 1; } }"
                                 " Sphere { Center = 0, 1, -1; Radius = 0.5; } }\n");
    EXPECT_FALSE(SceneAccel(blob).packetQueries());
}

}  // namespace
}  // namespace raycast
