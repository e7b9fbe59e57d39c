// The GPU's buffer layouts, checked on the CPU: they must say what the shaders read.
#include <gtest/gtest.h>

#include <cstring>

#include "gpu/scene_buffers.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

TEST(GpuLayout, RecordsFollowTheObjects) {
    const Scene scene = loadSceneText(
        "Sphere { Center = 1, 2, 3; Radius = 0.5; }\n"
        "Plane { Normal = 0, 1, 0; Distance = 2; }\n"
        "Cylinder { Start = 0, 0, 0; End = 0, 1, 0; Radius = 0.25; }\n",
        "l.scene");
    const SceneAccel accel(scene);
    const gpu::SceneBuffers b = gpu::layOutScene(accel);
    ASSERT_EQ(b.objects.size(), 3u);
    EXPECT_EQ(b.objects[0].kind, static_cast<std::uint32_t>(ShapeKind::Sphere));
    EXPECT_EQ(b.objects[0].record, 0u);
    EXPECT_EQ(b.objects[1].record, 1u);
    EXPECT_EQ(b.objects[2].record, 2u);
    EXPECT_EQ(b.shapeData.size(), 4u);  // sphere 1, plane 1, cylinder 2
    EXPECT_FLOAT_EQ(b.shapeData[0][2], 3.0f);
    EXPECT_FLOAT_EQ(b.shapeData[0][3], 0.5f);
    EXPECT_TRUE(b.has(ShapeKind::Sphere) && b.has(ShapeKind::Plane) && !b.has(ShapeKind::Mesh));
    // The plane is unbounded: after the BVH's two references.
    EXPECT_EQ(b.unboundedCount, 1u);
    EXPECT_EQ(b.sceneRefs[b.unboundedFirst], 1u);
}

// A transformed object names its objectFromWorld in shapeData; a CSG's operands are objects past
// the scene's, placed by the whole of their placement, a subtracted one marked flipped.
TEST(GpuLayout, TransformsAndCsgOperands) {
    const Scene scene = loadSceneText(
        "Sphere { Center = 0, 0, 0; Radius = 1; Translate = 1, 2, 3; }\n"
        "Difference { Box { Min = -1, -1, -1; Max = 1, 1, 1; } Sphere { Center = 0, 0, 0; Radius = 1.2; Scale = 2; } "
        "Translate = 0, 5, 0; }\n",
        "l.scene");
    const SceneAccel accel(scene);
    const gpu::SceneBuffers b = gpu::layOutScene(accel);
    ASSERT_EQ(b.objects.size(), 4u);  // two objects, two operands
    EXPECT_EQ(b.objects[0].transform, 1u);  // after the sphere's record
    EXPECT_FLOAT_EQ(b.shapeData[1][3], -1.0f);  // objectFromWorld's x offset
    EXPECT_EQ(b.objects[2].kind, static_cast<std::uint32_t>(ShapeKind::Box));
    EXPECT_EQ(b.objects[3].kind, static_cast<std::uint32_t>(ShapeKind::Sphere) | 0x80000000u);
    // The subtracted sphere: scaled by 2 and moved up by 5, so objectFromWorld = (x - (0, 5, 0)) / 2.
    const auto& row1 = b.shapeData[b.objects[3].transform + 1];
    EXPECT_FLOAT_EQ(row1[1], 0.5f);
    EXPECT_FLOAT_EQ(row1[3], -2.5f);
    EXPECT_EQ(b.csgLeaves, 2);
    EXPECT_TRUE(b.has(ShapeKind::Csg) && b.has(ShapeKind::Box) && b.has(ShapeKind::Sphere));
}

}  // namespace
}  // namespace raycast
