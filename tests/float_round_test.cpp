// core/float_round.h: nextUp against std::nextafter on a large sample of float bit patterns
// (every sign, exponent and the mantissas next to each binade's ends), and upperFloat against
// its definition, the least float not below t.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "core/float_round.h"

namespace raycast {
namespace {

// Whether nextUp(f) is bit for bit std::nextafter(f, INFINITY); f not NaN and below +infinity.
void expectNextUp(float f) {
    const float expected = std::nextafter(f, INFINITY);
    ASSERT_EQ(std::bit_cast<std::uint32_t>(nextUp(f)), std::bit_cast<std::uint32_t>(expected))
        << "f = " << f << " (bits " << std::hex << std::bit_cast<std::uint32_t>(f) << ")";
}

TEST(FloatRound, NextUpIsNextafterOnEdgeCases) {
    const float special[] = {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                             FLT_MIN, -FLT_MIN, FLT_MAX, -FLT_MAX, -INFINITY, 1.0f, -1.0f, 0.5f, -0.5f};
    for (float f : special) expectNextUp(f);
    EXPECT_EQ(nextUp(FLT_MAX), INFINITY);
    EXPECT_EQ(nextUp(-INFINITY), -FLT_MAX);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(nextUp(-std::numeric_limits<float>::denorm_min())), 0x80000000u);  // -0
    EXPECT_EQ(nextUp(-0.0f), std::numeric_limits<float>::denorm_min());
}

TEST(FloatRound, NextUpIsNextafterOnEveryBinadesEnds) {
    // For both signs and every exponent (subnormals included), the 64 least and 64 largest
    // mantissas: where the step crosses into the next binade or towards zero.
    for (std::uint32_t sign = 0; sign < 2; ++sign)
        for (std::uint32_t exponent = 0; exponent < 255; ++exponent)
            for (std::uint32_t m = 0; m < 64; ++m)
                for (std::uint32_t mantissa : {m, 0x7fffffu - m}) {
                    const std::uint32_t bits = sign << 31 | exponent << 23 | mantissa;
                    expectNextUp(std::bit_cast<float>(bits));
                }
    expectNextUp(-INFINITY);
}

TEST(FloatRound, NextUpIsNextafterOnAStrideOfAllFloats) {
    // Every 997th bit pattern (a prime, so the mantissas' low bits all occur): 4.3 million floats.
    for (std::uint64_t b = 0; b < (std::uint64_t{1} << 32); b += 997) {
        const float f = std::bit_cast<float>(static_cast<std::uint32_t>(b));
        if (std::isnan(f) || f == INFINITY) continue;
        expectNextUp(f);
    }
}

// upperFloat's definition: the least float whose double value is not below t.
float upperFloatReference(double t) {
    const float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? std::nextafter(f, INFINITY) : f;
}

TEST(FloatRound, UpperFloatIsTheLeastFloatNotBelow) {
    std::mt19937_64 random(14);
    std::uniform_int_distribution<std::uint64_t> bits;
    for (int i = 0; i < 1000000; ++i) {
        const double t = std::bit_cast<double>(bits(random));
        if (std::isnan(t)) continue;
        const float up = upperFloat(t);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(up), std::bit_cast<std::uint32_t>(upperFloatReference(t))) << t;
        ASSERT_GE(static_cast<double>(up), t);
    }
    // Doubles next to floats and halfway between two: rounding to float goes either way there.
    for (float f : {0.0f, 1.0f, -1.0f, 3.5e-40f, -3.5e-40f, FLT_MAX, -FLT_MAX, 1234.5f}) {
        const double d = f;
        for (double t : {d, std::nextafter(d, INFINITY), std::nextafter(d, -INFINITY),
                         0.5 * (d + static_cast<double>(std::nextafter(f, INFINITY)))}) {
            EXPECT_EQ(std::bit_cast<std::uint32_t>(upperFloat(t)), std::bit_cast<std::uint32_t>(upperFloatReference(t))) << t;
            EXPECT_GE(static_cast<double>(upperFloat(t)), t);
        }
    }
    EXPECT_EQ(upperFloat(INFINITY), INFINITY);
    EXPECT_EQ(upperFloat(1e300), INFINITY);
    EXPECT_EQ(upperFloat(-1e300), -FLT_MAX);
    EXPECT_EQ(upperFloat(-INFINITY), -INFINITY);
}

}  // namespace
}  // namespace raycast
