// Whole renders: invariants (thread count, scene scale), AOVs, and small golden images.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <fmt/core.h>

#include "image/psnr.h"
#include "image/read_image.h"
#include "image/srgb.h"
#include "image/write_image.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

const std::string sourceDir = RAYCAST_SOURCE_DIR;

Image renderWith(const Scene& scene, RenderOptions options) {
    const SceneAccel accel(scene);
    return render(accel, options);
}

TEST(Render, ThreadCountDoesNotChangeASingleByte) {
    // The caffeine molecule too: its blob keeps per-thread state (the last hit's terms), as CSG does
    // (the operands in flight).
    for (const char* name : {"gallery.scene", "caffeine.scene", "csg.scene", "textured-mesh.scene"}) {
        const Scene scene = shippedScene(name, 120, 68);
        RenderOptions one, two;
        one.threads = 1;
        two.threads = 2;
        const Image a = renderWith(scene, one), b = renderWith(scene, two);
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        EXPECT_TRUE(a.rgb == b.rgb) << name;
    }
}

TEST(Render, EveryPixelOfTheTestScenesIsFinite) {
    for (const char* name : {"notes-example.scene", "gallery.scene"}) {
        const Image image = renderWith(shippedScene(name, 80, 60), {});
        for (float v : image.rgb) ASSERT_TRUE(std::isfinite(v)) << name;
    }
}

// Golden images: small renders of the shipped scenes, compared after 8-bit sRGB encoding.
// RAYCAST_UPDATE_GOLDEN=1 rewrites them (review the pictures before committing).
class Golden : public testing::TestWithParam<const char*> {};

TEST_P(Golden, MatchesTheStoredPicture) {
    const std::string name = GetParam();
    const Image image = renderWith(shippedScene(name + ".scene", 96, 72), {});
    const std::string golden = sourceDir + "/tests/golden/" + name + ".png";
    if (std::getenv("RAYCAST_UPDATE_GOLDEN")) writeImage(image, golden);
    const std::string fresh = testing::TempDir() + "golden-" + name + ".png";
    writeImage(image, fresh);
    const double db = psnr(readImage(fresh), readImage(golden));
    std::filesystem::remove(fresh);
    EXPECT_GT(db, 40.0) << name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, testing::Values("notes-example", "gallery", "textured-mesh"));

// No shadow acne at any scale: with a single convex or flat surface and one light nothing can
// shadow a lit point, so every pixel must equal the unshadowed shading computed here by hand.
// Acne shows up as dark speckles, i.e. pixels far below the expected value.
struct ScaleCase { const char* shape; double scale; };
class NoAcne : public testing::TestWithParam<ScaleCase> {};

TEST_P(NoAcne, EveryLitPixelIsLit) {
    const auto [shape, s] = GetParam();
    const std::string text = fmt::format(
        "Image {{ Width = 64; Height = 48; }}\n"
        "Camera {{ Position = 0, {0}, {1}; LookAt = 0, 0, 0; FieldOfView = 50; }}\n"
        "Light {{ Position = {2}, {3}, {1}; }}\n"
        "Material {{ Id = 1; Diffuse = 1, 1, 1; }}\n"
        "{4}\n",
        1.5 * s, -4 * s, 2 * s, 5 * s,
        std::string(shape) == "sphere" ? fmt::format("Sphere {{ Center = 0, 0, 0; Radius = {}; Material.Id = 1; }}", s)
                                       : fmt::format("Plane {{ Normal = 0, 1, 0.2; Distance = {}; Material.Id = 1; }}", 0.5 * s));
    const Scene scene = loadSceneText(text, "acne.scene");
    const Image image = renderWith(scene, {});
    const Image normals = [&] { RenderOptions o; o.aov = Aov::Normal; return renderWith(scene, o); }();
    const Image depth = [&] { RenderOptions o; o.aov = Aov::Depth; return renderWith(scene, o); }();
    const Camera camera(scene.camera, 64, 48);
    int lit = 0;
    for (int y = 0; y < 48; ++y) {
        for (int x = 0; x < 64; ++x) {
            const float t = depth.pixel(x, y)[0];
            if (t == 0) continue;  // background
            const Ray ray = camera.pixelCentreRay(y, x);
            const Vec3 p = ray.at(t);
            Vec3 n = 2.0 * normals.at(x, y) - Vec3{1, 1, 1};
            if (dot(n, ray.dir) > 0) n = -n;
            const double expected = std::max(0.0, dot(normalize(n), normalize(scene.lights[0].position - p)));
            ASSERT_NEAR(image.pixel(x, y)[0], expected, 2e-3) << shape << " scale " << s << " pixel " << x << "," << y;
            lit += expected > 0.05;
        }
    }
    EXPECT_GT(lit, 300);
}

INSTANTIATE_TEST_SUITE_P(Scales, NoAcne,
                         testing::Values(ScaleCase{"sphere", 1e-3}, ScaleCase{"sphere", 1}, ScaleCase{"sphere", 1e4},
                                         ScaleCase{"plane", 1e-3}, ScaleCase{"plane", 1}, ScaleCase{"plane", 1e4}));

