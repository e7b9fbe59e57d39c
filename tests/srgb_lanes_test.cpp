// encode8Bit's sRGB codes eight at a time (src/image/srgb.cpp, AVX2) against the table's code of
// one value at a time (srgb8FromLinear, itself checked against the curve in image_test.cpp): the
// same byte for every float, whatever the run's length and where in it the value falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "image/srgb.h"

namespace raycast {
namespace {

// Every value of `values` encoded in runs of 1 to 40 floats starting at each offset mod 8, so
// each value meets both the eight-lane loop (at every lane) and the one-by-one tail.
void expectSameCodesAsOneByOne(const std::vector<float>& values) {
    std::vector<std::uint8_t> out(values.size());
    for (std::size_t run = 1; run <= 40; run += 3) {
        for (std::size_t at = 0; at < values.size(); at += run) {
            const std::size_t n = std::min(run, values.size() - at);
            encode8Bit(values.data() + at, out.data() + at, n, Encoding::Srgb);
        }
        for (std::size_t i = 0; i < values.size(); ++i)
            ASSERT_EQ(out[i], srgb8FromLinear(values[i]))
                << "x = " << values[i] << " (bits " << std::bit_cast<std::uint32_t>(values[i]) << "), run " << run;
    }
}

TEST(SrgbLanes, EveryFloatPatternStrideHasTheOneByOneCode) {
    // Bit patterns across all 2^32 (a stride of 4099, odd and prime: every low bit pattern occurs),
    // so positive and negative values, subnormals, infinities and NaNs of both signs.
    std::vector<float> values;
    for (std::uint64_t bits = 0; bits < (std::uint64_t{1} << 32); bits += 4099)
        values.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
    expectSameCodesAsOneByOne(values);
}

TEST(SrgbLanes, ValuesAtEveryCodeThresholdHaveTheOneByOneCode) {
    // The floats at, just below and just above each code's threshold, where a wrong comparison
    // of the bucket's offset would show, and the clip's ends.
    const std::array<float, 256> threshold = srgbCodeThresholds();
    std::vector<float> values{0.0f,  -0.0f, 1.0f, std::nextafter(1.0f, 0.0f), 1.5f,
                              std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                              std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
                              std::numeric_limits<float>::denorm_min(), 0x1p-13f, std::nextafter(0x1p-13f, 0.0f)};
    for (int k = 1; k < 256; ++k) {
        float x = threshold[k];
        for (int step = 0; step < 3; ++step) x = std::nextafter(x, 0.0f);
        for (int step = 0; step < 7; ++step, x = std::nextafter(x, 2.0f)) values.push_back(x);
    }
    std::mt19937 random(14);
    std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
    for (int i = 0; i < 100000; ++i) values.push_back(unit(random));
    expectSameCodesAsOneByOne(values);
}

}  // namespace
}  // namespace raycast
