// Checks of values read from a block, shared by the scene builder and the object blocks'
// readers (scene/shape_block.h): each fails at the key with a message naming the rule.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/vec.h"
#include "scene/block_reader.h"

namespace raycast {

// The unit vector along v and |v|, or nullopt for a zero vector. Dividing by the largest
// component first keeps |v| from overflowing or underflowing for huge or tiny inputs; the
// division is per component because Vec3's `/` multiplies by 1/scale, which overflows for
// subnormal scales.
struct UnitAndLength {
    Vec3   unit;
    double length;
};
std::optional<UnitAndLength> unitVector(const Vec3& v);

std::string formatVec(const Vec3& v);  // "x, y, z", as the scene file writes it

void checkPositive(const BlockReader& r, std::string_view key, double value);
void checkNonNegative(const BlockReader& r, std::string_view key, double value);
void checkNonNegative(const BlockReader& r, std::string_view key, const Colour& c);
// Limits of scene/limits.h (docs/limits.md): the message names the limit.
void checkAtMost(const BlockReader& r, std::string_view key, int value, int limit, std::string_view name);
// BoundsMin <= BoundsMax on every axis.
void checkBounds(const BlockReader& r, const Vec3& boundsMin, const Vec3& boundsMax);

}  // namespace raycast
