// Random sphere clouds and rays for the BVH tests (bvh_test.cpp, scene_bvh_test.cpp), with the
// brute-force answer a BVH must reproduce.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "core/aabb.h"
#include "geometry/sphere.h"

namespace raycast {

struct SphereSet {
    std::vector<Sphere> spheres;
    std::vector<Aabb> boxes;
};

inline SphereSet randomSpheres(int n, double spread, double radius, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-spread, spread), rad(0.2 * radius, radius);
    SphereSet s;
    for (int i = 0; i < n; ++i) {
        s.spheres.push_back({{pos(rng), pos(rng), pos(rng)}, rad(rng)});
        s.boxes.push_back(bounds(s.spheres.back()));
    }
    return s;
}

inline Ray randomRay(std::mt19937& rng, double spread) {
    std::uniform_real_distribution<double> pos(-2 * spread, 2 * spread), dir(-1, 1);
    Vec3 d;
    do { d = {dir(rng), dir(rng), dir(rng)}; } while (lengthSquared(d) < 1e-3);
    return {{pos(rng), pos(rng), pos(rng)}, normalize(d)};
}

inline double bruteNearest(const SphereSet& s, const Ray& ray, double tMax, int& which) {
    which = -1;
    for (int i = 0; i < static_cast<int>(s.spheres.size()); ++i) {
        SurfaceHit h;
        if (intersect(s.spheres[i], ray, 0, tMax, h)) { tMax = h.t; which = i; }
    }
    return tMax;
}

// 4000 random segments of random length through a tree over `s` (a Bvh or a SceneBvh): its
// occlusion answer must be the brute-force one for each, and enough of them must be blocked.
template <class Tree>
void expectOcclusionMatchesBruteForce(const Tree& bvh, const SphereSet& s, double spread) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> len(1, 60);
    int blocked = 0;
    for (int r = 0; r < 4000; ++r) {
        const Ray ray = randomRay(rng, spread);
        const double tMax = len(rng);
        int which;
        const bool expected = bruteNearest(s, ray, tMax, which) < tMax;
        const bool got = bvh.occluded(ray, 0, tMax, [&](std::uint32_t prim) {
            SurfaceHit h;
            return intersect(s.spheres[prim], ray, 0, tMax, h);
        });
        ASSERT_EQ(got, expected) << "ray " << r;
        blocked += got;
    }
    EXPECT_GT(blocked, 200);
}

}  // namespace raycast
