// Ray-quadric intersection: a sphere, cylinder and cone written as quadrics, the linear
// (degenerate) case, and clipping to a box.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/quadric.h"
#include "geometry/sphere.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

// Coefficients in the scene format's order A..J of Ax^2 + 2Bxy + 2Cxz + 2Dx + Ey^2 + 2Fyz
// + 2Gy + Hz^2 + 2Iz + J.
Quadric quadric(double a, double b, double c, double d, double e, double f, double g, double h, double i,
                double j) {
    return Quadric{a, b, c, d, e, f, g, h, i, j};
}

const Quadric unitSphere = quadric(1, 0, 0, 0, 1, 0, 0, 1, 0, -1);  // x^2 + y^2 + z^2 - 1
const Quadric cylinderZ = quadric(1, 0, 0, 0, 1, 0, 0, 0, 0, -1);   // x^2 + y^2 - 1
const Quadric coneZ = quadric(1, 0, 0, 0, 1, 0, 0, -1, 0, 0);       // x^2 + y^2 - z^2

Quadric clippedTo(Quadric q, Vec3 lo, Vec3 hi) {
    q.clipped = true;
    q.box = {lo, hi};
    return q;
}

TEST(QuadricIntersect, SphereMatchesTheSphere) {
    const Sphere sphere{{0, 0, 0}, 1};
    const Ray rays[] = {
        {{0, 0, -5}, {0, 0, 1}}, {{0.3, -0.2, -5}, {0, 0, 2}}, {{3, 4, 5}, {-0.3, -0.4, -0.5}},
        {{0, 0, 0.5}, {0, 0, 1}},  // from inside: the far side
        {{1, 0, -5}, {0, 0, 1}},   // tangent
    };
    for (const Ray& ray : rays) {
        SurfaceHit asQuadric, asSphere;
        ASSERT_TRUE(intersect(unitSphere, ray, 0, inf, asQuadric));
        ASSERT_TRUE(intersect(sphere, ray, 0, inf, asSphere));
        EXPECT_NEAR(asQuadric.t, asSphere.t, 1e-12);
        Vec3 p = ray.at(asQuadric.t);
        expectNear(normalAt(unitSphere, p, asQuadric), normalAt(sphere, p, asSphere), 1e-12);
    }
    SurfaceHit hit;
    EXPECT_FALSE(intersect(unitSphere, Ray{{0, 1.5, -5}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_FALSE(intersect(unitSphere, Ray{{0, 0, 5}, {0, 0, 1}}, 0, inf, hit));  // behind
    EXPECT_FALSE(intersect(unitSphere, Ray{{0, 0, -5}, {0, 0, 1}}, 0, 3.5, hit));  // tMax
}

TEST(QuadricIntersect, Cylinder) {
    SurfaceHit hit;
    Ray ray{{-5, 0, 7}, {1, 0, 0}};
    ASSERT_TRUE(intersect(cylinderZ, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    expectNear(normalAt(cylinderZ, ray.at(hit.t), hit), {-1, 0, 0}, 1e-15);
    // Parallel to the axis the equation has no t at all (a = b = 0): a miss inside and outside.
    EXPECT_FALSE(intersect(cylinderZ, Ray{{0.5, 0, -5}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_FALSE(intersect(cylinderZ, Ray{{2, 0, -5}, {0, 0, 1}}, 0, inf, hit));
}

TEST(QuadricIntersect, Cone) {
    SurfaceHit hit;
    Ray ray{{-5, 0, 1}, {1, 0, 0}};  // meets x^2 = z^2 = 1 at x = -1
    ASSERT_TRUE(intersect(coneZ, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    expectNear(normalAt(coneZ, ray.at(hit.t), hit), Vec3{-1, 0, -1} / std::sqrt(2.0), 1e-15);
}

// Parallel to a generator the quadratic term vanishes and one root is left: -5 + t = t gives
// x^2 - z^2 = 25 - 10 t = 0 at t = 2.5.
TEST(QuadricIntersect, RayParallelToAConesGeneratorIsLinear) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(coneZ, Ray{{-5, 0, 0}, {1, 0, 1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2.5);
}

TEST(QuadricIntersect, OnlyLinearTermsActAsAPlane) {
    const Quadric plane = quadric(0, 0, 0, 0, 0, 0, 0, 0, 0.5, -3);  // z - 3 = 0
    SurfaceHit hit;
    Ray ray{{1, 2, 0}, {0, 0, 2}};
    ASSERT_TRUE(intersect(plane, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1.5);
    EXPECT_EQ(normalAt(plane, ray.at(hit.t), hit), (Vec3{0, 0, 1}));
    EXPECT_FALSE(intersect(plane, Ray{{0, 0, 0}, {1, 0, 0}}, 0, inf, hit));   // parallel
    EXPECT_FALSE(intersect(plane, Ray{{0, 0, 0}, {0, 0, -1}}, 0, inf, hit));  // behind
}

TEST(QuadricIntersect, ClippedRootOutsideTheBoxGivesTheOtherRoot) {
    const Quadric lowerHalf = clippedTo(unitSphere, {-2, -2, -2}, {2, 2, 0});  // z <= 0 only
    SurfaceHit hit;
    ASSERT_TRUE(intersect(lowerHalf, Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);  // z = -1, inside the box
    ASSERT_TRUE(intersect(lowerHalf, Ray{{0, 0, 5}, {0, 0, -1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 6);  // z = +1 is clipped away; z = -1 is seen from inside
}

TEST(QuadricIntersect, ClippedAwayMisses) {
    SurfaceHit hit;
    const Quadric beside = clippedTo(unitSphere, {0.5, -2, -2}, {2, 2, 2});  // x >= 0.5 only
    EXPECT_FALSE(intersect(beside, Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf, hit));  // both roots at x = 0
    const Quadric slab = clippedTo(cylinderZ, {-2, -2, 0}, {2, 2, 1});  // a finite tube 0 <= z <= 1
    EXPECT_FALSE(intersect(slab, Ray{{-5, 0, 2}, {1, 0, 0}}, 0, inf, hit));  // above the box
    ASSERT_TRUE(intersect(slab, Ray{{-5, 0, 0.5}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    // Parallel to a box face and inside its slab: the face's slab does not clip the ray.
    ASSERT_TRUE(intersect(slab, Ray{{-5, 0, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
}

TEST(QuadricBounds, AreTheBoxWhenClippedElseInfinite) {
    Aabb box = bounds(clippedTo(unitSphere, {-1, -2, -3}, {1, 2, 3}));
    EXPECT_EQ(box.lo, (Vec3{-1, -2, -3}));
    EXPECT_EQ(box.hi, (Vec3{1, 2, 3}));
    Aabb unbounded = bounds(coneZ);
    EXPECT_EQ(unbounded.lo, (Vec3{-inf, -inf, -inf}));
    EXPECT_EQ(unbounded.hi, (Vec3{inf, inf, inf}));
}

}  // namespace
}  // namespace raycast
