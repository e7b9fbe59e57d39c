// The binning's tile bounds by multiplication (accel/tile_projection.h, TileDivisor): the
// quotient of every tile size 1..256 and of pixel coordinates over the whole range it takes,
// [0, 2^24), must be the division's; a picture or tile outside that range turns the projection
// off rather than binning by a wrong quotient.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <fmt/format.h>

#include "accel/tile_projection.h"
#include "render/camera.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

// n / size against TileDivisor(size)(n); counts the mismatches, reporting the first few.
int mismatches(const TileDivisor& divide, int size, int n, int& reported) {
    if (divide(n) == n / size) return 0;
    if (reported++ < 5) ADD_FAILURE() << fmt::format("{} / {}: {} by multiplication", n, size, divide(n));
    return 1;
}

TEST(TileDivisor, EqualsTheDivisionForEveryTileSizeOverThePixelRange) {
    std::mt19937 rng(20);
    std::uniform_int_distribution<int> anyPixel(0, TileDivisor::mostPixel);
    int wrong = 0, reported = 0;
    for (int size = 1; size <= TileDivisor::mostSize; ++size) {
        const TileDivisor divide(size);
        for (int n = 0; n < 1 << 16; ++n) wrong += mismatches(divide, size, n, reported);  // dense from 0
        for (int n = TileDivisor::mostPixel - (1 << 14); n <= TileDivisor::mostPixel; ++n)  // dense at the top
            wrong += mismatches(divide, size, n, reported);
        // The edges, where the error term is largest: each side of the multiples of size near
        // the top of the range, where n e 2^-32 nears its bound.
        for (int q = TileDivisor::mostPixel / size; q > TileDivisor::mostPixel / size - 64 && q > 0; --q)
            for (int n : {q * size - 1, q * size, q * size + size - 1})
                if (n >= 0 && n <= TileDivisor::mostPixel) wrong += mismatches(divide, size, n, reported);
        for (int i = 0; i < 20000; ++i) wrong += mismatches(divide, size, anyPixel(rng), reported);
    }
    EXPECT_EQ(wrong, 0);
}

// The range the proof needs is the constructor's condition: a tile size or a picture beyond it
// turns the projection off (the BVH answers those tiles), where the same scene in range projects.
TEST(TileDivisor, OutOfRangeTilesOrPicturesTurnTheProjectionOff) {
    std::string text =
        "Image { Width = 96; Height = 64; }\n"
        "Camera { Position = 0, 0, -40; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
        "Light { Position = 30, 40, -50; Intensity = 1, 1, 1; }\n"
        "Material { Id = 0; Diffuse = 0.9, 0.6, 0.3; }\n";
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> pos(-10, 10);
    for (int i = 0; i < 200; ++i)
        text += fmt::format("Sphere {{ Center = {}, {}, {}; Radius = 0.5; Material.Id = 0; }}\n", pos(rng), pos(rng), pos(rng));
    const Scene scene = loadSceneText(text, "cloud.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
    const SceneAccel accel(scene);
    const auto enabled = [&](int width, int height, TileLayout tiles) {
        const Camera camera(scene.camera, width, height);
        const TileProjection projection(accel, {camera.origin(), camera.look(), camera.horizontal(), camera.vertical(), width, height},
                                        tiles, camera.frustumThrough(0, 0, width, height), true);
        return projection.enabled();
    };
    EXPECT_TRUE(enabled(96, 64, {16, 0, 64}));
    EXPECT_TRUE(enabled(96, 64, {TileDivisor::mostSize, 0, 64}));
    EXPECT_FALSE(enabled(96, 64, {TileDivisor::mostSize + 1, 0, 64}));
    EXPECT_FALSE(enabled(96, 64, {0, 0, 64}));
    EXPECT_FALSE(enabled(TileDivisor::mostPixel + 1, 64, {16, 0, 64}));
    EXPECT_FALSE(enabled(96, TileDivisor::mostPixel + 1, {16, TileDivisor::mostPixel - 15, TileDivisor::mostPixel + 1}));
    EXPECT_FALSE(enabled(96, 64, {16, -16, 64}));
}

}  // namespace
}  // namespace raycast
