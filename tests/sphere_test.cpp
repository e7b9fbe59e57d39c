// Ray-sphere intersection: analytic answers, and the precision the robust discriminant of Ray
// Tracing Gems ch. 7 buys for far-away and tiny spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/sphere.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

const Sphere unit{{0, 0, 0}, 1};

// Both roots behind an outside origin heading away (the test's early rejection): nothing ahead,
// but a range reaching back (tMin < 0) still finds them.
TEST(SphereIntersect, HeadingAwayFromOutsideSeesNothingAheadButTheRootsBehind) {
    SurfaceHit hit;
    const Ray away{{0, 0, 1.5}, {0, 0, 1}};
    EXPECT_FALSE(intersect(unit, away, 0, inf, hit));
    ASSERT_TRUE(intersect(unit, away, -10, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, -2.5);  // the near side, z = -1
}

TEST(SphereIntersect, HitsTheNearSide) {
    SurfaceHit hit;
    Ray ray{{0, 0, -5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(unit, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    expectNear(normalAt(unit, ray.at(hit.t), hit), {0, 0, -1}, 1e-15);
}

TEST(SphereIntersect, TIsTheRayParameterForNonUnitDirections) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(unit, Ray{{0, 0, -5}, {0, 0, 2}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2);
}

TEST(SphereIntersect, OffCentreHit) {
    SurfaceHit hit;
    Sphere sphere{{1, 2, 3}, 2};
    Ray ray{{2, 2, -10}, {0, 0, 1}};  // 1 off the centre: enters at z = 3 - sqrt(3)
    ASSERT_TRUE(intersect(sphere, ray, 0, inf, hit));
    EXPECT_NEAR(hit.t, 13 - std::sqrt(3.0), 1e-14);
    expectNear(normalAt(sphere, ray.at(hit.t), hit), {0.5, 0, -std::sqrt(3.0) / 2}, 1e-14);
}

TEST(SphereIntersect, Misses) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(unit, Ray{{0, 1.5, -5}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_FALSE(intersect(unit, Ray{{0, 0, -5}, {0, 1, 0}}, 0, inf, hit));
}

TEST(SphereIntersect, TangentRayHitsAtTheTangentPoint) {
    SurfaceHit hit;
    Ray ray{{1, 0, -5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(unit, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 5);
    expectNear(normalAt(unit, ray.at(hit.t), hit), {1, 0, 0}, 1e-15);
    EXPECT_FALSE(intersect(unit, Ray{{std::nextafter(1.0, 2.0), 0, -5}, {0, 0, 1}}, 0, inf, hit));
}

TEST(SphereIntersect, SphereBehindTheEyeMisses) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(unit, Ray{{0, 0, 5}, {0, 0, 1}}, 0, inf, hit));
}

TEST(SphereIntersect, FromInsideHitsTheFarSide) {
    SurfaceHit hit;
    Ray ray{{0, 0, 0.5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(unit, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 0.5);
    expectNear(normalAt(unit, ray.at(hit.t), hit), {0, 0, 1}, 1e-15);  // outward, not flipped
}

TEST(SphereIntersect, RespectsTMinAndTMax) {
    SurfaceHit hit;
    Ray ray{{0, 0, -5}, {0, 0, 1}};
    EXPECT_FALSE(intersect(unit, ray, 0, 3.9, hit));
    ASSERT_TRUE(intersect(unit, ray, 4.5, inf, hit));  // past the near root: the far one
    EXPECT_DOUBLE_EQ(hit.t, 6);
    EXPECT_FALSE(intersect(unit, ray, 6.5, inf, hit));
}

// A unit sphere a million units away, hit 0.5 off its centre line: t = |c| - sqrt(0.75). The
// textbook (-b - sqrt(b^2 - 4ac)) / 2a is off by about 1e-10 relative here; the robust form by
// about 1e-16.
TEST(SphereIntersect, FarAwaySphereIsPrecise) {
    Vec3 centre{1e6, 1e6, 1e6};
    Vec3 dir = normalize(centre);
    Vec3 sideways = 0.5 * normalize(Vec3{1, -1, 0});  // perpendicular to dir
    Sphere sphere{centre, 1};
    Ray ray{sideways, dir};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(sphere, ray, 0, inf, hit));
    double expected = length(centre) - std::sqrt(0.75);
    EXPECT_NEAR(hit.t, expected, 1e-12 * expected);
    EXPECT_NEAR(length(ray.at(hit.t) - centre), 1, 1e-9);
}

TEST(SphereIntersect, TinySphereIsPrecise) {
    Sphere sphere{{0, 0, 0}, 1e-6};
    SurfaceHit hit;
    // 0.5 r off the centre line, from 1 away: t = 1 - r sqrt(0.75), to 1e-9 of r (the textbook
    // formula's error here is about 2e-11 of t, i.e. 2.5e-5 of r).
    ASSERT_TRUE(intersect(sphere, Ray{{0.5e-6, 0, -1}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 1 - 1e-6 * std::sqrt(0.75), 1e-9 * 1e-6);
    // Everything scaled down: the answer scales with it.
    ASSERT_TRUE(intersect(sphere, Ray{{0, 0, -5e-6}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 4e-6, 1e-9 * 4e-6);
}

TEST(SphereBounds, AreCentrePlusMinusRadius) {
    Aabb box = bounds(Sphere{{1, 2, 3}, 0.5});
    EXPECT_EQ(box.lo, (Vec3{0.5, 1.5, 2.5}));
    EXPECT_EQ(box.hi, (Vec3{1.5, 2.5, 3.5}));
}

}  // namespace
}  // namespace raycast
