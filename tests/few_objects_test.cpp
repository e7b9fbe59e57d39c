// Scenes of a few bounded objects ask them without the scene BVH (SceneAccel's listed boxes:
// two to four objects of any kind in the leaf's order, up to SceneAccel::mostListed of kinds
// whose hit does not depend on the distance searched nearest first): ray for ray, the same
// nearest hits and the same shadow answers as the BVH gives for the same objects, in shipped
// and made-up scenes, from points in and around every object.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "accel/scene_accel.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

// `text` as it is, and with tiny spheres far off that no ray here meets, so many that its
// bounded objects are no longer listed and the BVH is asked.
void expectSameAsTheBvh(const std::string& text, const std::string& baseDir = ".") {
    const Scene few = loadSceneText(text, "few.scene", baseDir);
    std::string far;
    for (unsigned i = 0; i <= SceneAccel::mostListed; ++i)
        far += "Sphere { Center = " + std::to_string(5000.0 + 300 * i) + ", 7000, " + (i % 2 ? "9000" : "-9000") +
               "; Radius = 0.001; }\n";
    const Scene many = loadSceneText(text + "\n" + far, "many.scene", baseDir);
    const SceneAccel listed(few), tree(many);
    ASSERT_GE(listed.boundedObjects().size(), 2u);
    ASSERT_EQ(listed.listedObjects(), listed.boundedObjects().size());
    ASSERT_EQ(tree.listedObjects(), 0u);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1, 1), within(-0.2, 1.2), length(0, 8);
    int hits = 0, blocked = 0;
    for (std::uint32_t object : listed.boundedObjects()) {
        const Aabb box = listed.worldBounds(object);
        for (int k = 0; k < 4000; ++k) {
            const Vec3 e = box.extent();
            const Vec3 origin = box.lo + Vec3{within(rng) * e.x, within(rng) * e.y, within(rng) * e.z};
            Vec3 dir{unit(rng), unit(rng), unit(rng)};
            if (lengthSquared(dir) < 1e-6) continue;
            // Some rays along a box face: a direction component of exactly zero.
            if (k % 7 == 0) dir[k % 3] = 0;
            if (lengthSquared(dir) < 1e-6) continue;
            const Ray ray{origin, normalize(dir)};
            Hit a, b;
            const bool hitA = listed.intersect(ray, 0.0, INFINITY, a);
            const bool hitB = tree.intersect(ray, 0.0, INFINITY, b);
            ASSERT_EQ(hitA, hitB) << object << " " << k;
            if (hitA) {
                ASSERT_EQ(a.object, b.object) << object << " " << k;
                ASSERT_EQ(a.surface.t, b.surface.t) << object << " " << k;
                ASSERT_EQ(a.surface.part, b.surface.part) << object << " " << k;
                ++hits;
            }
            const double far = length(rng);
            TraversalScratch scratch;
            const bool shadowA = listed.occluded(ray, 0.0, far, scratch);
            ASSERT_EQ(shadowA, tree.occluded(ray, 0.0, far, scratch)) << object << " " << k;
            blocked += shadowA;
        }
    }
    EXPECT_GT(hits, 2000);  // the comparisons are not vacuous
    EXPECT_GT(blocked, 1000);
}

std::string shippedText(const std::string& name) {
    std::ifstream file(std::string(RAYCAST_SOURCE_DIR) + "/scenes/" + name);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

TEST(FewObjects, CsgSceneGivesTheBvhsHits) { expectSameAsTheBvh(shippedText("csg.scene")); }

TEST(FewObjects, GlassSceneGivesTheBvhsHits) {
    // Ten bounded objects (spheres, cylinders, a mesh, the water inside the glass), nearest first.
    expectSameAsTheBvh(shippedText("glass.scene"), std::string(RAYCAST_SOURCE_DIR) + "/scenes");
}

TEST(FewObjects, OverlappingTransformedAndTouchingObjectsGiveTheBvhsHits) {
    // A sphere inside a box, a rotated and scaled box overlapping it, a cylinder whose end
    // touches the floor, under an unbounded floor.
    expectSameAsTheBvh(R"(
Plane    { Normal = 0, 1, 0; Distance = 0; }
Box      { Min = -1, 0, -1; Max = 1, 2, 1; }
Sphere   { Center = 0, 1, 0; Radius = 0.5; }
Box      { Min = -0.5, -0.5, -0.5; Max = 0.5, 0.5, 0.5; Scale = 1, 2, 0.5; Rotate = 10, 20, 30; Translate = 1, 1, 0; }
Cylinder { Start = 2, 0, 2; End = 2, 1, 2; Radius = 0.4; }
)");
    expectSameAsTheBvh(R"(
Sphere { Center = 0, 0, 0; Radius = 1; }
Sphere { Center = 1.5, 0, 0; Radius = 1; }
)");
    // Twelve, nearest first: nested, overlapping, touching, transformed, one box far larger than
    // the rest, so that entries are near and far and boxes are entered inside others.
    expectSameAsTheBvh(R"(
Plane    { Normal = 0, 1, 0; Distance = 0; }
Box      { Min = -1, 0, -1; Max = 1, 2, 1; }
Sphere   { Center = 0, 1, 0; Radius = 0.5; }
Sphere   { Center = 0, 1, 0; Radius = 0.25; }
Box      { Min = -0.5, -0.5, -0.5; Max = 0.5, 0.5, 0.5; Scale = 1, 2, 0.5; Rotate = 10, 20, 30; Translate = 1, 1, 0; }
Cylinder { Start = 2, 0, 2; End = 2, 1, 2; Radius = 0.4; }
Cylinder { Start = -3, 0.5, 0; End = 3, 0.5, 0; Radius = 0.2; }
Sphere   { Center = 2, 1.4, 2; Radius = 0.4; }
Sphere   { Center = -2, 1, -1; Radius = 0.7; Scale = 1, 0.5, 2; }
Box      { Min = -6, -0.5, 3; Max = 6, 4, 3.5; }
Cylinder { Start = -1, 0, -2; End = -1, 3, -2; Radius = 0.3; Rotate = 0, 0, 15; }
Sphere   { Center = 1, 2.5, -1.5; Radius = 0.6; }
Box      { Min = 1.4, 0, 1.6; Max = 2.6, 0.2, 2.4; }
)");
}

}  // namespace
}  // namespace raycast
