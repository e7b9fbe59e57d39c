// Neighbours clear of a convex solid (accel/inside_clear.h): which meshes the check finds clear
// of spheres, boxes and cylinders in and across a glass's walls, and, ray by ray from within
// those solids, that the query which skips them (SceneAccel::intersectInside) finds the full
// query's hits, where they are clear and where they are not.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "accel/inside_clear.h"
#include "accel/scene_accel.h"
#include "inside_query_expect.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

// The glass scene's tumbler (outer radius 0.9, inner 0.83 from y = 0.18 up to its rim at 2.2,
// placed as there) as object 0, and `solid`, of a transmissive material, as object 1.
Scene tumblerAnd(const std::string& solid) {
    return loadSceneText("Material { Id = 1; Diffuse = 0; Transmission = 1; IOR = 1.33; }\n"
                         "Mesh { File = \"meshes/tumbler.obj\"; Translate = 0.2, 0.002, 0.4; Material.Id = 1; }\n" +
                             solid + "\n",
                         "clear.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
}

const std::string water = "Cylinder { Start = 0.2, 0.187, 0.4; End = 0.2, 1.5, 0.4; Radius = 0.825; Material.Id = 1; }";
const std::string wideWater = "Cylinder { Start = 0.2, 0.187, 0.4; End = 0.2, 1.5, 0.4; Radius = 0.85; Material.Id = 1; }";
const std::string deepWater = "Cylinder { Start = 0.2, 0.1, 0.4; End = 0.2, 1.5, 0.4; Radius = 0.8; Material.Id = 1; }";
const std::string ball = "Sphere { Center = 0.2, 1.2, 0.4; Radius = 0.7; Material.Id = 1; }";
const std::string wideBall = "Sphere { Center = 0.2, 1.2, 0.4; Radius = 0.85; Material.Id = 1; }";
const std::string cube = "Box { Min = -0.4, -0.4, -0.4; Max = 0.4, 0.4, 0.4; Scale = 1, 1.2, 1; Rotate = 0, 45, 0; Translate = 0.2, 1, 0.4; Material.Id = 1; }";
const std::string wideCube = "Box { Min = -0.4, -0.4, -0.4; Max = 0.4, 0.4, 0.4; Scale = 2.5, 1, 1; Translate = 0.2, 1, 0.4; Material.Id = 1; }";

TEST(InsideClear, FindsTheMeshClearOfSolidsWithinItsWallsOnly) {
    for (const std::string& s : {water, ball, cube}) EXPECT_TRUE(surfaceClearOf(tumblerAnd(s), 0, 1)) << s;
    for (const std::string& s : {wideWater, deepWater, wideBall, wideCube}) EXPECT_FALSE(surfaceClearOf(tumblerAnd(s), 0, 1)) << s;
    // Only a mesh is checked, only against a convex solid: not the mesh's own solid, not an uncapped cylinder.
    EXPECT_FALSE(surfaceClearOf(tumblerAnd(water), 1, 0));
    const std::string open = "Cylinder { Start = 0.2, 0.187, 0.4; End = 0.2, 1.5, 0.4; Radius = 0.8; Capped = false; Material.Id = 1; }";
    EXPECT_FALSE(surfaceClearOf(tumblerAnd(open), 0, 1));
}

TEST(InsideClear, StartsWithinConvexHoldsTheSolidAndItsMarginOnly) {
    const Scene scene = tumblerAnd(cube);
    EXPECT_TRUE(startsWithinConvex(scene, 1, {0.2, 1, 0.4}));
    EXPECT_FALSE(startsWithinConvex(scene, 1, {0.2, 1.7, 0.4}));
    EXPECT_FALSE(startsWithinConvex(scene, 0, {0.2, 1, 0.4}));  // the mesh is no convex solid
}

// Rays from points within object 1's solid (and some just outside it), in every direction:
// intersectInside's hits, which skip the mesh where it is clear, are the full query's.
void expectSameHitsFromWithin(const Scene& scene, bool clear) {
    ASSERT_EQ(surfaceClearOf(scene, 0, 1), clear);
    const SceneAccel accel(scene);
    const Aabb box = accel.worldBounds(1);
    std::mt19937 rng(3);
    int fromWithin = 0, meshHits = 0;
    for (int k = 0; k < 20000; ++k) {
        Ray ray;
        if (!test::randomRayNear(box, 0.05, rng, ray)) continue;
        Hit full;
        ASSERT_TRUE(test::insideQueryMatches(accel, ray, 1, full)) << k;
        if (full.object == SceneAccel::noObject) continue;
        const bool started = startsWithinConvex(scene, 1, ray.origin);
        fromWithin += started;
        meshHits += started && full.object == 0;
    }
    EXPECT_GT(fromWithin, 5000);  // not vacuous
    // Where the mesh is clear, no ray from within meets it first; where it is not, some do.
    if (clear)
        EXPECT_EQ(meshHits, 0);
    else
        EXPECT_GT(meshHits, 50);
}

TEST(InsideClear, RaysFromWithinFindTheFullQuerysHits) {
    for (const std::string& s : {water, ball, cube}) expectSameHitsFromWithin(tumblerAnd(s), true);
    for (const std::string& s : {wideWater, deepWater, wideBall, wideCube}) expectSameHitsFromWithin(tumblerAnd(s), false);
}

}  // namespace
}  // namespace raycast
