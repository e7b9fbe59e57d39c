// The GPU renderer against the CPU reference, on whatever GL 4.5 device the machine has (Mesa's
// llvmpipe in CI), at small sizes.
#include <gtest/gtest.h>

#include "gpu_compare.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

Scene sceneFrom(const std::string& text, int width = 64, int height = 48) {
    Scene scene = loadSceneText(text, "gpu.scene", RAYCAST_SOURCE_DIR "/scenes");
    scene.image.width = width;
    scene.image.height = height;
    return scene;
}

TEST(Gpu, ContextIsOpenGL45) {
    const gpu::GlContext& context = testGpuContext();
    EXPECT_FALSE(context.info().renderer.empty());
    EXPECT_GE(context.limits().maxComputeStorageBlocks, 16);
}

class GpuShippedScene : public testing::TestWithParam<const char*> {};

TEST_P(GpuShippedScene, MatchesTheCpu) {
    expectGpuMatchesCpu(shippedScene(GetParam(), 96, 54), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, GpuShippedScene, testing::Values("notes-example.scene", "gallery.scene"));

}  // namespace
}  // namespace raycast
