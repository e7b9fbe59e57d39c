// The Implicit block (docs/scene-format.md, "Implicit"; docs/implicit-surfaces.md): f(x, y, z) = 0
// inside a box, the function compiled from its text.
#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Implicit readImplicitBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto function = r.string("Function");
    auto boundsMin = r.vec3("BoundsMin");
    auto boundsMax = r.vec3("BoundsMax");
    block.finish();
    const std::string& text = r.require(function, "Function");
    const Aabb box{r.require(boundsMin, "BoundsMin"), r.require(boundsMax, "BoundsMax")};
    checkBounds(r, box.lo, box.hi);
    SourceLocation start = r.locationOf("Function");
    start.column += 1;  // the string's first character, past the opening quote
    return Implicit{compileExpression(text, start), box};
}

}  // namespace raycast
