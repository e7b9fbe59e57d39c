// The CPU renderer computes a sample's pixel pattern key only where something reads it (a lens's
// points, a disc light's shadow points; render/cpu_renderer.cpp, keyed_): each pixel of such a
// scene must be the trace of its own sample with the key of its own pixel, not of a key of 0.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/camera.h"
#include "render/renderer.h"
#include "render/sampler.h"
#include "render/shading.h"
#include "render/view.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

// Every pixel of the render (1 sample per pixel, 1 thread) against its sample traced alone with
// the key of its pixel, colour channel by channel as the film holds it (floats).
void expectEachPixelIsItsOwnSample(const Scene& scene) {
    const SceneAccel accel(scene);
    RenderOptions options;
    options.threads = 1;
    const Image image = render(accel, options);
    const View view = sceneView(scene);
    ASSERT_EQ(view.samplesPerPixel, 1);
    const Camera camera(view.camera, view.width, view.height);
    const Shader shader(accel);
    TraversalScratch scratch;
    int differ = 0, keyed = 0;
    for (int y = 0; y < view.height; ++y) {
        for (int x = 0; x < view.width; ++x) {
            const std::uint64_t pixel = static_cast<std::uint64_t>(y) * view.width + x;
            const std::uint64_t key = pixelPatternKey(pixel);
            const PixelOffset at = samplePosition(pixel, 0, 1);
            const DiscPoint lens = concentricDisc(stratifiedPoint(derivedPatternKey(key, lensPattern, 0), 0, 1));
            const Ray ray = camera.rayThrough(x + at.x, y + at.y, lens);
            std::uint64_t rays = 0;
            const Colour own = shader.trace(ray, 0, rays, rootEntry, scratch, SampleId{key, 0});
            const DiscPoint unkeyedLens = concentricDisc(stratifiedPoint(derivedPatternKey(0, lensPattern, 0), 0, 1));
            const Colour unkeyed = shader.trace(camera.rayThrough(x + at.x, y + at.y, unkeyedLens), 0, rays, rootEntry,
                                                scratch, SampleId{0, 0});
            keyed += own != unkeyed;
            const float* film = &image.rgb[3 * pixel];
            differ += film[0] != static_cast<float>(own.x) || film[1] != static_cast<float>(own.y) ||
                      film[2] != static_cast<float>(own.z);
        }
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(keyed, view.width * view.height / 20);  // the key shows in the picture
}

const std::string floorAndSphere =
    "Material { Id = 1; Diffuse = 0.8, 0.8, 0.8; }\n"
    "Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 1; }\n"
    "Sphere { Center = 0, 1, 0; Radius = 1; Material.Id = 1; }\n"
    "Sphere { Center = 2, 0.5, -1; Radius = 0.5; Material.Id = 1; }\n";

TEST(PixelKey, ADiscLightsShadowPointsAreThoseOfEachPixel) {
    expectEachPixelIsItsOwnSample(loadSceneText(
        "Image { Width = 48; Height = 32; }\n"
        "Camera { Position = 0, 3, -6; LookAt = 0, 0.5, 0; FieldOfView = 50; }\n"
        "Light { Position = -3, 5, -2; Radius = 1.5; Samples = 2; }\n" + floorAndSphere,
        "disc-light.scene"));
}

TEST(PixelKey, ALensPointsAreThoseOfEachPixel) {
    expectEachPixelIsItsOwnSample(loadSceneText(
        "Image { Width = 48; Height = 32; }\n"
        "Camera { Position = 0, 3, -6; LookAt = 0, 0.5, 0; FieldOfView = 50; Aperture = 0.5; FocalDistance = 3; }\n"
        "Light { Position = -3, 5, -2; }\n" + floorAndSphere,
        "lens.scene"));
}

}  // namespace
}  // namespace raycast
