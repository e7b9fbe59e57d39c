// Ray-cylinder intersection: side, caps, the open tube, and an oblique axis.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/cylinder.h"
#include "geometry_expect.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

const Cylinder capped{{0, 0, 0}, {0, 0, 2}, 1, true};  // along z from 0 to 2, radius 1
const Cylinder open{{0, 0, 0}, {0, 0, 2}, 1, false};

// Off the side and heading away from the axis: the side's roots lie behind, the caps are not met.
TEST(CylinderIntersect, HeadingAwayFromTheSideSeesNothingAheadButTheSideBehind) {
    SurfaceHit hit;
    const Ray away{{2, 0, 1}, {1, 0, 0}};
    EXPECT_FALSE(intersect(capped, away, 0, inf, hit));
    ASSERT_TRUE(intersect(capped, away, -10, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, -3);  // x = -1
    EXPECT_EQ(hit.part, Cylinder::side);
}

TEST(CylinderIntersect, HitsTheSide) {
    SurfaceHit hit;
    Ray ray{{-5, 0, 1}, {1, 0, 0}};
    ASSERT_TRUE(intersect(capped, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    EXPECT_EQ(hit.part, Cylinder::side);
    expectNear(normalAt(capped, ray.at(hit.t), hit), {-1, 0, 0}, 1e-15);
}

TEST(CylinderIntersect, AxisParallelRaysHitTheCaps) {
    SurfaceHit hit;
    Ray up{{0.5, 0, -5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(capped, up, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 5);
    EXPECT_EQ(hit.part, Cylinder::startCap);
    EXPECT_EQ(normalAt(capped, up.at(hit.t), hit), (Vec3{0, 0, -1}));

    Ray down{{0.5, 0, 7}, {0, 0, -2}};
    ASSERT_TRUE(intersect(capped, down, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2.5);
    EXPECT_EQ(hit.part, Cylinder::endCap);
    EXPECT_EQ(normalAt(capped, down.at(hit.t), hit), (Vec3{0, 0, 1}));
}

TEST(CylinderIntersect, ObliqueRayThroughTheStartCap) {
    SurfaceHit hit;
    Ray ray{{0, 0, -1}, {0, 0.4, 1}};  // crosses z = 0 at y = 0.4, then the side at y = 1
    ASSERT_TRUE(intersect(capped, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1);
    EXPECT_EQ(hit.part, Cylinder::startCap);
}

TEST(CylinderIntersect, OpenEndShowsTheInsideOfTheSide) {
    SurfaceHit hit;
    Ray ray{{0, 0, -1}, {0, 0.4, 1}};
    ASSERT_TRUE(intersect(open, ray, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2.5);  // y = 1 at z = 1.5; the near root y = -1 is behind the eye
    EXPECT_EQ(hit.part, Cylinder::side);
    expectNear(normalAt(open, ray.at(hit.t), hit), {0, 1, 0}, 1e-15);  // outward, not flipped

    // The near side root lies below the start: the far one is seen through the opening.
    Ray below{{0, -3, -3}, {0, 1, 1}};  // y = -1 at z = -1 (clipped), y = 1 at z = 1
    ASSERT_TRUE(intersect(open, below, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    EXPECT_EQ(hit.part, Cylinder::side);
}

TEST(CylinderIntersect, RaysInTheGapMiss) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(open, Ray{{0.5, 0, -5}, {0, 0, 1}}, 0, inf, hit));    // down the tube
    EXPECT_FALSE(intersect(capped, Ray{{-5, 0, 2.5}, {1, 0, 0}}, 0, inf, hit));  // past the end
    EXPECT_FALSE(intersect(capped, Ray{{-5, 0, -0.5}, {1, 0, 0}}, 0, inf, hit)); // before the start
    EXPECT_FALSE(intersect(capped, Ray{{1.5, 0, -5}, {0, 0, 1}}, 0, inf, hit));  // beside it
    EXPECT_FALSE(intersect(capped, Ray{{-5, 0, 1}, {-1, 0, 0}}, 0, inf, hit));   // behind the eye
}

TEST(CylinderIntersect, FromInsideHitsTheFarWall) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(capped, Ray{{0, 0, 1}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1);
    EXPECT_EQ(hit.part, Cylinder::side);
    ASSERT_TRUE(intersect(capped, Ray{{0, 0, 1}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 1);
    EXPECT_EQ(hit.part, Cylinder::endCap);
}

TEST(CylinderIntersect, RespectsTMax) {
    SurfaceHit hit;
    EXPECT_FALSE(intersect(capped, Ray{{-5, 0, 1}, {1, 0, 0}}, 0, 3.5, hit));
    EXPECT_FALSE(intersect(capped, Ray{{0.5, 0, -5}, {0, 0, 1}}, 0, 4.5, hit));
    ASSERT_TRUE(intersect(capped, Ray{{0.5, 0, -5}, {0, 0, 1}}, 5.5, inf, hit));  // the far cap
    EXPECT_DOUBLE_EQ(hit.t, 7);
    EXPECT_EQ(hit.part, Cylinder::endCap);
}

TEST(CylinderIntersect, ObliqueAxis) {
    Vec3 axis = normalize(Vec3{1, 1, 1});
    Cylinder cylinder{{1, 1, 1}, {3, 3, 3}, 1, true};
    Vec3 across = normalize(Vec3{1, -1, 0});  // perpendicular to the axis
    SurfaceHit hit;

    Ray sideRay{Vec3{2, 2, 2} - 5 * across, across};  // at the middle, perpendicular to the axis
    ASSERT_TRUE(intersect(cylinder, sideRay, 0, inf, hit));
    EXPECT_NEAR(hit.t, 4, 1e-14);
    EXPECT_EQ(hit.part, Cylinder::side);
    expectNear(normalAt(cylinder, sideRay.at(hit.t), hit), -across, 1e-14);

    Ray capRay{Vec3{1, 1, 1} + 0.5 * across - 5 * axis, axis};  // along the axis, 0.5 off it
    ASSERT_TRUE(intersect(cylinder, capRay, 0, inf, hit));
    EXPECT_NEAR(hit.t, 5, 1e-14);
    EXPECT_EQ(hit.part, Cylinder::startCap);
    expectNear(normalAt(cylinder, capRay.at(hit.t), hit), -axis, 1e-15);

    Ray outside{Vec3{1, 1, 1} + 1.5 * across - 5 * axis, axis};
    EXPECT_FALSE(intersect(cylinder, outside, 0, inf, hit));
}

TEST(CylinderBounds, EncloseTheCapRims) {
    Aabb box = bounds(capped);
    expectNear(box.lo, {-1, -1, 0}, 1e-15);
    expectNear(box.hi, {1, 1, 2}, 1e-15);

    // Axis (1,1,1)/sqrt(3): each rim reaches r sqrt(1 - 1/3) along every world axis.
    Aabb oblique = bounds(Cylinder{{1, 1, 1}, {3, 3, 3}, 1, true});
    double reach = std::sqrt(2.0 / 3.0);
    expectNear(oblique.lo, Vec3{1, 1, 1} - Vec3{reach, reach, reach}, 1e-14);
    expectNear(oblique.hi, Vec3{3, 3, 3} + Vec3{reach, reach, reach}, 1e-14);
}

}  // namespace
}  // namespace raycast
