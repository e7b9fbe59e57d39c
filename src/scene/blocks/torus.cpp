// The Torus block (docs/scene-format.md, "Torus").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Torus readTorusBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto centre = r.vec3("Center");
    auto axis = r.vec3("Axis");
    auto major = r.number("MajorRadius");
    auto minor = r.number("MinorRadius");
    block.finish();
    auto unit = unitVector(axis.value_or(Vec3{0, 1, 0}));
    if (!unit) r.fail("Axis", "'Axis' must not be zero-length");
    Torus torus{r.require(centre, "Center"), unit->unit, r.require(major, "MajorRadius"),
                r.require(minor, "MinorRadius")};
    checkPositive(r, "MajorRadius", torus.majorRadius);
    checkPositive(r, "MinorRadius", torus.minorRadius);
    return torus;
}

}  // namespace raycast
