// The blob scenes' pictures against main's (76aab37) within the freedom the lead allowed for the
// blob's roots (docs/implicit-surfaces.md, "Blob", and docs/speed.md): a root may move within
// the root finder's own tolerance, so a pixel may change by at most one 8-bit code per channel,
// few pixels may change at all, and no pixel may change between surface and background (a hole
// where main had a surface, or a surface where main had none). The golden pictures were written
// by main's binary (`raycast render SCENE --width 160 --height 90 -o tests/golden/blob-NAME.png`),
// not by this code, so a change here cannot move the reference with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "image/read_image.h"
#include "image/srgb.h"
#include "image/write_image.h"
#include "render_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

constexpr int width = 160, height = 90;

// At most this share of the pixels may differ from main's at all (by one code).
constexpr double differingShare = 0.01;

struct Comparison {
    int maxDifference = 0;  // in 8-bit codes, over all channels
    int differing = 0;      // pixels with any channel different
    int holes = 0;          // background here where main had a surface
    int additions = 0;      // surface here where main had background
    int misses = 0;         // background in main's picture
};

Comparison compareWithMain(const std::string& name) {
    const Scene scene = shippedScene(name + ".scene", width, height);
    const Image image = renderScene(scene, 1);
    const std::string fresh = testing::TempDir() + "blob-pictures-" + name + ".png";
    writeImage(image, fresh);
    const Image mine = readImage(fresh), main = readImage(RAYCAST_SOURCE_DIR "/tests/golden/blob-" + name + ".png");
    std::filesystem::remove(fresh);
    EXPECT_EQ(mine.width, main.width);
    EXPECT_EQ(mine.height, main.height);
    // A miss is the background colour exactly in the float picture; in main's, its code.
    const float background[3] = {static_cast<float>(scene.image.background.x), static_cast<float>(scene.image.background.y),
                                 static_cast<float>(scene.image.background.z)};
    const auto code = [](float stored) { return static_cast<int>(std::lround(stored * 255)); };
    Comparison c;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool missHere = true, missInMain = true, differs = false;
            for (int k = 0; k < 3; ++k) {
                const int a = code(mine.pixel(x, y)[k]), b = code(main.pixel(x, y)[k]);
                c.maxDifference = std::max(c.maxDifference, std::abs(a - b));
                differs |= a != b;
                missHere &= image.pixel(x, y)[k] == background[k];
                missInMain &= b == srgb8FromLinear(background[k]);
            }
            c.differing += differs;
            c.holes += missHere && !missInMain;
            c.additions += !missHere && missInMain;
            c.misses += missInMain;
        }
    return c;
}

class BlobPictures : public testing::TestWithParam<const char*> {};

TEST_P(BlobPictures, WithinOneCodeOfMainsAndNoHoles) {
    const Comparison c = compareWithMain(GetParam());
    EXPECT_LE(c.maxDifference, 1) << GetParam();
    EXPECT_LE(c.differing, differingShare * width * height) << GetParam();
    EXPECT_EQ(c.holes, 0) << GetParam();
    EXPECT_EQ(c.additions, 0) << GetParam();
    // Both kinds of pixel are there, so the last two checks can fail.
    EXPECT_GT(c.misses, 0) << GetParam();
    EXPECT_LT(c.misses, width * height) << GetParam();
}

// The dense 10,000-atom cluster, a molecule coloured by element, and the shapes of blobs.scene
// (negative strengths among them, which switch the core window off).
INSTANTIATE_TEST_SUITE_P(Scenes, BlobPictures, testing::Values("cluster-10000", "caffeine", "blobs"));

}  // namespace
}  // namespace raycast
