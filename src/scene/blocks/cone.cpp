// The Cone block (docs/scene-format.md, "Cone").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Cone readConeBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto start = r.vec3("Start");
    auto end = r.vec3("End");
    auto startRadius = r.number("StartRadius");
    auto endRadius = r.number("EndRadius");
    auto capped = r.boolean("Capped");
    block.finish();
    Cone cone{r.require(start, "Start"), r.require(end, "End"), r.require(startRadius, "StartRadius"),
              r.require(endRadius, "EndRadius"), capped.value_or(true)};
    if (cone.start == cone.end) r.fail("End", "'End' must differ from 'Start'");
    checkNonNegative(r, "StartRadius", cone.startRadius);
    checkNonNegative(r, "EndRadius", cone.endRadius);
    if (cone.startRadius == 0 && cone.endRadius == 0)
        r.fail("EndRadius", "'StartRadius' and 'EndRadius' must not both be 0");
    return cone;
}

}  // namespace raycast
