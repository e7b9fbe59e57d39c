// Ray-plane intersection against the notes' closed form t = -(n . o + d) / (n . v).
#include <gtest/gtest.h>

#include "geometry/plane.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::inf;

const Plane zEquals2{{0, 0, 1}, -2};  // z - 2 = 0

// A ray heading away from the plane (rejected by the signs alone) crosses it only behind.
TEST(PlaneIntersect, HeadingAwaySeesNothingAheadButTheCrossingBehind) {
    SurfaceHit hit;
    const Ray away{{1, 3, 3}, {0, 0, 1}};
    EXPECT_FALSE(intersect(zEquals2, away, 0, inf, hit));
    ASSERT_TRUE(intersect(zEquals2, away, -5, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, -1);
    EXPECT_FALSE(intersect(zEquals2, Ray{{1, 3, 2}, {0, 0, 1}}, 0, inf, hit));  // starting on it
}

TEST(PlaneIntersect, HitsInFront) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(zEquals2, Ray{{1, 3, 0}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2);
    EXPECT_EQ(normalAt(zEquals2, {1, 3, 2}, hit), (Vec3{0, 0, 1}));
}

TEST(PlaneIntersect, TIsTheRayParameterForNonUnitDirections) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(zEquals2, Ray{{0, 0, 0}, {0, 4, 4}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 0.5);
}

TEST(PlaneIntersect, HitFromBehindKeepsTheOutwardNormal) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(zEquals2, Ray{{0, 0, 5}, {0, 0, -1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 3);
    EXPECT_EQ(normalAt(zEquals2, {0, 0, 2}, hit), (Vec3{0, 0, 1}));  // not face-forwarded
}

TEST(PlaneIntersect, BehindTheEyeMisses) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(zEquals2, Ray{{0, 0, 0}, {0, 0, -1}}, 0, inf, hit));
}

TEST(PlaneIntersect, ParallelRayMisses) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(zEquals2, Ray{{0, 0, 0}, {1, 1, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(zEquals2, Ray{{0, 0, 2}, {1, 0, 0}}, 0, inf, hit));  // lying in the plane
}

TEST(PlaneIntersect, RespectsTMinAndTMax) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(zEquals2, Ray{{0, 0, 0}, {0, 0, 1}}, 0, 1.5, hit));
    EXPECT_FALSE(intersect(zEquals2, Ray{{0, 0, 0}, {0, 0, 1}}, 2.5, inf, hit));
    EXPECT_TRUE(intersect(zEquals2, Ray{{0, 0, 0}, {0, 0, 1}}, 1.5, 2.5, hit));
}

TEST(PlaneBounds, AreInfinite) {
    Aabb box = bounds(zEquals2);
    EXPECT_EQ(box.lo, (Vec3{-inf, -inf, -inf}));
    EXPECT_EQ(box.hi, (Vec3{inf, inf, inf}));
    EXPECT_FALSE(box.finite());
}

}  // namespace
}  // namespace raycast
