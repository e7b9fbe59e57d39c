// Moller-Trumbore ray-triangle intersection, with a scale-free parallel test.
#include <gtest/gtest.h>

#include "geometry/triangle.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::inf;

const Triangle corner{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // in z = 0, normal +z

TEST(TriangleIntersect, HitsWithBarycentrics) {
    SurfaceHit hit;
    Ray ray{{0.25, 0.5, -1}, {0, 0, 1}};
    ASSERT_TRUE(intersect(corner, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1);
    EXPECT_DOUBLE_EQ(hit.u, 0.25);  // weight of v1
    EXPECT_DOUBLE_EQ(hit.v, 0.5);   // weight of v2
    EXPECT_EQ(normalAt(corner, ray.at(hit.t), hit), (Vec3{0, 0, 1}));
}

TEST(TriangleIntersect, BarycentricsReproduceTheHitPoint) {
    Triangle triangle{{1, 2, 3}, {4, -1, 2}, {0, 5, -2}};
    Vec3 target = 0.2 * triangle.v0 + 0.3 * triangle.v1 + 0.5 * triangle.v2;
    Vec3 origin{-3, 1, 7};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(triangle, Ray{origin, 2 * (target - origin)}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 0.5, 1e-14);
    EXPECT_NEAR(hit.u, 0.3, 1e-14);
    EXPECT_NEAR(hit.v, 0.5, 1e-14);
}

TEST(TriangleIntersect, BackFaceIsHit) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(corner, Ray{{0.25, 0.5, 2}, {0, 0, -1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2);
    EXPECT_EQ(normalAt(corner, {0.25, 0.5, 0}, hit), (Vec3{0, 0, 1}));  // not face-forwarded
}

TEST(TriangleIntersect, MissesOutsideEachEdge) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(corner, Ray{{0.6, 0.6, -1}, {0, 0, 1}}, 0, inf, hit));   // u + v > 1
    EXPECT_FALSE(intersect(corner, Ray{{-0.1, 0.5, -1}, {0, 0, 1}}, 0, inf, hit));  // u < 0
    EXPECT_FALSE(intersect(corner, Ray{{0.5, -0.1, -1}, {0, 0, 1}}, 0, inf, hit));  // v < 0
}

TEST(TriangleIntersect, ParallelRayMisses) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(corner, Ray{{-1, 0.25, 1}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(corner, Ray{{-1, 0.25, 0}, {1, 0, 0}}, 0, inf, hit));  // in its plane
}

TEST(TriangleIntersect, BehindTheEyeAndTMaxMiss) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(corner, Ray{{0.25, 0.25, 1}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_FALSE(intersect(corner, Ray{{0.25, 0.25, -1}, {0, 0, 1}}, 0, 0.5, hit));
}

// The notes' fixed |det| < 1e-5 would reject every ray at this triangle (det ~ 1e-12).
TEST(TriangleIntersect, TinyTriangleIsHitWithoutAFixedEpsilon) {
    Triangle tiny{{0, 0, 0}, {1e-6, 0, 0}, {0, 1e-6, 0}};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(tiny, Ray{{0.25e-6, 0.25e-6, -1e-6}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1e-6);
    EXPECT_DOUBLE_EQ(hit.u, 0.25);
    EXPECT_DOUBLE_EQ(hit.v, 0.25);
}

TEST(TriangleBounds, EncloseTheVertices) {
    Aabb box = bounds(Triangle{{1, 2, 3}, {4, -1, 2}, {0, 5, -2}});
    EXPECT_EQ(box.lo, (Vec3{0, -1, -2}));
    EXPECT_EQ(box.hi, (Vec3{4, 5, 3}));
}

}  // namespace
}  // namespace raycast
