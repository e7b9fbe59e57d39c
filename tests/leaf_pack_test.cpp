// The scene BVH's leaf pre-test (accel/leaf_pack.h) must never reject an object that its
// double-precision test hits: rays grazing spheres within a few double ulps of tangency, at
// scales from 1e-6 to 1e6 and far from the origin, must all stay candidates; and it must still
// reject most of what a ray passes far from.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "accel/leaf_pack.h"
#include "geometry/sphere.h"

namespace raycast {
namespace {

Vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n(0, 1);
    for (;;) {
        const Vec3 v{n(rng), n(rng), n(rng)};
        if (lengthSquared(v) > 1e-6) return normalize(v);
    }
}

TEST(LeafPack, NeverRejectsASphereTheDoubleTestHits) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    int hits = 0;
    for (int i = 0; i < 200000; ++i) {
        const double scale = std::pow(10.0, -6 + 12 * u(rng));
        const double radius = scale * std::pow(10.0, -4 * u(rng));
        const Vec3 centre = scale * std::pow(10.0, 3 * u(rng)) * randomUnit(rng);
        const Vec3 dir = (0.01 + 100 * u(rng)) * randomUnit(rng);
        // A point at distance radius * (1 + e) from the centre, perpendicular to the ray.
        Vec3 side = randomUnit(rng);
        side = normalize(side - (dot(side, dir) / lengthSquared(dir)) * dir);
        const double e = (u(rng) - 0.5) * std::pow(10.0, -16 + 10 * u(rng));
        const Vec3 tangent = centre + radius * (1 + e) * side;
        const Ray ray{tangent - (0.1 + 1e3 * u(rng)) * scale / length(dir) * dir, dir};
        const Sphere sphere{centre, radius};
        SurfaceHit hit;
        if (!intersect(sphere, ray, 0, INFINITY, hit)) continue;
        ++hits;
        LeafPack pack;
        pack.set(0, boundingBall(sphere));
        pack.set(1, ballAround(bounds(sphere)));
        ASSERT_EQ(PackRay(ray).candidates(pack, 2), 3u) << "sphere " << i;
    }
    EXPECT_GT(hits, 50000);
}

TEST(LeafPack, RejectsBallsFarFromTheLine) {
    LeafPack pack;
    pack.set(0, {{0, 0, 10}, 1});      // on the line
    pack.set(1, {{0, 2, 10}, 1});      // beside it
    pack.set(2, {{0, 1.5, -10}, 2});   // behind the origin: the line, not the ray, is tested
    pack.set(3, {{1e30, 0, 0}, 1});    // beyond float's reach: always a candidate
    const PackRay ray(Ray{{0, 0, 0}, {0, 0, 1}});
    EXPECT_EQ(ray.candidates(pack, 4), 0b1101u);
    EXPECT_EQ(ray.candidates(pack, 2), 0b01u);  // lanes past the count never are
    // A direction float cannot square keeps every lane.
    EXPECT_EQ(PackRay(Ray{{0, 0, 0}, {0, 0, 1e-40}}).candidates(pack, 4), 0b1111u);
}

}  // namespace
}  // namespace raycast
