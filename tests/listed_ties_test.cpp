// Ties between listed objects asked nearest first (SceneAccel, accel/listed_boxes.h): of equal
// nearest hits, the one of the object first in the order of box entry and then lane wins, also
// where a mesh is asked after a cheaper object entered at the same distance and then takes only
// a hit at most as far as that object's.
#include <gtest/gtest.h>

#include <string>

#include "accel/scene_accel.h"
#include "mesh_fixtures.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

// A mesh cube and a box sharing the plane z = 1 (the cube's top face, the box's top), rays from
// inside both along +z: both hit at t = 0.5 exactly. The mesh comes first in the scene (lane 0),
// so it wins the tie, as asking every object in lane order (a later one only when strictly
// nearer) gives; three far spheres make the objects more than a leaf's, asked nearest first.
TEST(ListedTies, TheFirstLaneWinsATieWithAMeshAskedLast) {
    test::writeObj(test::cube(), "listed_ties_cube.obj");
    const Scene scene = loadSceneText(R"(
Mesh   { File = "listed_ties_cube.obj"; }
Box    { Min = -1, -1, -3; Max = 1, 1, 1; }
Sphere { Center = 40, 0, 0; Radius = 1; }
Sphere { Center = -40, 0, 0; Radius = 1; }
Sphere { Center = 0, 40, 0; Radius = 1; }
)",
                                      "ties.scene", testing::TempDir());
    const SceneAccel accel(scene);
    ASSERT_EQ(accel.listedObjects(), 5u);
    int ties = 0;
    for (double x = -0.9; x < 0.95; x += 0.3)
        for (double y = -0.9; y < 0.95; y += 0.3) {
            const Ray ray{{x, y, 0.5}, {0, 0, 1}};
            // Every object in lane order, a later one taken only when strictly nearer.
            Hit expected;
            bool any = false;
            TraversalScratch scratch;
            for (std::uint32_t object : accel.boundedObjects()) {
                SurfaceHit h;
                if (accel.intersectObject(object, ray, 0.0, any ? expected.surface.t : INFINITY, h, scratch)) {
                    expected = {h, object};
                    any = true;
                }
            }
            ASSERT_TRUE(any);
            SurfaceHit box;
            ASSERT_TRUE(accel.intersectObject(1, ray, 0.0, INFINITY, box, scratch));
            ASSERT_EQ(box.t, 0.5);
            ties += expected.surface.t == 0.5;
            Hit hit;
            ASSERT_TRUE(accel.intersect(ray, 0.0, INFINITY, hit));
            ASSERT_EQ(hit.object, expected.object) << x << " " << y;
            ASSERT_EQ(hit.surface.t, expected.surface.t) << x << " " << y;
            ASSERT_EQ(hit.object, 0u);
        }
    EXPECT_EQ(ties, 49);
}

}  // namespace
}  // namespace raycast
