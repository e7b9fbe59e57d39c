// The Box block (docs/scene-format.md, "Box").
#include <fmt/format.h>

#include "scene/block_checks.h"
#include "scene/shape_block.h"

namespace raycast {

Box readBoxBlock(ShapeBlock& block) {
    BlockReader& r = block.keys;
    auto lo = r.vec3("Min");
    auto hi = r.vec3("Max");
    block.finish();
    Box box{r.require(lo, "Min"), r.require(hi, "Max")};
    for (int axis = 0; axis < 3; ++axis)
        if (!(box.lo[axis] < box.hi[axis]))
            r.fail("Max", fmt::format("'Max' must exceed 'Min' on every axis ({}: {} <= {})", "xyz"[axis],
                                      box.hi[axis], box.lo[axis]));
    return box;
}

}  // namespace raycast
