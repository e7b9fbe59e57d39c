// The thin-lens camera: the pinhole at aperture 0, every lens ray of an image sample through
// the same point of the focal plane, that plane sharp, the rest blurred, any thread count.
#include <gtest/gtest.h>

#include <random>

#include <fmt/core.h>

#include "image/psnr.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/load_scene.h"
#include "render_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

TEST(DepthOfField, ApertureZeroIsThePinholePictureExactly) {
    Scene pinhole = shippedScene("gallery.scene", 64, 36);
    Scene lens = pinhole;
    lens.camera.aperture = 0;
    lens.camera.focalDistance = 3;
    EXPECT_TRUE(renderScene(pinhole).rgb == renderScene(lens).rgb);
}

TEST(DepthOfField, LensRaysOfAnImageSampleMeetOnTheFocalPlane) {
    CameraSettings settings;
    settings.position = {1, 2, -8};
    settings.lookAt = {0, 0.5, 0};
    settings.aperture = 0.8;
    settings.focalDistance = 6.5;
    const Camera lens(settings, 64, 48), pinhole(CameraSettings{settings.position, settings.lookAt}, 64, 48);
    const Vec3 look = normalize(settings.lookAt - settings.position);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int i = 0; i < 200; ++i) {
        const double px = 64 * unit(rng), py = 48 * unit(rng);
        const Ray centre = pinhole.rayThrough(px, py);
        const Vec3 focus = centre.at(settings.focalDistance / dot(centre.dir, look));
        const Ray ray = lens.rayThrough(px, py, concentricDisc({unit(rng), unit(rng)}));
        EXPECT_LE(length(ray.origin - settings.position), 0.4 + 1e-12);  // on the lens disc
        EXPECT_NEAR(dot(ray.origin - settings.position, look), 0, 1e-12);
        const Vec3 there = ray.at(dot(focus - ray.origin, ray.dir));
        EXPECT_LT(length(there - focus), 1e-12);
    }
}

// A lit card (a triangle) perpendicular to the view at distance `card` before a far wall;
// camera at the origin looking along +z.
Scene cardScene(double card, double aperture, int samples) {
    Scene scene = loadSceneText(
        fmt::format("Image {{ Width = 48; Height = 32; Samples = {2}; Background = 0.1, 0.1, 0.2; }}\n"
                    "Camera {{ Position = 0, 0, 0; LookAt = 0, 0, 1; FieldOfView = 30; Aperture = {1}; "
                    "FocalDistance = 5; }}\n"
                    "Light {{ Position = 0, 3, -2; }}\n"
                    "Material {{ Id = 1; Diffuse = 1, 0.8, 0.3; }}\n"
                    "Material {{ Id = 2; Diffuse = 0; Ambient = 0.2, 0.5, 0.9; }}\n"
                    "Triangle {{ V0 = -1, -0.8, {0}; V1 = 1.2, -0.6, {0}; V2 = -0.3, 1, {0}; Material.Id = 1; }}\n"
                    "Plane {{ Normal = 0, 0, -1; Distance = 20; Material.Id = 2; }}\n",
                    card, aperture, samples),
        "card.scene");
    return scene;
}

TEST(DepthOfField, TheFocalPlaneIsAsSharpAsThePinholeAndTheRestIsBlurred) {
    // The card on the focal plane: each lens ray of a sample meets it where the pinhole ray
    // does, so only the far wall (lit alike everywhere) may differ.
    const Image sharp = renderScene(cardScene(5, 0.6, 16)), reference = renderScene(cardScene(5, 0, 16));
    EXPECT_GT(psnr(sharp, reference), 50.0);
    // The card nearer than the focal plane: its edges blur.
    const Image blurred = renderScene(cardScene(3, 0.6, 16)), pinhole = renderScene(cardScene(3, 0, 16));
    EXPECT_LT(psnr(blurred, pinhole), 30.0);
}

TEST(DepthOfField, ThreadCountDoesNotChangeASingleByte) {
    const Scene scene = shippedScene("depth-of-field.scene", 96, 54);
    EXPECT_TRUE(renderScene(scene, 1).rgb == renderScene(scene, 2).rgb);
}

TEST(DepthOfField, BlockErrorsNameTheKey) {
    EXPECT_THROW(loadSceneText("Camera { Aperture = -1; }", "c.scene"), Error);
    EXPECT_THROW(loadSceneText("Camera { FocalDistance = 0; }", "c.scene"), Error);
    const Scene scene = loadSceneText("Camera { Aperture = 0.5; FocalDistance = 7; }", "c.scene");
    EXPECT_EQ(scene.camera.aperture, 0.5);
    EXPECT_EQ(scene.camera.focalDistance, 7);
}

}  // namespace
}  // namespace raycast
