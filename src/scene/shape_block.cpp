#include "scene/shape_block.h"

#include <fmt/format.h>

#include "scene/block_checks.h"

namespace raycast {

void ShapeBlock::finish() {
    materialId = keys.integer("Material.Id");
    if (materialId) materialAt = keys.positionOf("Material.Id");
    const auto scale = keys.scalarOrVec3("Scale");
    const auto rotate = keys.vec3("Rotate");
    const auto translate = keys.vec3("Translate");
    keys.finish();
    if (!scale && !rotate && !translate) return;  // worldFromObject stays the identity, without its trigonometry
    const Vec3 s = scale.value_or(Vec3{1, 1, 1});
    if (s.x == 0 || s.y == 0 || s.z == 0)
        keys.fail("Scale", fmt::format("'Scale' must not be zero, found {}", formatVec(s)));
    worldFromObject = scaleRotateTranslate(s, rotate.value_or(Vec3{}), translate.value_or(Vec3{}));
}

}  // namespace raycast
