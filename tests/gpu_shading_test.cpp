// The GPU renderer's shading of the second round against the CPU reference (on Mesa's llvmpipe
// in CI), at small sizes: glass (refraction, Fresnel weights, Beer's law, total internal
// reflection, shadows through glass), disc lights, the thin lens, the checker and image maps, in the
// shipped scenes that use them and in one small scene each (PSNR >= 40 dB, at most 0.1% of the
// pixels hit by one renderer only).
#include <gtest/gtest.h>

#include "gpu_compare.h"
#include "image/write_image.h"
#include "mesh_fixtures.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

// `body` after a camera, two lights and a floor, at 96 x 54 pixels.
Scene sceneWith(const std::string& body, const std::string& image = "Samples = 1; MaxDepth = 5;") {
    Scene scene = loadSceneText("Image { Background = 0.5, 0.6, 0.75; " + image +
                                    " }\n"
                                    "Camera { Position = 0, 2.5, -7; LookAt = 0, 0.8, 0; FieldOfView = 45; }\n"
                                    "Light { Position = -4, 7, -5; Intensity = 0.8, 0.8, 0.8; }\n"
                                    "Light { Direction = 0.3, -1, 0.5; Intensity = 0.25, 0.25, 0.25; }\n"
                                    "Material { Id = 1; Diffuse = 0.8, 0.3, 0.2; Specular = 0.5; Shininess = 40; }\n"
                                    "Plane { Normal = 0, 1, 0; Distance = 0; }\n" +
                                    body,
                                "gpu-shading.scene", testing::TempDir());
    scene.image.width = 96;
    scene.image.height = 54;
    return scene;
}

// A Fresnel ball that absorbs, a ball of IOR 1 (straight through), and a closed mesh box of
// IOR 2.4 without Fresnel weights, inside which rays beyond the critical angle reflect totally;
// shadows through all three.
TEST(GpuShading, GlassRefractsReflectsAbsorbsAndLetsLightThrough) {
    test::writeObj(test::cube(), "gpu-glass-box.obj");
    const std::string glass =
        "Material { Id = 2; Diffuse = 0; Transmission = 1; IOR = 1.5; Fresnel = true; Absorption = 0.1, 0.8, 1.2; }\n"
        "Material { Id = 3; Diffuse = 0.1; Transmission = 0.8; IOR = 1; }\n"
        "Material { Id = 4; Diffuse = 0; Specular = 0.3; Transmission = 0.9, 0.95, 1; IOR = 2.4; }\n"
        "Sphere { Center = -1.6, 1, 0; Radius = 1; Material.Id = 2; }\n"
        "Sphere { Center = 0.2, 0.7, -1.2; Radius = 0.6; Material.Id = 3; }\n"
        "Mesh { File = \"gpu-glass-box.obj\"; Scale = 0.8; Rotate = 20, 35, 0; Translate = 1.7, 0.9, 0.3; Material.Id = 4; }\n"
        "Sphere { Center = 0.5, 0.5, 2.5; Radius = 0.5; Material.Id = 1; }\n";
    expectGpuMatchesCpu(sceneWith(glass), "glass");
}

// A disc light with a square count of samples (a jittered grid) and one with a count that is
// not (Latin hypercube), over spheres casting penumbrae.
TEST(GpuShading, DiscLightsCastTheCpusPenumbrae) {
    expectGpuMatchesCpu(sceneWith("Light { Position = 3, 5, -3; Intensity = 0.5, 0.5, 0.5; Radius = 0.8; Samples = 16; }\n"
                                  "Light { Position = -3, 4, 1; Intensity = 0.4, 0.3, 0.3; Radius = 1.5; Samples = 7; }\n"
                                  "Sphere { Center = 0, 1, 0; Radius = 0.8; Material.Id = 1; }\n"
                                  "Sphere { Center = 1.5, 0.4, -1; Radius = 0.4; Material.Id = 1; }\n"),
                        "disc lights");
}

// A lens focused nearer than the look-at point, at 3 samples per pixel (a Latin hypercube).
TEST(GpuShading, TheThinLensBlursAsTheCpusDoes) {
    Scene scene = sceneWith("Sphere { Center = 0, 1, 0; Radius = 0.8; Material.Id = 1; }\n"
                            "Sphere { Center = 1.5, 0.4, -3; Radius = 0.4; Material.Id = 1; }\n"
                            "Sphere { Center = -2, 1, 4; Radius = 1; Material.Id = 1; }\n",
                            "Samples = 3; MaxDepth = 2;");
    scene.camera.aperture = 0.4;
    scene.camera.focalDistance = 5;
    expectGpuMatchesCpu(scene, "thin lens");
}

// An sRGB PNG of 7 x 5 pixels mapped planar on a wall (MapScale 1.5, so it repeats); a checker
// times the same map on a ball (cells in world coordinates, the map spherical) and on a mesh
// placed by a transform (cells and the planar map in its own coordinates).
TEST(GpuShading, CheckerCellsAndImageMapsAreTheCpus) {
    Image map(7, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) map.set(x, y, {x / 6.0, y / 4.0, (x + y) % 2 ? 0.9 : 0.2});
    writeImage(map, testing::TempDir() + "gpu-map.png");
    test::writeObj(test::icosphere(3), "gpu-mapped-ball.obj");
    expectGpuMatchesCpu(
        sceneWith("Material { Id = 6; Diffuse = 1, 0.9, 0.8; DiffuseMap = \"gpu-map.png\"; MapScale = 1.5; }\n"
                  "Material { Id = 7; Diffuse = 1; Pattern = Checker; Diffuse2 = 0.2, 0.2, 0.3; PatternScale = 0.3;\n"
                  "           DiffuseMap = \"gpu-map.png\"; }\n"
                  "Plane { Normal = 0, 0, -1; Distance = 3; Material.Id = 6; }\n"
                  "Sphere { Center = -1.2, 0.9, 0; Radius = 0.9; Material.Id = 7; }\n"
                  "Mesh { File = \"gpu-mapped-ball.obj\"; Scale = 0.8; Rotate = 0, 30, 10; Translate = 1.3, 0.9, 0.3; "
                  "Material.Id = 7; }\n"),
        "checker and image maps");
}

}  // namespace
}  // namespace raycast
