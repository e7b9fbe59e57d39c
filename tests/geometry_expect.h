// Helpers shared by the geometry tests (plane, sphere, cylinder, triangle, quadric).
#pragma once

#include <gtest/gtest.h>

#include <limits>

#include "core/vec.h"

namespace raycast::test {

constexpr double inf = std::numeric_limits<double>::infinity();

// Component-wise EXPECT_NEAR, for normals and points computed in floating point.
inline void expectNear(const Vec3& actual, const Vec3& expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

}  // namespace raycast::test
