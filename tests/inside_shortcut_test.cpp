// The scene's shortcut for rays that start inside an object (SceneAccel::intersectInside): the
// same hit as the full query, for any ray and any object named, and the box neighbours it rests
// on against an all-pairs check.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "accel/box_neighbours.h"
#include "accel/scene_accel.h"
#include "inside_query_expect.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

TEST(BoxNeighbours, FindsWhatAnAllPairsCheckFinds) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> at(-10, 10), size(0.01, 1.5);
    std::vector<Aabb> boxes;
    for (int i = 0; i < 400; ++i) {
        const Vec3 lo{at(rng), at(rng), at(rng)};
        // A few long boxes, which begin far before the boxes they overlap along the sweep's axis.
        const double wide = i % 50 == 0 ? 15 : size(rng);
        boxes.push_back({lo, lo + Vec3{wide, size(rng), size(rng)}});
    }
    std::vector<std::uint32_t> queried;
    // Not the long boxes themselves: their window spans most of the boxes, beyond the scan's
    // limit, and their answer is `unknown`.
    for (std::uint32_t i = 1; i < boxes.size(); i += 3)
        if (i % 50 != 0) queried.push_back(i);
    const std::vector<BoxNeighbours> found = boxNeighbours(boxes, queried);
    int known = 0;
    for (std::size_t q = 0; q < queried.size(); ++q) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t j = 0; j < boxes.size(); ++j)
            if (j != queried[q] && overlaps(boxes[j], boxes[queried[q]])) expected.push_back(j);
        if (expected.size() > BoxNeighbours::most) {
            EXPECT_EQ(found[q].count, BoxNeighbours::unknown) << q;
            continue;
        }
        ASSERT_EQ(found[q].count, expected.size()) << q;
        ++known;
        std::vector<std::uint32_t> got(found[q].index.begin(), found[q].index.begin() + found[q].count);
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, expected) << q;
    }
    EXPECT_GT(known, 50);  // the check is not vacuous
}

// Rays from points in and around each object's box, in every direction, asked both ways.
void expectSameHits(const Scene& scene) {
    const SceneAccel accel(scene);
    std::mt19937 rng(11);
    int shortcuts = 0;
    for (std::uint32_t object = 0; object < scene.objects.size(); ++object) {
        const Aabb box = accel.worldBounds(object);
        if (!box.finite()) continue;
        for (int k = 0; k < 3000; ++k) {
            Ray ray;
            if (!test::randomRayNear(box, 0.1, rng, ray)) continue;
            Hit full;
            ASSERT_TRUE(test::insideQueryMatches(accel, ray, object, full)) << object << " " << k;
            shortcuts += full.object == object;
        }
    }
    EXPECT_GT(shortcuts, 1000);
}

TEST(InsideShortcut, GlassSceneGivesTheFullQuerysHits) { expectSameHits(shippedScene("glass.scene", 64, 36)); }

TEST(InsideShortcut, OverlappingAndTransformedObjectsGiveTheFullQuerysHits) {
    // Glass spheres that overlap one another (neighbours), one inside another, a scaled and
    // rotated box, an opaque sphere beside them, a floor.
    const Scene scene = loadSceneText(R"(
Material { Id = 1; Diffuse = 0; Transmission = 1; IOR = 1.5; }
Plane  { Normal = 0, 1, 0; Distance = 0; }
Sphere { Center = 0, 1, 0; Radius = 1; Material.Id = 1; }
Sphere { Center = 1.2, 1, 0; Radius = 0.8; Material.Id = 1; }
Sphere { Center = 0, 1, 0; Radius = 0.3; Material.Id = 1; }
Box    { Min = -0.5, -0.5, -0.5; Max = 0.5, 0.5, 0.5; Scale = 1, 2, 0.5; Rotate = 10, 20, 30; Translate = -3, 1, 0; Material.Id = 1; }
Sphere { Center = 3, 1, 3; Radius = 0.5; }
Cylinder { Start = -3, 0, 3; End = -3, 2, 3; Radius = 0.4; Material.Id = 1; }
)", "inside.scene");
    expectSameHits(scene);
}

}  // namespace
}  // namespace raycast
