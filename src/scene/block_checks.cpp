#include "scene/block_checks.h"

#include <fmt/format.h>

namespace raycast {

std::optional<UnitAndLength> unitVector(const Vec3& v) {
    double scale = maxComponent(abs(v));
    if (!(scale > 0)) return std::nullopt;
    Vec3 scaled{v.x / scale, v.y / scale, v.z / scale};
    double scaledLength = length(scaled);
    return UnitAndLength{scaled / scaledLength, scale * scaledLength};
}

std::string formatVec(const Vec3& v) { return fmt::format("{}, {}, {}", v.x, v.y, v.z); }

void checkPositive(const BlockReader& r, std::string_view key, double value) {
    if (!(value > 0)) r.fail(key, fmt::format("'{}' must be positive, found {}", key, value));
}

void checkAtMost(const BlockReader& r, std::string_view key, int value, int limit, std::string_view name) {
    if (value > limit) r.fail(key, fmt::format("'{}' must be at most {} ({}), found {}", key, limit, name, value));
}

void checkNonNegative(const BlockReader& r, std::string_view key, double value) {
    if (value < 0) r.fail(key, fmt::format("'{}' must not be negative, found {}", key, value));
}

void checkNonNegative(const BlockReader& r, std::string_view key, const Colour& c) {
    if (c.x < 0 || c.y < 0 || c.z < 0)
        r.fail(key, fmt::format("'{}' must not be negative, found {}", key, formatVec(c)));
}

void checkBounds(const BlockReader& r, const Vec3& boundsMin, const Vec3& boundsMax) {
    for (int axis = 0; axis < 3; ++axis)
        if (boundsMin[axis] > boundsMax[axis])
            r.fail("BoundsMin", fmt::format("'BoundsMin' must not exceed 'BoundsMax' ({}: {} > {})", "xyz"[axis],
                                            boundsMin[axis], boundsMax[axis]));
}

}  // namespace raycast
