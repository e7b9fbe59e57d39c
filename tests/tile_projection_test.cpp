// Primary hits by projection (accel/tile_projection.h): every primary ray a tile's projection
// answers must get the BVH's nearest object and the same t, part and coordinates bit for bit,
// so that pictures do not change by a byte; on clouds of small and large spheres, planes, other
// analytic kinds, transformed objects, spheres across or behind the eye plane, and with several
// samples per pixel.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include <fmt/format.h>

#include "accel/tile_projection.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/sampler.h"
#include "render/tiles.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

struct Tally {
    bool enabled = false;
    int projectedTiles = 0, bvhTiles = 0;
    long hits = 0, misses = 0, undecided = 0;
};

// Each tile's primary rays as the renderer casts them (render/cpu_renderer.cpp), the projection's
// answers against SceneAccel::intersect's from the root. The tiles go the projection's way up to
// the depth complexity `most` (by default any: these scenes' objects cover many pixels each).
Tally compareTiles(const Scene& scene, std::size_t most = 1u << 30) {
    const SceneAccel accel(scene);
    const int width = scene.image.width, height = scene.image.height, spp = scene.image.samples;
    const Camera camera(scene.camera, width, height);
    const TileGrid grid(width, height);
    const TileProjection projection(accel, {camera.origin(), camera.look(), camera.horizontal(), camera.vertical(), width, height},
                                    {TileGrid::tileSize, 0, height}, camera.frustumThrough(0, 0, width, height),
                                    !camera.hasLens(), most);
    Tally tally;
    tally.enabled = projection.enabled();
    if (!tally.enabled) return tally;
    TileProjection::Buffers buffers;
    TraversalScratch scratch;
    for (int t = 0; t < grid.count(); ++t) {
        const Tile tile = grid.tile(t);
        std::vector<Ray> rays;
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x)
                for (int s = 0; s < spp; ++s) {
                    const PixelOffset at = samplePosition(static_cast<std::uint64_t>(y) * width + x, s, spp);
                    rays.push_back(camera.rayThrough(x + at.x, y + at.y));
                }
        std::vector<Hit> hits(rays.size());
        std::vector<TileProjection::Answer> answers(rays.size());
        if (!projection.nearestHits(tile.x0, tile.y0, tile.x1, tile.y1, rays, spp, hits, answers, buffers, scratch)) {
            ++tally.bvhTiles;
            continue;
        }
        ++tally.projectedTiles;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            if (answers[i] == TileProjection::Answer::undecided) {
                ++tally.undecided;
                continue;
            }
            Hit expected;
            const bool any = accel.intersect(rays[i], 0.0, INFINITY, expected);
            const std::string where = fmt::format("tile {} ray {}", t, i);
            EXPECT_EQ(answers[i] == TileProjection::Answer::found, any) << where;
            if (!any || answers[i] != TileProjection::Answer::found) {
                ++tally.misses;
                continue;
            }
            ++tally.hits;
            EXPECT_EQ(hits[i].object, expected.object) << where;
            EXPECT_EQ(hits[i].surface.t, expected.surface.t) << where;
            EXPECT_EQ(hits[i].surface.part, expected.surface.part) << where;
            EXPECT_EQ(hits[i].surface.u, expected.surface.u) << where;
            EXPECT_EQ(hits[i].surface.v, expected.surface.v) << where;
        }
    }
    return tally;
}

// The picture with the projection (the packet path) and without it (single rays): the same bytes.
void expectSamePicture(const Scene& scene, int threads = 2) {
    const SceneAccel accel(scene);
    RenderOptions packets, single;
    packets.threads = single.threads = threads;
    single.packets = false;
    const Image a = render(accel, packets), b = render(accel, single);
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    EXPECT_TRUE(a.rgb == b.rgb);
}

