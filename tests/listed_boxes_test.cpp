// The slab test of the listed boxes (accel/listed_boxes.h), against an exact one: boxes of
// whole coordinates and rays of whole origins and power-of-two direction components (zeros of
// both signs among them), whose quotients are all exact in double, so that the lanes' answer
// and entry distance must be the exact ones; rays that run in a face of a box, heading in, meet it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "accel/listed_slabs.h"
#include "core/aabb.h"

namespace raycast {
namespace {

// Whether the ray meets [lo, hi] within [tMin, tMax] (closed), and where it enters, as the
// test documents it: a zero direction component is 2^-1000 of its sign (the ray runs in a face
// or beside it, moving across it too slowly to matter), and every axis narrows the range by the
// slab's quotients, exact here.
bool exactlyMeets(const Vec3& lo, const Vec3& hi, const Ray& ray, double tMin, double tMax, double& entry) {
    double t0 = tMin, t1 = tMax;
    for (int a = 0; a < 3; ++a) {
        const double d = ray.dir[a] == 0 ? std::copysign(0x1p-1000, ray.dir[a]) : ray.dir[a];
        const double u = (lo[a] - ray.origin[a]) / d, v = (hi[a] - ray.origin[a]) / d;
        t0 = std::max(t0, std::min(u, v));
        t1 = std::min(t1, std::max(u, v));
    }
    entry = t0;
    return t0 <= t1;
}

Vec3 boxLo(const ListedBoxes& boxes, unsigned i) { return {boxes.lo[0][i], boxes.lo[1][i], boxes.lo[2][i]}; }
Vec3 boxHi(const ListedBoxes& boxes, unsigned i) { return {boxes.hi[0][i], boxes.hi[1][i], boxes.hi[2][i]}; }

ListedBoxes randomBoxes(unsigned count, std::mt19937& rng) {
    std::uniform_int_distribution<int> corner(-8, 4), size(0, 10);
    ListedBoxes boxes;
    for (unsigned i = 0; i < count; ++i) {
        Aabb box;
        for (int a = 0; a < 3; ++a) {
            box.lo[a] = corner(rng);
            box.hi[a] = box.lo[a] + size(rng);  // flat boxes among them
        }
        boxes.push(box, i);
    }
    return boxes;
}

void expectExact(const ListedBoxes& boxes, const Ray& ray, double tMin, double tMax) {
    double entry[ListedBoxes::most];
    const unsigned met = meetsListed(boxes, ray, tMin, tMax, entry);
    ASSERT_EQ(met, meetsListed(boxes, ray, tMin, tMax, nullptr));
    ASSERT_EQ(met >> boxes.count, 0u);
    for (unsigned i = 0; i < boxes.count; ++i) {
        double exactEntry = 0;
        const bool meets = exactlyMeets(boxLo(boxes, i), boxHi(boxes, i), ray, tMin, tMax, exactEntry);
        ASSERT_EQ((met >> i & 1) != 0, meets) << "box " << i << " of " << boxes.count;
        if (meets) {
            ASSERT_EQ(entry[i], exactEntry) << "box " << i << " of " << boxes.count;
        }
    }
}

TEST(ListedBoxes, AnswersAsAnExactSlabTest) {
    std::mt19937 rng(15);
    std::uniform_int_distribution<int> coordinate(-9, 9), pick(0, 8);
    const double components[] = {-2, -1, -0.5, -0.0, 0.0, 0.25, 0.5, 1, 4};
    int met = 0, missed = 0;
    for (int round = 0; round < 20000; ++round) {
        const ListedBoxes boxes = randomBoxes(1 + round % ListedBoxes::most, rng);
        const Ray ray{{double(coordinate(rng)), double(coordinate(rng)), double(coordinate(rng))},
                      {components[pick(rng)], components[pick(rng)], components[pick(rng)]}};
        const double tMin = round % 3 == 0 ? 0.0 : 1.0, tMax = round % 5 == 0 ? 6.0 : INFINITY;
        expectExact(boxes, ray, tMin, tMax);
        const unsigned answer = meetsListed(boxes, ray, tMin, tMax, nullptr);
        met += __builtin_popcount(answer);
        missed += static_cast<int>(boxes.count) - __builtin_popcount(answer);
    }
    EXPECT_GT(met, 5000);  // both answers are well represented (8,853 and 161,147)
    EXPECT_GT(missed, 5000);
}

// Rays along a face, edge or corner of a box, with the components across it zero, of the sign
// that heads into the box: (bound - origin) * (1 / 0) would be 0 * infinity, a NaN, and the box
// missed. Of the other sign they head out of it, by 2^-1000 a unit of t, and miss it.
TEST(ListedBoxes, RaysInABoxFaceMeetIt) {
    ListedBoxes boxes;
    for (unsigned i = 0; i < 6; ++i) boxes.push({Vec3{-1.0 - i, -1.0 - i, -1.0 - i}, Vec3{2.0 + i, 2.0 + i, 2.0 + i}}, i);
    int inward = 0;
    for (unsigned i = 0; i < boxes.count; ++i)
        for (int along = 0; along < 3; ++along)
            for (const double zero : {0.0, -0.0})
                for (const bool atLo : {true, false}) {
                    // Origin before the box along `along`, on bound planes across it.
                    Vec3 origin, dir{zero, zero, zero};
                    for (int a = 0; a < 3; ++a) origin[a] = atLo ? boxes.lo[a][i] : boxes.hi[a][i];
                    origin[along] = -20;
                    dir[along] = 1;
                    expectExact(boxes, {origin, dir}, 0.0, INFINITY);
                    if (atLo != !std::signbit(zero)) continue;
                    double entry[ListedBoxes::most];
                    ASSERT_TRUE(meetsListed(boxes, {origin, dir}, 0.0, INFINITY, entry) >> i & 1);
                    ASSERT_EQ(entry[i], boxes.lo[along][i] + 20);
                    ++inward;
                }
    EXPECT_EQ(inward, 36);
}

TEST(ListedBoxes, RaysNotFiniteMeetEveryBoxAtTheStart) {
    std::mt19937 rng(3);
    const ListedBoxes boxes = randomBoxes(11, rng);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const Ray& ray : {Ray{{nan, 0, 0}, {1, 0, 0}}, Ray{{0, 0, 0}, {0, INFINITY, 0}}}) {
        double entry[ListedBoxes::most];
        ASSERT_EQ(meetsListed(boxes, ray, 0.5, 3.0, entry), (1u << 11) - 1);
        for (unsigned i = 0; i < 11; ++i) ASSERT_EQ(entry[i], 0.5);
    }
}

}  // namespace
}  // namespace raycast
