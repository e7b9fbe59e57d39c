// The Plane block (docs/scene-format.md, "Plane").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Plane readPlaneBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto normal = r.vec3("Normal");
    auto distance = r.number("Distance");
    block.finish();
    auto unit = unitVector(r.require(normal, "Normal"));
    if (!unit) r.fail("Normal", "'Normal' must not be zero-length");
    // n . x + d = 0 keeps its solutions when both sides are divided by |n|.
    return Plane{unit->unit, distance.value_or(0) / unit->length};
}

}  // namespace raycast
