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

}  // namespace
}  // namespace raycast