// A scene of `count` random spheres of radii in [radius / 5, radius] in a cube of half-side
// `spread` around the origin, seen from `eye`, after `extra` (more objects, lights).
std::string cloud(int count, double spread, double radius, const std::string& eye, int samples, unsigned seed,
                  const std::string& extra = "") {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-spread, spread), rad(0.2 * radius, radius);
    std::string text = fmt::format(
        "Image {{ Width = 96; Height = 64; Samples = {}; }}\n"
        "Camera {{ Position = {}; LookAt = 0, 0, 0; FieldOfView = 40; }}\n"
        "Light {{ Position = 30, 40, -50; Intensity = 1, 1, 1; }}\n"
        "Material {{ Id = 0; Diffuse = 0.9, 0.6, 0.3; }}\n{}",
        samples, eye, extra);
    for (int i = 0; i < count; ++i)
        text += fmt::format("Sphere {{ Center = {}, {}, {}; Radius = {}; Material.Id = 0; }}\n", pos(rng), pos(rng),
                            pos(rng), rad(rng));
    return text;
}

Scene sceneOf(const std::string& text) {
    return loadSceneText(text, "cloud.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
}

TEST(TileProjection, SmallSpheresGiveTheBvhHits) {
    const Scene scene = sceneOf(cloud(20000, 10, 0.05, "0, 0, -40", 1, 1));
    const Tally t = compareTiles(scene);
    EXPECT_GT(t.projectedTiles, 20);
    EXPECT_GT(t.hits, 300);
    expectSamePicture(scene);
}

TEST(TileProjection, LargeOverlappingSpheresAndAFloorGiveTheBvhHits) {
    const Scene scene = sceneOf(cloud(300, 6, 2.5, "0, 4, -30", 4, 2,
                                      "Plane { Normal = 0, 1, 0; Distance = -3; Material.Id = 0; }\n"));
    const Tally t = compareTiles(scene);
    EXPECT_GT(t.projectedTiles, 10);
    EXPECT_GT(t.hits, 5000);
    expectSamePicture(scene);
}

// The eye inside the cloud: spheres across the eye plane (tested by every sample) and behind it.
TEST(TileProjection, SpheresAcrossAndBehindTheEyeGiveTheBvhHits) {
    std::string extra;
    for (int i = 0; i < 5; ++i)  // centred on the eye plane z = 0.5, beside the eye
        extra += fmt::format("Sphere {{ Center = {}, -0.7, 0.5; Radius = 0.6; Material.Id = 0; }}\n", i - 2.0);
    const Scene scene = sceneOf(cloud(3000, 5, 0.2, "0.3, 0.2, 0.5", 2, 3, extra));
    const Tally t = compareTiles(scene);
    EXPECT_GT(t.projectedTiles, 10);
    EXPECT_GT(t.hits, 3000);
    expectSamePicture(scene);
}

// Cylinders, cones, discs, boxes, tori and triangles, some rotated and scaled, among spheres.
TEST(TileProjection, OtherAnalyticKindsAndTransformsGiveTheBvhHits) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-5, 5), angle(0, 90);
    std::string extra;
    for (int i = 0; i < 60; ++i) {
        const double x = pos(rng), y = pos(rng), z = pos(rng);
        const std::string place = fmt::format("Rotate = {}, {}, {}; Translate = {}, {}, {};", angle(rng), angle(rng),
                                              angle(rng), x, y, z);
        switch (i % 6) {
            case 0: extra += fmt::format("Cylinder {{ Start = 0, -0.5, 0; End = 0, 0.5, 0; Radius = 0.3; {} Material.Id = 0; }}\n", place); break;
            case 1: extra += fmt::format("Cone {{ Start = 0, -0.5, 0; End = 0, 0.5, 0; StartRadius = 0.4; EndRadius = 0.1; {} Material.Id = 0; }}\n", place); break;
            case 2: extra += fmt::format("Disc {{ Center = 0, 0, 0; Normal = 0, 1, 0; Radius = 0.5; {} Material.Id = 0; }}\n", place); break;
            case 3: extra += fmt::format("Box {{ Min = -0.4, -0.3, -0.2; Max = 0.4, 0.3, 0.2; {} Material.Id = 0; }}\n", place); break;
            case 4: extra += fmt::format("Torus {{ Center = 0, 0, 0; MajorRadius = 0.5; MinorRadius = 0.15; {} Material.Id = 0; }}\n", place); break;
            case 5: extra += fmt::format("Sphere {{ Center = 0, 0, 0; Radius = 0.4; Scale = 1, 2, 0.5; {} Material.Id = 0; }}\n", place); break;
        }
    }
    extra += "Triangle { V0 = -6, -6, 6; V1 = 6, -6, 6; V2 = 0, 6, 6; Material.Id = 0; }\n";
    const Scene scene = sceneOf(cloud(500, 5, 0.3, "1, 2, -25", 5, 4, extra));
    const Tally t = compareTiles(scene);
    EXPECT_GT(t.projectedTiles, 10);
    EXPECT_GT(t.hits, 5000);
    expectSamePicture(scene);
}

