// The BVH must answer exactly what a brute-force loop over every primitive answers.
#include <gtest/gtest.h>

#include <random>

#include "accel/bvh.h"
#include "sphere_set.h"

namespace raycast {
namespace {

TEST(Bvh, NearestHitMatchesBruteForce) {
    const SphereSet s = randomSpheres(3000, 30, 1.5, 1);
    const Bvh bvh(s.boxes);
    std::mt19937 rng(2);
    int hits = 0;
    for (int r = 0; r < 4000; ++r) {
        const Ray ray = randomRay(rng, 30);
        int expected;
        const double tExpected = bruteNearest(s, ray, INFINITY, expected);
        double tMax = INFINITY;
        int got = -1;
        bvh.intersect(ray, 0, tMax, [&](std::uint32_t prim, double& tFar) {
            SurfaceHit h;
            if (!intersect(s.spheres[prim], ray, 0, tFar, h)) return false;
            tFar = h.t;
            got = static_cast<int>(prim);
            return true;
        });
        ASSERT_EQ(got, expected) << "ray " << r;
        if (expected >= 0) { EXPECT_EQ(tMax, tExpected); ++hits; }
    }
    EXPECT_GT(hits, 500);  // the test exercises real hits, not only misses
}

TEST(Bvh, OcclusionMatchesBruteForceWithinSegment) {
    const SphereSet s = randomSpheres(3000, 25, 1.0, 3);
    const Bvh bvh(s.boxes);
    expectOcclusionMatchesBruteForce(bvh, s, 25);
}

TEST(Bvh, EveryPrimitiveAppearsOnceAndLeavesAreSmall) {
    const SphereSet s = randomSpheres(10000, 100, 1.0, 5);
    const Bvh bvh(s.boxes);
    std::vector<int> seen(s.boxes.size(), 0);
    for (const BvhNode& node : bvh.nodes()) {
        if (node.count == 0) continue;
        EXPECT_LE(node.count, static_cast<std::uint32_t>(Bvh::maxLeafSize));
        for (std::uint32_t k = 0; k < node.count; ++k) ++seen[bvh.primitives()[node.offset + k]];
    }
    for (int count : seen) ASSERT_EQ(count, 1);
}

TEST(Bvh, NodesEncloseTheirPrimitives) {
    const SphereSet s = randomSpheres(500, 1e4, 10, 6);  // large coordinates: float rounding must stay outward
    const Bvh bvh(s.boxes);
    for (const BvhNode& node : bvh.nodes()) {
        if (node.count == 0) continue;
        for (std::uint32_t k = 0; k < node.count; ++k) {
            const Aabb& b = s.boxes[bvh.primitives()[node.offset + k]];
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(node.lo[a], b.lo[a]);
                EXPECT_GE(node.hi[a], b.hi[a]);
            }
        }
    }
}

TEST(Bvh, CoincidentPrimitivesStillBuildAndAreFound) {
    std::vector<Aabb> boxes(1000, Aabb{{-1, -1, -1}, {1, 1, 1}});
    const Bvh bvh(boxes);
    int tested = 0;
    double tMax = INFINITY;
    bvh.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t, double&) { ++tested; return false; });
    EXPECT_EQ(tested, 1000);
}

TEST(Bvh, EmptyInputNeverHits) {
    const Bvh bvh(std::span<const Aabb>{});
    double tMax = INFINITY;
    EXPECT_FALSE(bvh.intersect(Ray{{0, 0, 0}, {0, 0, 1}}, 0, tMax, [](std::uint32_t, double&) { return true; }));
    EXPECT_FALSE(bvh.occluded(Ray{{0, 0, 0}, {0, 0, 1}}, 0, 1, [](std::uint32_t) { return true; }));
}

TEST(Bvh, AxisAlignedRaysThroughBoxFacesHit) {
    // Zero direction components must not turn the slab test into NaN.
    std::vector<Aabb> boxes{Aabb{{0, 0, 0}, {1, 1, 1}}};
    const Bvh bvh(boxes);
    for (const Ray& ray : {Ray{{0.5, 0.5, -3}, {0, 0, 1}}, Ray{{0, 0.5, -3}, {0, 0, 1}}, Ray{{1, 1, -3}, {0, 0, 1}}}) {
        bool reached = false;
        bvh.occluded(ray, 0, 10, [&](std::uint32_t) { reached = true; return true; });
        EXPECT_TRUE(reached);
    }
}

}  // namespace
}  // namespace raycast
