// The Cylinder block (docs/scene-format.md, "Cylinder").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Cylinder readCylinderBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto start = r.vec3("Start");
    auto end = r.vec3("End");
    auto radius = r.number("Radius");
    auto capped = r.boolean("Capped");
    block.finish();
    Cylinder cylinder{r.require(start, "Start"), r.require(end, "End"), r.require(radius, "Radius"),
                      capped.value_or(true)};
    if (cylinder.start == cylinder.end) r.fail("End", "'End' must differ from 'Start'");
    checkPositive(r, "Radius", cylinder.radius);
    return cylinder;
}

}  // namespace raycast
