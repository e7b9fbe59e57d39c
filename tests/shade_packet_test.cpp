// Shader::shadePacket against shade() lane by lane, to the bit (signs of zeros included) and in
// the count of rays: lanes whose material adds nothing beyond the lights (Shader::plainBeyond),
// a mirror's, and an unlit material with an ambient of -0s, whose shade() ends with beyond()'s
// addition of the zero refracted term (-0 + +0 = +0), at MaxDepth 0 (no addition) and above.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>
#include <utility>

#include "render/shading.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

bool sameBits(const Colour& a, const Colour& b) {
    return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
           std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
           std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

// The notes-style scene, its left sphere unlit with an ambient of -0s; with `twoMirrors` the right
// sphere a mirror too, so that reflected rays meet a mirror again, down to the last depth.
Scene sceneAtDepth(int maxDepth, bool twoMirrors) {
    return loadSceneText(
        "Image { MaxDepth = " + std::to_string(maxDepth) + "; Background = 0.05, 0.07, 0.15; }\n"
        "Light { Position = -20, 30, -20; Intensity = 0.6, 0.6, 0.6; }\n"
        "Light { Position = 15, 20, -25; Intensity = 0.5, 0.5, 0.5; }\n"
        "Material { Id = 0; Diffuse = 0.8, 0.8, 0.8; }\n"
        "Material { Id = 1; Diffuse = 0; Ambient = -0, -0, -0; }\n"
        "Material { Id = 2; Diffuse = 0.1, 0.7, 0.2; Specular = 0.5, 0.5, 0.5; Shininess = 20; " +
            std::string(twoMirrors ? "Reflection = 0.5; " : "") + "}\n"
        "Material { Id = 3; Diffuse = 0.2, 0.2, 0.3; Reflection = 0.6; }\n"
        "Plane  { Normal = 0, 1, 0; Distance = 0; Material.Id = 0; }\n"
        "Sphere { Center = -2.5, 1, 0; Radius = 1; Material.Id = 1; }\n"
        "Sphere { Center = 2.5, 1, 1; Radius = 1; Material.Id = 2; }\n"
        "Sphere { Center = 0, 1.5, 2; Radius = 1.5; Material.Id = 3; }\n",
        "shade-packet.scene");
}

TEST(ShadePacket, EachLaneIsShadeOfItsHitToTheBit) {
    for (const auto& [maxDepth, twoMirrors] : {std::pair{0, false}, std::pair{0, true}, std::pair{1, false},
                                              std::pair{1, true}, std::pair{5, false}, std::pair{5, true}}) {
        const Scene scene = sceneAtDepth(maxDepth, twoMirrors);
        const SceneAccel accel(scene);
        ASSERT_TRUE(accel.packetQueries());
        const Shader shader(accel);
        TraversalScratch scratch;
        int negativeZeros = 0, mirrors = 0;
        // Packets of eight rays from the camera's place over a 64 x 48 grid of directions.
        for (int row = 0; row < 48; ++row) {
            for (int column = 0; column < 64; column += 8) {
                Ray rays[8];
                for (int i = 0; i < 8; ++i)
                    rays[i] = {{0, 2, -10}, normalize(Vec3{(column + i - 32) / 80.0, (24 - row) / 80.0 - 0.04, 1})};
                Hit hits[8];
                const unsigned found = accel.intersect8(rays, 0xff, 0.0, INFINITY, hits, rootEntry, scratch);
                const SampleId samples[8] = {};
                Colour colours[8];
                std::uint64_t packetRays = 0;
                shader.shadePacket(rays, hits, found, packetRays, scratch, samples, colours);
                std::uint64_t singleRays = 0;
                for (unsigned a = found; a; a &= a - 1) {
                    const int i = __builtin_ctz(a);
                    const Colour single = shader.shade(rays[i], hits[i], 0, singleRays, scratch, samples[i]);
                    ASSERT_TRUE(sameBits(colours[i], single))
                        << "MaxDepth " << maxDepth << (twoMirrors ? ", two mirrors" : "") << ", row " << row
                        << ", column " << column + i << ": packet " << colours[i].x << " " << colours[i].y << " "
                        << colours[i].z << " (sign " << std::signbit(colours[i].x)
                        << "), shade() " << single.x << " " << single.y << " " << single.z << " (sign "
                        << std::signbit(single.x) << ")";
                    negativeZeros += std::signbit(single.x);
                    mirrors += scene.materials[scene.objects[hits[i].object].material].reflection > 0;
                }
                EXPECT_EQ(packetRays, singleRays) << "MaxDepth " << maxDepth << ", row " << row;
            }
        }
        // The cases meant are met: the -0 lanes at MaxDepth 0 only, the mirror's always.
        EXPECT_EQ(negativeZeros > 0, maxDepth == 0);
        EXPECT_GT(mirrors, 8);
    }
}

}  // namespace
}  // namespace raycast