// Tiny spheres far from the origin, seen close up at 16 samples a pixel: each covers many
// samples, and the float centre of its leaf ball is off the exact one by a good part of its
// radius, so samples near its outline are found only through the projection's margin.
TEST(TileProjection, OutlinesFarFromTheOriginAreCovered) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> pos(-0.02, 0.02);
    std::string text =
        "Image { Width = 64; Height = 64; Samples = 16; }\n"
        "Camera { Position = 3000, 3000, 2999.9; LookAt = 3000, 3000, 3000; FieldOfView = 30; }\n"
        "Light { Position = 3000, 3010, 2990; Intensity = 1, 1, 1; }\n"
        "Material { Id = 0; Diffuse = 0.9, 0.6, 0.3; }\n";
    for (int i = 0; i < 40; ++i)
        text += fmt::format("Sphere {{ Center = {}, {}, {}; Radius = 0.0015; Material.Id = 0; }}\n", 3000 + pos(rng),
                            3000 + pos(rng), 3000 + 0.1 * pos(rng) + 0.002 * i);
    const Scene scene = sceneOf(text);
    const Tally t = compareTiles(scene);
    EXPECT_GT(t.projectedTiles, 4);
    EXPECT_GT(t.hits, 2000);
}

// A dense cluster of large spheres in a few tiles among small spheres: those tiles go the
// BVH's way, the others the projection's, with the default depth complexity.
TEST(TileProjection, DenseTilesGoTheBvhWay) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> near(-0.8, 0.8);
    std::string cluster;
    for (int i = 0; i < 200; ++i)
        cluster += fmt::format("Sphere {{ Center = {}, {}, {}; Radius = 0.3; Material.Id = 0; }}\n", near(rng), near(rng),
                               near(rng));
    const Scene scene = sceneOf(cloud(300, 3, 0.02, "0, 0, -8", 1, 12, cluster));
    const Tally t = compareTiles(scene, TileProjection::defaultMostPixelsPerPixel);
    EXPECT_TRUE(t.enabled);
    EXPECT_GE(t.bvhTiles, 1);
    EXPECT_GT(t.projectedTiles, 10);
    expectSamePicture(scene);
}

// Large spheres over every tile, many deep: the whole pass goes the BVH's way.
TEST(TileProjection, DenseScenesGoTheBvhWay) {
    Scene scene = sceneOf(cloud(30000, 12, 1.0, "0, 0, -30", 1, 5));
    scene.image.width = scene.image.height = 32;
    EXPECT_FALSE(compareTiles(scene, TileProjection::defaultMostPixelsPerPixel).enabled);
}

// A thread's tiles are any tiles: the picture does not depend on the number of threads.
TEST(TileProjection, PictureIsTheSameForAnyNumberOfThreads) {
    const Scene scene = sceneOf(cloud(20000, 10, 0.05, "0, 0, -40", 2, 6));
    const SceneAccel accel(scene);
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(render(accel, one).rgb == render(accel, two).rgb);
}

// The shipped scenes: where the projection takes them, the BVH's hits and the same picture.
TEST(TileProjection, ShippedScenesGiveTheBvhHits) {
    int taken = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(RAYCAST_SOURCE_DIR) + "/scenes")) {
        if (entry.path().extension() != ".scene") continue;
        SCOPED_TRACE(entry.path().filename().string());
        Scene scene = loadSceneFile(entry.path().string());
        scene.image.width = 80;
        scene.image.height = 48;
        const Tally t = compareTiles(scene);
        taken += t.projectedTiles > 0;
        if (t.projectedTiles > 0) expectSamePicture(scene);
    }
    EXPECT_GE(taken, 3);  // gallery, primitives, soft-shadows
}

}  // namespace
}  // namespace raycast
