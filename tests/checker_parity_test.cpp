// The checker's parity of its cell count (scene/texture.h, oddCells) against the std::fmod it
// replaces, on whole numbers of every size, fractions, zeros, subnormals, infinities and NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "scene/texture.h"

namespace raycast {
namespace {

TEST(CheckerParity, AsFmodForEveryKindOfDouble) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double max = std::numeric_limits<double>::max(), tiny = std::numeric_limits<double>::denorm_min();
    std::vector<double> values = {0.0,   -0.0, 1,    -1,    2,      -2,    3,    -3,   0.5, -0.5, 1.5, -2.5,
                                  0x1p52, 0x1p52 + 1, -0x1p52 - 1, 0x1p53, 0x1p53 + 2, 0x1p60, max, -max,
                                  tiny,  -tiny, 1e-310, 2e-310, inf, -inf, std::numeric_limits<double>::quiet_NaN()};
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 10000; ++i) {
        const double x = u(rng);
        values.push_back(x);
        values.push_back(std::floor(x));
        values.push_back(std::floor(x) + std::floor(x / 3) + std::floor(-x / 7));  // a count as the checker sums it
    }
    for (double x : values) EXPECT_EQ(oddCells(x), std::fmod(x, 2.0) != 0) << x;
}

}  // namespace
}  // namespace raycast
