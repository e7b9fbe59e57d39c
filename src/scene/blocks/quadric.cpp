// The Quadric block (docs/scene-format.md, "Quadric").
#include <algorithm>

#include <fmt/format.h>

#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Quadric readQuadricBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto coefficients = r.numbers("Coefficients", 10);
    auto boundsMin = r.vec3("BoundsMin");
    auto boundsMax = r.vec3("BoundsMax");
    block.finish();
    const std::vector<double>& k = r.require(coefficients, "Coefficients");
    if (std::all_of(k.begin(), k.end(), [](double x) { return x == 0; }))
        r.fail("Coefficients", "'Coefficients' must not all be zero");
    Quadric quadric{k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8], k[9], false, Aabb{}};
    if (boundsMin.has_value() != boundsMax.has_value()) {
        std::string_view given = boundsMin ? "BoundsMin" : "BoundsMax";
        std::string_view other = boundsMin ? "BoundsMax" : "BoundsMin";
        r.fail(given, fmt::format("'{}' needs '{}' too", given, other));
    }
    if (boundsMin) {
        checkBounds(r, *boundsMin, *boundsMax);
        quadric.clipped = true;
        quadric.box = Aabb{*boundsMin, *boundsMax};
    }
    return quadric;
}

}  // namespace raycast