TEST(Render, SceneScaleDoesNotChangeThePicture) {
    // The gallery's floor, spheres and shadows scaled by 1e-3 and 1e4 render as at scale 1.
    auto scaled = [](double s) {
        return loadSceneText(fmt::format(
            "Image {{ Width = 80; Height = 60; }}\n"
            "Camera {{ Position = 0, {0}, {1}; LookAt = 0, {2}, 0; }}\n"
            "Light {{ Position = {3}, {4}, {3}; }}\n"
            "Material {{ Id = 1; Diffuse = 0.9, 0.5, 0.3; Specular = 0.5, 0.5, 0.5; Reflection = 0.3; }}\n"
            "Plane {{ Normal = 0, 1, 0; Distance = 0; }}\n"
            "Sphere {{ Center = 0, {2}, 0; Radius = {2}; Material.Id = 1; }}\n"
            "Sphere {{ Center = {5}, {6}, {6}; Radius = {6}; Material.Id = 1; }}\n",
            3 * s, -8 * s, 1 * s, -4 * s, 9 * s, 1.6 * s, 0.5 * s), "scaled.scene");
    };
    const Scene unit = scaled(1), tiny = scaled(1e-3), huge = scaled(1e4);
    const Image reference = renderWith(unit, {});
    EXPECT_GT(psnr(renderWith(tiny, {}), reference), 50.0);
    EXPECT_GT(psnr(renderWith(huge, {}), reference), 50.0);
}

TEST(Render, AovsReportTheCentreHit) {
    Scene scene = loadSceneText(
        "Image { Width = 9; Height = 9; }\n"
        "Camera { Position = 0, 0, -5; LookAt = 0, 0, 0; }\n"
        "Sphere { Center = 0, 0, 10; Radius = 1; }\n"
        "Sphere { Center = 0, 0, 0; Radius = 1; }\n", "aov.scene");
    RenderOptions o;
    o.aov = Aov::Depth;
    EXPECT_NEAR(renderWith(scene, o).pixel(4, 4)[0], 4.0, 1e-6);  // t = 4 to the unit sphere
    EXPECT_EQ(renderWith(scene, o).pixel(0, 0)[0], 0.0f);         // background
    o.aov = Aov::Normal;
    const Colour n = renderWith(scene, o).at(4, 4);
    EXPECT_NEAR(n.x, 0.5, 1e-6);
    EXPECT_NEAR(n.y, 0.5, 1e-6);
    EXPECT_NEAR(n.z, 0.0, 1e-6);  // normal (0, 0, -1)
    o.aov = Aov::Id;
    const Colour id = renderWith(scene, o).at(4, 4);
    const Colour expected = objectIdColour(1);  // the second object in the file
    EXPECT_NEAR(id.x, expected.x, 1e-6);
    EXPECT_NEAR(id.y, expected.y, 1e-6);
    EXPECT_NEAR(id.z, expected.z, 1e-6);
}

TEST(Render, AntialiasingAveragesSamplesAcrossTheEdge) {
    // A half-plane edge through pixel centres: with one sample the edge pixels are either lit or
    // not; with 16 samples they take values in between.
    const std::string text =
        "Image { Width = 16; Height = 16; Background = 0, 0, 0; }\n"
        "Camera { Position = 0, 0, -5; LookAt = 0, 0, 0; FieldOfView = 20; }\n"
        "Material { Id = 1; Ambient = 1, 1, 1; Diffuse = 0, 0, 0; }\n"
        "Sphere { Center = 0, 0, 0; Radius = 0.5; Material.Id = 1; }\n";
    Scene scene = loadSceneText(text, "aa.scene");
    int partial1 = 0, partial16 = 0;
    for (float v : renderWith(scene, {}).rgb) partial1 += v > 0.01f && v < 0.99f;
    scene.image.samples = 16;
    for (float v : renderWith(scene, {}).rgb) partial16 += v > 0.01f && v < 0.99f;
    EXPECT_EQ(partial1, 0);
    EXPECT_GT(partial16, 30);
}

TEST(Render, EncodedRenderGivesTheCodesOfTheFloatRender) {
    // renderEncoded must be byte for byte what encoding render()'s floats gives, for one sample
    // and several (the division by the count), for both encodings and for an AOV.
    for (int spp : {1, 5}) {
        Scene scene = shippedScene("gallery.scene", 97, 61);  // tiles cut at the edges
        scene.image.samples = spp;
        const SceneAccel accel(scene);
        for (Encoding encoding : {Encoding::Srgb, Encoding::Linear}) {
            for (Aov aov : {Aov::Colour, Aov::Normal}) {
                RenderOptions options;
                options.aov = aov;
                const Image8 codes = renderEncoded(accel, encoding, options);
                EXPECT_EQ(codes.width, 97);
                EXPECT_EQ(codes.height, 61);
                EXPECT_EQ(codes.encoding, encoding);
                const std::vector<std::uint8_t> expected = encode8Bit(render(accel, options), encoding);
                ASSERT_TRUE(std::equal(codes.rgb.begin(), codes.rgb.end(), expected.begin(), expected.end()))
                    << spp << " spp";
            }
        }
    }
}

}  // namespace
}  // namespace raycast
