// A Translate alone (core/transform.h, Transform::translation): rays and points go into the
// object's space by the unit diagonal's shortcut, which must give the general product's bits,
// zeros' signs and infinities included, so that every picture stays the same.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "core/transform.h"

namespace raycast {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The same bits, or both NaN (a NaN's payload is not kept).
void expectSame(double shortcut, double general) {
    if (std::isnan(general))
        EXPECT_TRUE(std::isnan(shortcut)) << shortcut;
    else
        EXPECT_EQ(std::bit_cast<std::uint64_t>(shortcut), std::bit_cast<std::uint64_t>(general)) << shortcut << " vs " << general;
}

void expectSame(const Vec3& shortcut, const Vec3& general) {
    for (int a = 0; a < 3; ++a) expectSame(shortcut[a], general[a]);
}

// Coordinates where a sum's rounding or a zero's sign tells the forms apart.
const std::vector<double> awkward = {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 1e-300, -1e-300, 4.9e-324, 1e300, -3.75, inf, -inf, nan};

TEST(Translation, TakenForATranslateAloneOnly) {
    EXPECT_TRUE(Transform(scaleRotateTranslate({1, 1, 1}, {0, 0, 0}, {0, 0.5, 0})).translation);
    EXPECT_TRUE(Transform(scaleRotateTranslate({1, 1, 1}, {0, 0, 0}, {-2.6, 1, 1e-9})).translation);
    EXPECT_FALSE(Transform().translation);  // the identity passes rays through untouched
    EXPECT_FALSE(Transform(scaleRotateTranslate({1, 1, 1}, {0, 30, 0}, {0, 0.5, 0})).translation);
    EXPECT_FALSE(Transform(scaleRotateTranslate({1, 2, 1}, {0, 0, 0}, {0, 0.5, 0})).translation);
    EXPECT_FALSE(Transform(scaleRotateTranslate({1, 1, 1}, {0, 360, 0}, {1, 0, 0})).translation);  // cos 2 pi rounds
}

// Every ray and point of awkward coordinates, through translations whose zeros have either sign.
TEST(Translation, RaysAndPointsGetTheGeneralProductsBits) {
    std::vector<Affine> moves;
    for (const Vec3 offset : {Vec3{0, 0.5, 0}, Vec3{-2.6, 1, 0.1}, Vec3{0, -0.0, 2}, Vec3{1e300, -1e-300, 3}}) {
        Affine a;
        a.offset = offset;
        moves.push_back(a);
    }
    Affine negativeZeros;  // the off-diagonal zeros all -0: each product's sign turns
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (r != c) negativeZeros.linear[r][c] = -0.0;
    negativeZeros.offset = {0.25, -0.0, 7};
    moves.push_back(negativeZeros);
    Affine mixed = negativeZeros;
    mixed.linear[0][2] = mixed.linear[2][1] = 0.0;
    moves.push_back(mixed);

    int checked = 0;
    for (const Affine& worldFromObject : moves) {
        const Transform t(worldFromObject);
        ASSERT_TRUE(t.translation);
        for (double x : awkward)
            for (double y : awkward)
                for (double z : awkward) {
                    const Vec3 v{x, y, z};
                    const Ray ray = t.rayToObject({v, {z, x, y}});
                    expectSame(ray.origin, t.objectFromWorld.point(v));
                    expectSame(ray.dir, t.objectFromWorld.vector({z, x, y}));
                    expectSame(t.pointToObject(v), t.objectFromWorld.point(v));
                    ++checked;
                }
    }
    EXPECT_EQ(checked, 6 * 14 * 14 * 14);
}

// Random rays of the sizes a scene has, some with zero coordinates, as the floor's rays are.
TEST(Translation, RandomRaysGetTheGeneralProductsBits) {
    const Transform t(scaleRotateTranslate({1, 1, 1}, {0, 0, 0}, {0.3, 0.5, -1.7}));
    ASSERT_TRUE(t.translation);
    std::mt19937 rng(16);
    std::uniform_real_distribution<double> u(-10, 10);
    std::bernoulli_distribution zero(0.2), negative(0.5);
    const auto coordinate = [&] { return zero(rng) ? (negative(rng) ? -0.0 : 0.0) : u(rng); };
    for (int i = 0; i < 20000; ++i) {
        const Ray world{{coordinate(), coordinate(), coordinate()}, {coordinate(), coordinate(), coordinate()}};
        const Ray local = t.rayToObject(world);
        expectSame(local.origin, t.objectFromWorld.point(world.origin));
        expectSame(local.dir, t.objectFromWorld.vector(world.dir));
    }
}

}  // namespace
}  // namespace raycast
