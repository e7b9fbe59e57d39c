// Object transforms (core/transform.h), applied by SceneAccel to every kind: the affine algebra,
// and transformed objects against the same surfaces written out in world space.
#include <gtest/gtest.h>

#include <random>

#include "accel/scene_accel.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

Vec3 randomPoint(std::mt19937& rng, double r) {
    std::uniform_real_distribution<double> u(-r, r);
    return {u(rng), u(rng), u(rng)};
}

TEST(Transform, InverseAndComposeUndoEachOther) {
    const Affine m = scaleRotateTranslate({2, 0.5, 3}, {30, -45, 60}, {1, -2, 3});
    const Transform t(m);
    EXPECT_FALSE(t.identity);
    std::mt19937 rng(1);
    for (int i = 0; i < 100; ++i) {
        const Vec3 p = randomPoint(rng, 10);
        expectNear(t.objectFromWorld.point(m.point(p)), p, 1e-12);
        expectNear(compose(t.objectFromWorld, m).point(p), p, 1e-12);
    }
    EXPECT_TRUE(Transform().identity);
    EXPECT_TRUE(isIdentity(scaleRotateTranslate({1, 1, 1}, {0, 0, 0}, {0, 0, 0})));
}

// The inverse transpose keeps normals perpendicular to the transformed surface: to any tangent
// carried by the linear part.
TEST(Transform, NormalsStayPerpendicularToTransformedTangents) {
    const Transform t(scaleRotateTranslate({3, 0.2, 1.5}, {10, 70, -20}, {5, 5, 5}));
    std::mt19937 rng(2);
    for (int i = 0; i < 100; ++i) {
        const Vec3 n = normalize(randomPoint(rng, 1));
        Vec3 tangent = cross(n, randomPoint(rng, 1));
        EXPECT_NEAR(dot(t.normalToWorld(n), t.worldFromObject.vector(tangent)), 0, 1e-12);
    }
}

TEST(Transform, WorldBoundsHoldEveryTransformedPoint) {
    const Transform t(scaleRotateTranslate({2, 1, 0.5}, {25, 35, 45}, {-3, 1, 4}));
    const Aabb box{{-1, -2, -0.5}, {1, 0.5, 2}};
    const Aabb world = t.boundsToWorld(box);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 p = box.lo + Vec3{u(rng), u(rng), u(rng)} * box.extent();
        const Vec3 q = t.worldFromObject.point(p);
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(q[a], world.lo[a] - 1e-12);
            EXPECT_LE(q[a], world.hi[a] + 1e-12);
        }
    }
    const Aabb everywhere{{-inf, -inf, -inf}, {inf, inf, inf}};
    EXPECT_FALSE(t.boundsToWorld(everywhere).finite());  // an unbounded shape stays unbounded
}

// `sphere`, placed by *worldFromObject when given, and a second, far sphere that puts the first
// behind a BVH.
Scene sphereAndFarSphere(const Sphere& sphere, const Affine* worldFromObject) {
    Scene scene;
    scene.spheres = {sphere, {{100, 0, 0}, 1}};
    scene.objects = {{{ShapeKind::Sphere, 0}, 0}, {{ShapeKind::Sphere, 1}, 0}};
    if (worldFromObject) {
        scene.transforms.emplace_back(*worldFromObject);
        scene.objects[0].transform = 0;
    }
    return scene;
}

// A unit sphere at the origin scaled by 2.5, turned and moved is the sphere of radius 2.5 there:
// the same hits and normals, through the scene's BVH.
TEST(TransformedObject, ScaledTurnedMovedSphereIsThePlacedSphere) {
    const Affine m = scaleRotateTranslate({2.5, 2.5, 2.5}, {20, 40, 60}, {1, -3, 2});
    const Scene placed = sphereAndFarSphere({{0, 0, 0}, 1}, &m);
    const Scene direct = sphereAndFarSphere({m.point({0, 0, 0}), 2.5}, nullptr);
    const SceneAccel a(placed), b(direct);
    for (int axis = 0; axis < 3; ++axis) {  // the turned cube around the sphere holds the sphere's box
        EXPECT_LE(a.worldBounds(0).lo[axis], b.worldBounds(0).lo[axis] + 1e-12);
        EXPECT_GE(a.worldBounds(0).hi[axis], b.worldBounds(0).hi[axis] - 1e-12);
    }
    std::mt19937 rng(4);
    int hits = 0;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 origin = Vec3{1, -3, 2} + randomPoint(rng, 8);
        const Ray ray{origin, normalize(Vec3{1, -3, 2} + randomPoint(rng, 3) - origin)};
        Hit ha, hb;
        const bool fa = a.intersect(ray, 0, inf, ha), fb = b.intersect(ray, 0, inf, hb);
        EXPECT_EQ(a.occluded(ray, 0, 50), b.occluded(ray, 0, 50));
        if (std::fabs(length(cross(Vec3{1, -3, 2} - origin, ray.dir)) - 2.5) < 1e-6) continue;  // grazing
        ASSERT_EQ(fa, fb) << i;
        if (!fa) continue;
        ++hits;
        EXPECT_NEAR(ha.surface.t, hb.surface.t, 1e-9);
        const Vec3 p = ray.at(ha.surface.t);
        const SurfaceDetail sa = a.surfaceAt(ha, p), sb = b.surfaceAt(hb, p);
        expectNear(sa.normal, sb.normal, 1e-9);
        expectNear(sa.shadingNormal, sb.normal, 1e-9);
        EXPECT_NEAR(length(sa.normal), 1, 1e-12);
    }
    EXPECT_GT(hits, 1000);
}

// A clipped quadric (an unbounded kind made bounded by its box) moved and stretched: the box
// goes with it, and the surface is the one of the transformed equation.
TEST(TransformedObject, StretchedQuadricKeepsItsClipBox) {
    // x^2 + y^2 + z^2 - 1 = 0 inside the box of the upper half, stretched by 3 along x.
    Quadric q{1, 0, 0, 0, 1, 0, 0, 1, 0, -1, true, Aabb{{-1, 0, -1}, {1, 1, 1}}};
    Scene scene;
    scene.quadrics.push_back(q);
    scene.transforms.emplace_back(scaleRotateTranslate({3, 1, 1}, {0, 0, 0}, {0, 0, 0}));
    scene.objects.push_back({{ShapeKind::Quadric, 0}, 0, 0});
    const SceneAccel accel(scene);
    expectNear(accel.worldBounds(0).lo, {-3, 0, -1}, 1e-12);
    expectNear(accel.worldBounds(0).hi, {3, 1, 1}, 1e-12);
    Hit hit;
    ASSERT_TRUE(accel.intersect({{-10, 0.5, 0}, {1, 0, 0}}, 0, inf, hit));
    // (x / 3)^2 + 0.25 = 1: x = -3 sqrt(0.75).
    EXPECT_NEAR(hit.surface.t, 10 - 3 * std::sqrt(0.75), 1e-9);
    EXPECT_FALSE(accel.intersect({{-10, -0.5, 0}, {1, 0, 0}}, 0, inf, hit));  // the clipped-off half
    // The normal of the stretched surface: the gradient (2x / 9, 2y, 2z), normalised.
    const Vec3 p{-3 * std::sqrt(0.75), 0.5, 0};
    ASSERT_TRUE(accel.intersect({{-10, 0.5, 0}, {1, 0, 0}}, 0, inf, hit));
    expectNear(accel.surfaceAt(hit, p).normal, normalize(Vec3{2 * p.x / 9, 2 * p.y, 0}), 1e-9);
}

}  // namespace
}  // namespace raycast
