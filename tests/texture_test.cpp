// Patterns and image maps: the checker's cells in the object's own coordinates, an image's pixels
// sRGB-decoded, bilinear between pixel centres and repeating, the sphere's spherical map, and the
// errors of a missing or unreadable image.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/core.h>
#include <unistd.h>

#include "accel/scene_accel.h"
#include "error_text.h"
#include "geometry/sphere.h"
#include "geometry_expect.h"
#include "core/srgb_curve.h"
#include "image/srgb.h"
#include "image/write_image.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;
using test::expectNear;
using test::inf;

// The diffuse colour where the ray straight down (or along +z) at (x, z) meets the scene.
Colour diffuseAt(const SceneAccel& accel, const Ray& ray) {
    Hit hit;
    EXPECT_TRUE(accel.intersect(ray, 0, inf, hit));
    return accel.surfaceAt(hit, ray.at(hit.surface.t)).diffuse;
}
Colour downAt(const SceneAccel& accel, double x, double z) { return diffuseAt(accel, Ray{{x, 5, z}, {0, -1, 0}}); }

TEST(Checker, CellsAlternateInTheObjectsCoordinates) {
    const Scene scene = loadSceneText(
        "Material { Id = 1; Diffuse = 1, 1, 1; Pattern = Checker; Diffuse2 = 0, 0, 0.5; }\n"
        "Plane { Normal = 0, 1, 0; Distance = 0.5; Material.Id = 1; }\n",  // y = -0.5: floor(y) = -1
        "t.scene");
    const SceneAccel accel(scene);
    EXPECT_EQ(downAt(accel, 0.5, 0.5), (Colour{0, 0, 0.5}));  // 0 - 1 + 0: odd
    EXPECT_EQ(downAt(accel, 1.5, 0.5), (Colour{1, 1, 1}));
    EXPECT_EQ(downAt(accel, -0.5, 0.5), (Colour{1, 1, 1}));
    EXPECT_EQ(downAt(accel, -0.5, -0.5), (Colour{0, 0, 0.5}));

    const Scene scaled = loadSceneText(
        "Material { Id = 1; Diffuse = 1, 1, 1; Pattern = Checker; Diffuse2 = 0; PatternScale = 2; }\n"
        "Plane { Normal = 0, 1, 0; Distance = 0.5; Translate = 2, 0, 0; Material.Id = 1; }\n",
        "t.scene");
    const SceneAccel moved(scaled);
    // Moved by 2 along x: world x = 2.5 is the plane's own 0.5, in the cell floor(0.25) = 0.
    EXPECT_EQ(downAt(moved, 2.5, 0.5), (Colour{0, 0, 0}));
    EXPECT_EQ(downAt(moved, 0.5, 0.5), (Colour{1, 1, 1}));   // own -1.5: cell -1
    EXPECT_EQ(downAt(moved, 3.9, 1.9), (Colour{0, 0, 0}));   // still cell 0 on both axes
}

class ImageMap : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / fmt::format("raycast_texture_test_{}", ::getpid());
        fs::create_directories(dir_);
        // 2 x 2 pixels, rows from the top: red, green / blue, white, sRGB-encoded 8-bit.
        Image image(2, 2);
        const Colour pixels[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
        for (int i = 0; i < 4; ++i) image.set(i % 2, i / 2, 0.5 * pixels[i]);
        writeImage(image, (dir_ / "map.png").string());
        std::ofstream(dir_ / "bad.png") << "not a png";
    }
    void TearDown() override { fs::remove_all(dir_); }

    Scene scene(const std::string& objects) const {
        return loadSceneText("Material { Id = 1; Diffuse = 1, 1, 0.5; DiffuseMap = \"map.png\"; }\n" + objects, "t.scene",
                             dir_.string());
    }

    fs::path dir_;
};

TEST_F(ImageMap, PixelsAreDecodedBilinearAndRepeat) {
    // A box face in the plane z = 0 seen along +z: planar map, u = x and v = y.
    const Scene s = scene("Box { Min = -10, -10, 0; Max = 10, 10, 1; Material.Id = 1; }");
    const SceneAccel accel(s);
    const double half = linearFromSrgb(std::round(255 * srgbFromLinear(0.5)) / 255);  // 0.5 through 8 bits
    const auto at = [&](double x, double y) { return diffuseAt(accel, Ray{{x, y, -5}, {0, 0, 1}}); };
    expectNear(at(0.25, 0.75), {half, 0, 0}, 1e-6);          // the top-left pixel's centre: red
    expectNear(at(0.75, 0.25), {half, half, 0.5 * half}, 1e-6);  // bottom right: white, times Diffuse
    expectNear(at(0.5, 0.5), {0.5 * half, 0.5 * half, 0.5 * 0.5 * half}, 1e-6);  // the mean of all four
    expectNear(at(2.25, -0.25), {half, 0, 0}, 1e-6);         // repeats: one image further right, one down
    expectNear(at(-1.75, 0.75), {half, 0, 0}, 1e-6);
}

TEST_F(ImageMap, TheSphereIsMappedSpherically) {
    const Sphere sphere{{1, 2, 3}, 2};
    const auto uv = [&](const Vec3& d) { return textureCoordinates(sphere, sphere.centre + d); };
    EXPECT_NEAR(uv({0, 0, -2}).u, 0, 1e-15);
    EXPECT_NEAR(uv({0, 0, -2}).v, 0.5, 1e-15);
    EXPECT_NEAR(uv({2, 0, 0}).u, 0.25, 1e-15);
    EXPECT_NEAR(uv({0, 0, 2}).u, 0.5, 1e-15);
    EXPECT_NEAR(uv({0, 2, 0}).v, 1, 1e-15);
    EXPECT_NEAR(uv({0, -2, 0}).v, 0, 1e-15);
}

TEST_F(ImageMap, MissingOrUnreadableImagesAreErrorsAtTheirLine) {
    const auto error = [&](const std::string& file) {
        return errorText([&] {
            loadSceneText(fmt::format("Image {{ }}\nMaterial {{ Id = 1; DiffuseMap = \"{}\"; }}\n", file), "t.scene",
                          dir_.string());
        });
    };
    EXPECT_EQ(error("nope.png"), fmt::format("t.scene:2:33: error: image file '{}' not found", (dir_ / "nope.png").string()));
    const std::string bad = error("bad.png");
    EXPECT_TRUE(bad.starts_with("t.scene:2:33: error: ")) << bad;
    EXPECT_NE(bad.find((dir_ / "bad.png").string()), std::string::npos) << bad;
    EXPECT_EQ(errorText([] { loadSceneText("Material { Id = 1; Diffuse2 = 1; }", "t.scene"); }),
              "t.scene:1:31: error: 'Diffuse2' needs 'Pattern = Checker'");
    EXPECT_EQ(errorText([] { loadSceneText("Material { Id = 1; Pattern = Chequer; }", "t.scene"); }).substr(0, 14),
              "t.scene:1:30: ");
}

}  // namespace
}  // namespace raycast
