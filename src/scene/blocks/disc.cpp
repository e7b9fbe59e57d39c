// The Disc block (docs/scene-format.md, "Disc").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Disc readDiscBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto centre = r.vec3("Center");
    auto normal = r.vec3("Normal");
    auto radius = r.number("Radius");
    auto inner = r.number("InnerRadius");
    block.finish();
    auto unit = unitVector(r.require(normal, "Normal"));
    if (!unit) r.fail("Normal", "'Normal' must not be zero-length");
    Disc disc{r.require(centre, "Center"), unit->unit, r.require(radius, "Radius"), inner.value_or(0)};
    checkPositive(r, "Radius", disc.radius);
    checkNonNegative(r, "InnerRadius", disc.innerRadius);
    if (!(disc.innerRadius < disc.radius)) r.fail("InnerRadius", "'InnerRadius' must be less than 'Radius'");
    return disc;
}

}  // namespace raycast
