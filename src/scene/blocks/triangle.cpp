// The Triangle block (docs/scene-format.md, "Triangle").
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Triangle readTriangleBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto v0 = r.vec3("V0");
    auto v1 = r.vec3("V1");
    auto v2 = r.vec3("V2");
    block.finish();
    Triangle triangle{r.require(v0, "V0"), r.require(v1, "V1"), r.require(v2, "V2")};
    // Zero area relative to the edge lengths (|e1 x e2| = |e1| |e2| sin angle), so the
    // test does not depend on the scene's scale.
    auto e1 = unitVector(triangle.v1 - triangle.v0);
    auto e2 = unitVector(triangle.v2 - triangle.v0);
    if (!e1 || !e2 || length(cross(e1->unit, e2->unit)) < 1e-12)
        r.failAtBlock("triangle has zero area ('V0', 'V1' and 'V2' lie on one line)");
    return triangle;
}

}  // namespace raycast
