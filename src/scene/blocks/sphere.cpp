// The Sphere block (docs/scene-format.md, "Sphere").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Sphere readSphereBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto centre = r.vec3("Center");
    auto radius = r.number("Radius");
    block.finish();
    Sphere sphere{r.require(centre, "Center"), r.require(radius, "Radius")};
    checkPositive(r, "Radius", sphere.radius);
    return sphere;
}

}  // namespace raycast
