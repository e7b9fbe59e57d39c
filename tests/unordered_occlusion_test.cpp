// Shadow rays by the unordered any-hit walk (SceneBvh::occluded, wide_traverse::any): its yes or
// no must be the nearest-first walk's (SceneAccel::intersect within the same segment) for the
// shadow rays of a dense sphere cloud's primary hits and for random segments through it, with
// enough of each answer that both ways are tested.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "accel/scene_accel.h"
#include "render/camera.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

Scene sphereCloud(int count, double spread, double radius, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-spread, spread), rad(0.2 * radius, radius);
    std::string text =
        "Image { Width = 96; Height = 64; }\n"
        "Camera { Position = 0, 0, -40; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
        "Light { Position = 30, 40, -50; Intensity = 1, 1, 1; }\n"
        "Material { Id = 0; Diffuse = 0.9, 0.6, 0.3; }\n";
    for (int i = 0; i < count; ++i)
        text += fmt::format("Sphere {{ Center = {}, {}, {}; Radius = {}; Material.Id = 0; }}\n", pos(rng), pos(rng),
                            pos(rng), rad(rng));
    return loadSceneText(text, "cloud.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
}

struct Counts {
    int blocked = 0, clear = 0;
};

// occluded(ray, tMin, tMax) against whether the nearest hit lies within the segment.
void expectSameAnswer(const SceneAccel& accel, const Ray& ray, double tMin, double tMax, Counts& counts, int i) {
    Hit hit;
    const bool ordered = accel.intersect(ray, tMin, tMax, hit);
    EXPECT_EQ(accel.occluded(ray, tMin, tMax), ordered) << "ray " << i;
    ++(ordered ? counts.blocked : counts.clear);
}

TEST(UnorderedOcclusion, ShadowRaysOfACloudGiveTheNearestFirstAnswer) {
    const Scene scene = sphereCloud(30000, 10, 0.15, 7);
    const SceneAccel accel(scene);
    ASSERT_EQ(accel.listedObjects(), 0u);  // the BVH's query, not the listed boxes'
    const Camera camera(scene.camera, 320, 240);
    const Vec3 light{30, 40, -50};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> px(0, 320), py(0, 240);
    Counts counts;
    for (int i = 0; i < 20000; ++i) {
        const Ray primary = camera.rayThrough(px(rng), py(rng));
        Hit hit;
        if (!accel.intersect(primary, 0.0, INFINITY, hit)) continue;
        const Vec3 p = primary.origin + hit.surface.t * primary.dir;
        const Vec3 toLight = light - p;
        const double distance = length(toLight);
        const Vec3 L = toLight / distance;
        expectSameAnswer(accel, {p + 1e-6 * L, L}, 0.0, distance, counts, i);
    }
    EXPECT_GT(counts.blocked, 1000);
    EXPECT_GT(counts.clear, 1000);
}

TEST(UnorderedOcclusion, RandomSegmentsThroughACloudGiveTheNearestFirstAnswer) {
    const Scene scene = sphereCloud(30000, 10, 0.15, 8);
    const SceneAccel accel(scene);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> pos(-14, 14), dir(-1, 1), len(0.5, 30);
    Counts counts;
    for (int i = 0; i < 20000; ++i) {
        Vec3 d;
        do { d = {dir(rng), dir(rng), dir(rng)}; } while (lengthSquared(d) < 1e-3);
        expectSameAnswer(accel, {{pos(rng), pos(rng), pos(rng)}, normalize(d)}, 0.0, len(rng), counts, i);
    }
    EXPECT_GT(counts.blocked, 2000);
    EXPECT_GT(counts.clear, 2000);
}

}  // namespace
}  // namespace raycast
