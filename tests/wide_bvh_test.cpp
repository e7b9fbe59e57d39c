// The 8-wide BVH (the binary one collapsed) must reach every item a brute-force loop reaches:
// along a ray, every item whose box the ray enters before the caller's tMax; at a point, every
// item whose box holds it. Items live in groups of four, laid out in slots().
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "accel/wide_bvh.h"

namespace raycast {
namespace {

std::vector<Aabb> randomBoxes(int n, double spread, double size, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-spread, spread), half(0.1 * size, size);
    std::vector<Aabb> boxes;
    for (int i = 0; i < n; ++i) {
        const Vec3 c{pos(rng), pos(rng), pos(rng)}, h{half(rng), half(rng), half(rng)};
        boxes.push_back({c - h, c + h});
    }
    return boxes;
}

// The items (binary primitives) of the groups that `visit` reports.
template <class Visit>
std::vector<std::uint32_t> itemsOf(const WideBvh& bvh, Visit&& visit) {
    std::vector<std::uint32_t> items;
    visit([&](std::uint32_t g) {
        for (std::uint32_t lane = 0; lane < WideBvh::groupSize; ++lane)
            if (bvh.slots()[WideBvh::groupSize * g + lane] != WideBvh::noItem)
                items.push_back(bvh.slots()[WideBvh::groupSize * g + lane]);
    });
    std::sort(items.begin(), items.end());
    return items;
}

TEST(WideBvh, SlotsHoldEveryItemOnce) {
    const auto boxes = randomBoxes(5000, 50, 3, 1);
    const WideBvh bvh{Bvh(boxes)};
    std::vector<int> seen(boxes.size(), 0);
    for (std::uint32_t item : bvh.slots())
        if (item != WideBvh::noItem) ++seen[item];
    for (int count : seen) ASSERT_EQ(count, 1);
    EXPECT_EQ(bvh.slots().size(), WideBvh::groupSize * bvh.groupCount());
}

TEST(WideBvh, GatherReachesEveryBoxTheRayEntersBeforeItsEnd) {
    const auto boxes = randomBoxes(4000, 30, 3, 2);  // heavily overlapping, like a blob's supports
    const WideBvh bvh{Bvh(boxes)};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(-60, 60), dir(-1, 1), len(5, 80);
    std::size_t reached = 0;
    for (int r = 0; r < 2000; ++r) {
        const Ray ray{{pos(rng), pos(rng), pos(rng)}, normalize(Vec3{dir(rng), dir(rng), dir(rng)})};
        const double end = len(rng);
        double tMax = end;
        const auto got = itemsOf(bvh, [&](auto&& add) { bvh.gather(ray, 0, tMax, [&](std::uint32_t g, double&) { add(g); }); });
        for (std::uint32_t i = 0; i < boxes.size(); ++i) {
            double t0 = 0, t1 = end;
            if (!clipToBox(boxes[i], ray, t0, t1)) continue;
            ASSERT_TRUE(std::binary_search(got.begin(), got.end(), i)) << "ray " << r << " box " << i;
            ++reached;
        }
    }
    EXPECT_GT(reached, 2000u);
}

TEST(WideBvh, GatherVisitsNearestFirstAndSkipsBoxesBeyondALoweredEnd) {
    // Boxes in a row along z: lowering tMax at the first group visited must cut off the rest.
    std::vector<Aabb> boxes;
    for (int k = 0; k < 200; ++k) boxes.push_back({{-1, -1, 3.0 * k}, {1, 1, 3.0 * k + 2}});
    const WideBvh bvh{Bvh(boxes)};
    double tMax = INFINITY;
    std::vector<std::uint32_t> visited;
    bvh.gather(Ray{{0, 0, -10}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t g, double& tFar) {
        visited.push_back(g);
        tFar = 10;  // the ray's end is now z = 0, inside the first box
    });
    ASSERT_FALSE(visited.empty());
    for (std::uint32_t g : visited)
        for (std::uint32_t lane = 0; lane < WideBvh::groupSize; ++lane) {
            const std::uint32_t item = bvh.slots()[WideBvh::groupSize * g + lane];
            if (item != WideBvh::noItem) {
                EXPECT_LT(boxes[item].lo.z, 3.0 * Bvh::maxLeafSize) << item;  // only the first leaf's boxes
            }
        }
}

TEST(WideBvh, PointQueryReachesEveryBoxHoldingThePoint) {
    const auto boxes = randomBoxes(4000, 1e3, 80, 4);  // large coordinates: float rounding must stay outward
    const WideBvh bvh{Bvh(boxes)};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> pos(-1e3, 1e3);
    std::size_t reached = 0;
    for (int r = 0; r < 2000; ++r) {
        // Half the points lie on a box's corner, the hardest case for the float test.
        Vec3 p{pos(rng), pos(rng), pos(rng)};
        if (r % 2) p = boxes[static_cast<std::size_t>(r) % boxes.size()].hi;
        const auto got = itemsOf(bvh, [&](auto&& add) { bvh.forEachAt(p, add); });
        for (std::uint32_t i = 0; i < boxes.size(); ++i) {
            const Aabb& b = boxes[i];
            if (!(b.lo.x <= p.x && p.x <= b.hi.x && b.lo.y <= p.y && p.y <= b.hi.y && b.lo.z <= p.z && p.z <= b.hi.z)) continue;
            ASSERT_TRUE(std::binary_search(got.begin(), got.end(), i)) << "point " << r << " box " << i;
            ++reached;
        }
    }
    EXPECT_GT(reached, 1000u);
}

TEST(WideBvh, EmptyAndSingleItemTrees) {
    const WideBvh empty{Bvh(std::span<const Aabb>{})};
    EXPECT_TRUE(empty.empty());
    double tMax = INFINITY;
    empty.gather(Ray{{0, 0, 0}, {0, 0, 1}}, 0, tMax, [](std::uint32_t, double&) { FAIL(); });
    empty.forEachAt({0, 0, 0}, [](std::uint32_t) { FAIL(); });
    const std::vector<Aabb> one{Aabb{{0, 0, 0}, {1, 1, 1}}};
    const WideBvh single{Bvh(one)};
    int found = 0;
    single.gather(Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t, double&) { ++found; });  // along a face's normal
    single.gather(Ray{{0, 0.5, -3}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t, double&) { ++found; });    // in a face's plane
    single.forEachAt({1, 1, 1}, [&](std::uint32_t) { ++found; });
    EXPECT_EQ(found, 3);
}

}  // namespace
}  // namespace raycast
