// The packets' plane test (accel/plane_packet.h) against the single-ray one
// (geometry/plane.cpp): each lane's answer and t must be the scalar test's, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "accel/plane_packet.h"

namespace raycast {
namespace {

// Rays of many kinds against the plane: from above and below, towards it and away, parallel,
// starting on it, with zero direction components, over intervals that hold the crossing or not;
// each packet with a random set of lanes, the others left as garbage the test must not read.
void expectSingleRayAnswers(const Plane& plane, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> coordinate(-20, 20), unit(-1, 1), length(0.1, 40);
    std::uniform_int_distribution<int> kind(0, 9);
    const double tMins[] = {0.0, 1e-9, -1.0, 0.5};
    int crossings = 0;
    for (int packet = 0; packet < 4000; ++packet) {
        Ray rays[8];
        double tMax[8];
        for (int i = 0; i < 8; ++i) {
            Vec3 origin{coordinate(rng), coordinate(rng), coordinate(rng)};
            Vec3 dir{unit(rng), unit(rng), unit(rng)};
            switch (kind(rng)) {
                case 0: origin = origin - (dot(plane.normal, origin) + plane.distance) * plane.normal; break;  // on it
                case 1: dir = dir - dot(plane.normal, dir) * plane.normal; break;                            // parallel
                case 2: dir.x = 0; break;
                case 3: dir = {0, dir.y, 0}; break;
                case 4: dir.y = 0; break;  // the floor's denominator exactly 0
                default: break;
            }
            rays[i] = {origin, normalize(dir)};
            tMax[i] = kind(rng) == 0 ? INFINITY : length(rng);
        }
        const unsigned in = static_cast<unsigned>(rng() & 255u) | 1u << (packet % 8);
        const double tMin = tMins[packet % 4];
        double t[8];
        std::fill_n(t, 8, -7.0);
        const unsigned found = plane_packet::crossings(plane, rays, in, tMin, tMax, t);
        EXPECT_EQ(found & ~in, 0u);
        for (int i = 0; i < 8; ++i) {
            if (!(in >> i & 1)) {
                EXPECT_EQ(t[i], -7.0) << "lane " << i << " is not in the packet";
                continue;
            }
            SurfaceHit hit;
            const bool single = intersect(plane, rays[i], tMin, tMax[i], hit);
            ASSERT_EQ(single, (found >> i & 1) != 0) << "packet " << packet << " lane " << i;
            if (single) {
                ++crossings;
                EXPECT_EQ(std::bit_cast<std::uint64_t>(hit.t), std::bit_cast<std::uint64_t>(t[i]))
                    << "packet " << packet << " lane " << i << ": " << hit.t << " against " << t[i];
            }
        }
    }
    EXPECT_GT(crossings, 1000);  // the rays do cross it
}

TEST(PlanePacket, GivesTheSingleRayTestsAnswersToTheBit) {
    expectSingleRayAnswers({{0, 1, 0}, 0}, 1);  // the notes-style floor
    expectSingleRayAnswers({normalize(Vec3{0.3, 0.8, -0.52}), 1.7}, 2);
    expectSingleRayAnswers({normalize(Vec3{-1e-3, 1, 3}), -4.25}, 3);
}

TEST(PlanePacket, AnEmptyPacketHasNoCrossings) {
    const Ray rays[8] = {};
    const double tMax[8] = {};
    double t[8];
    EXPECT_EQ(plane_packet::crossings({{0, 1, 0}, 0}, rays, 0, 0.0, tMax, t), 0u);
}

}  // namespace
}  // namespace raycast
