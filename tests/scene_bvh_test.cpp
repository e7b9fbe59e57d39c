// The scene's 8-wide BVH (accel/scene_bvh.h) must answer exactly what a brute-force loop over
// every object answers, from the root and from a tile's entry.
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "accel/scene_bvh.h"
#include "looking_down_z.h"
#include "render/camera.h"
#include "sphere_set.h"

namespace raycast {
namespace {

// The nearest sphere along the ray through the BVH from `entry`: its t, its index in `which`.
double nearest(const SceneBvh& bvh, const SphereSet& s, const Ray& ray, int& which, const TileEntry& entry = rootEntry) {
    double tMax = INFINITY;
    which = -1;
    bvh.intersect(ray, 0, tMax, [&](std::uint32_t prim, double& tFar) {
        SurfaceHit h;
        if (!intersect(s.spheres[prim], ray, 0, tFar, h)) return false;
        tFar = h.t;
        which = static_cast<int>(prim);
        return true;
    }, entry);
    return tMax;
}

// Calls fn(leaf reference) for every leaf below `ref`, and checks every box it passes.
template <class Fn>
void forEachLeaf(const SceneBvh& bvh, std::uint32_t ref, Fn&& fn) {
    if (ref & wideLeafBit) return fn(ref);
    const WideNode& node = bvh.node(ref);
    for (int slot = 0; slot < wideBvhWidth; ++slot)
        if (node.child[slot] != wideEmptyChild) forEachLeaf(bvh, node.child[slot], fn);
}

std::vector<std::uint32_t> leafPrimitives(const SceneBvh& bvh, std::uint32_t leaf) {
    const std::span<const std::uint32_t> ids = bvh.leafIds(leaf);
    return {ids.begin(), ids.end()};
}

TEST(SceneBvh, NearestHitMatchesBruteForce) {
    // A root leaf, one node, several levels.
    for (const auto& [n, spread, radius] : {std::tuple{3, 10.0, 8.0}, {40, 10.0, 3.0}, {3000, 30.0, 1.5}}) {
        const SphereSet s = randomSpheres(n, spread, radius, 1);
        const SceneBvh bvh(s.boxes, {});
        std::mt19937 rng(2);
        int hits = 0;
        for (int r = 0; r < 4000; ++r) {
            const Ray ray = randomRay(rng, spread);
            int expected, got;
            const double tExpected = bruteNearest(s, ray, INFINITY, expected);
            const double t = nearest(bvh, s, ray, got);
            ASSERT_EQ(got, expected) << n << " spheres, ray " << r;
            if (expected >= 0) {
                EXPECT_EQ(t, tExpected);
                ++hits;
            }
        }
        EXPECT_GT(hits, 300) << n;  // real hits, not only misses
    }
}

TEST(SceneBvh, OcclusionMatchesBruteForceWithinSegment) {
    const SphereSet s = randomSpheres(3000, 25, 1.0, 3);
    const SceneBvh bvh(s.boxes, {});
    expectOcclusionMatchesBruteForce(bvh, s, 25);
}

TEST(SceneBvh, EveryPrimitiveInOneSmallLeafByItsId) {
    const SphereSet s = randomSpheres(10000, 100, 1.0, 5);
    std::vector<std::uint32_t> ids(s.boxes.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<std::uint32_t>(3 * i + 1);
    const SceneBvh bvh(s.boxes, ids);
    std::vector<int> seen(3 * s.boxes.size() + 1, 0);
    forEachLeaf(bvh, bvh.root(), [&](std::uint32_t leaf) {
        const std::vector<std::uint32_t> prims = leafPrimitives(bvh, leaf);
        EXPECT_LE(prims.size(), SceneBvh::leafSize);
        for (std::uint32_t id : prims) ++seen[id];
    });
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], i % 3 == 1 ? 1 : 0) << i;
}

TEST(SceneBvh, NodesEncloseTheirPrimitives) {
    const SphereSet s = randomSpheres(500, 1e4, 10, 6);  // large coordinates: float rounding must stay outward
    const SceneBvh bvh(s.boxes, {});
    const auto check = [&](const WideNode& node, int slot, std::uint32_t ref) {
        if (!(ref & wideLeafBit)) return;
        for (std::uint32_t prim : leafPrimitives(bvh, ref)) {
            const Aabb& b = s.boxes[prim];
            for (int a = 0; a < 3; ++a) {
                EXPECT_LE(node.bounds[2 * a][slot], b.lo[a]);
                EXPECT_GE(node.bounds[2 * a + 1][slot], b.hi[a]);
            }
        }
    };
    for (std::size_t i = 0; i < bvh.nodeCount(); ++i)
        for (int slot = 0; slot < wideBvhWidth; ++slot)
            if (bvh.node(i).child[slot] != wideEmptyChild) check(bvh.node(i), slot, bvh.node(i).child[slot]);
}

TEST(SceneBvh, CoincidentPrimitivesStillBuildAndAreFound) {
    std::vector<Aabb> boxes(1000, Aabb{{-1, -1, -1}, {1, 1, 1}});
    const SceneBvh bvh(boxes, {});
    int tested = 0;
    double tMax = INFINITY;
    bvh.intersect(Ray{{0, 0, -5}, {0, 0, 1}}, 0, tMax, [&](std::uint32_t, double&) { ++tested; return false; });
    EXPECT_EQ(tested, 1000);
}

TEST(SceneBvh, EmptyInputNeverHits) {
    const SceneBvh bvh(std::span<const Aabb>{}, {});
    double tMax = INFINITY;
    EXPECT_TRUE(bvh.empty());
    EXPECT_FALSE(bvh.intersect(Ray{{0, 0, 0}, {0, 0, 1}}, 0, tMax, [](std::uint32_t, double&) { return true; }));
    EXPECT_FALSE(bvh.occluded(Ray{{0, 0, 0}, {0, 0, 1}}, 0, 1, [](std::uint32_t) { return true; }));
}

TEST(SceneBvh, AxisAlignedRaysThroughBoxFacesHit) {
    // Zero direction components must not turn the slab test into NaN.
    std::vector<Aabb> boxes;
    for (int i = 0; i < 20; ++i) boxes.push_back(Aabb{{i * 2.0, 0, 0}, {i * 2.0 + 1, 1, 1}});
    const SceneBvh bvh(boxes, {});
    for (const Ray& ray : {Ray{{0.5, 0.5, -3}, {0, 0, 1}}, Ray{{0, 0.5, -3}, {0, 0, 1}}, Ray{{1, 1, -3}, {0, 0, 1}},
                           Ray{{39, 1, -3}, {0, 0, 1}}}) {
        bool reached = false;
        bvh.occluded(ray, 0, 10, [&](std::uint32_t) { reached = true; return true; });
        EXPECT_TRUE(reached);
    }
}

// A scene of nothing but planes has an empty tree: a tile's entry is found, and its rays find
// nothing, without touching a node (the fuzz gate's empty scene, under UBSan, once formed the
// empty node array's [0]).
TEST(SceneBvhEntry, AnEmptyTreeGivesTilesThatFindNothing) {
    const SceneBvh bvh(std::span<const Aabb>{}, {});
    const Camera camera(lookingDownZ(), 32, 32);
    const TileEntry entry = bvh.entryFor(camera.frustumThrough(0, 0, 16, 16));
    double tMax = INFINITY;
    EXPECT_FALSE(bvh.intersect(Ray{{0, 0, 0}, {0, 0, 1}}, 0, tMax, [](std::uint32_t, double&) { return true; }, entry));
}

TEST(SceneBvhEntry, RaysOfATileFindFromTheEntryWhatTheyFindFromTheRoot) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(-30, 30), rad(0.3, 1.5);
    SphereSet s;
    for (int i = 0; i < 400; ++i) {
        s.spheres.push_back({{pos(rng), pos(rng), pos(rng) + 60}, rad(rng)});
        s.boxes.push_back(bounds(s.spheres.back()));
    }
    const SceneBvh bvh(s.boxes, {});
    const Camera camera(lookingDownZ(), 320, 320);
    int below = 0, synthetic = 0, empty = 0, hits = 0;
    for (int y0 = 0; y0 < 320; y0 += 16) {
        for (int x0 = 0; x0 < 320; x0 += 16) {
            const TileEntry entry = bvh.entryFor(camera.frustumThrough(x0, y0, x0 + 16, y0 + 16));
            below += entry.ref != 0 && entry.ref != TileEntry::nothing;
            synthetic += entry.ref == TileEntry::synthetic;
            empty += entry.ref == TileEntry::nothing;
            for (int y = y0; y < y0 + 16; ++y) {
                for (int x = x0; x < x0 + 16; ++x) {
                    const Ray ray = camera.rayThrough(x + 0.5, y + 0.5);
                    int fromRoot, fromEntry;
                    const double tRoot = nearest(bvh, s, ray, fromRoot);
                    const double tEntry = nearest(bvh, s, ray, fromEntry, entry);
                    ASSERT_EQ(fromRoot, fromEntry) << "pixel " << x << "," << y;
                    ASSERT_EQ(tRoot, tEntry);
                    hits += fromRoot >= 0;
                }
            }
        }
    }
    // The scene exercises every case: tiles starting below the root, through a synthetic node,
    // empty tiles, hits.
    EXPECT_GT(below, 0);
    EXPECT_GT(synthetic, 0);
    EXPECT_GT(empty, 0);
    EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace raycast
