// Hits at the ray tree's last depth (depth >= MaxDepth) on an object that shades to exactly black
// there skip their surface point (Shader's blackLeaves): the pictures must be the full shading's,
// and objects that do not shade to black there (an ambient term, a CSG part's own material) must
// keep their colour.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "render/shading.h"
#include "scene/load_scene.h"
#include "render_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

Colour traceOne(const Scene& scene, const Ray& ray) {
    const SceneAccel accel(scene);
    const Shader shader(accel);
    std::uint64_t rays = 0;
    return shader.trace(ray, 0, rays);
}

// The same scene with every ambient term of +0s made -0s: no object then shades to black by the
// shortcut (a -0 term is not +0), so every hit takes the full shading, whose sums are the same.
Scene withNegativeZeroAmbient(Scene scene) {
    for (Material& m : scene.materials)
        if (m.ambient == Colour{}) m.ambient = {-0.0, -0.0, -0.0};
    return scene;
}

TEST(LastDepth, TheGlassSceneIsTheFullShadingsPixelForPixel) {
    for (int depth : {1, 2, 8}) {
        Scene scene = shippedScene("glass.scene", 96, 54);
        scene.image.maxDepth = depth;
        const Image shortcut = renderScene(scene, 1);
        const Image full = renderScene(withNegativeZeroAmbient(scene), 1);
        ASSERT_EQ(shortcut.rgb.size(), full.rgb.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < full.rgb.size(); ++i) differ += shortcut.rgb[i] != full.rgb[i];
        EXPECT_EQ(differ, 0u) << "MaxDepth " << depth;
    }
}

TEST(LastDepth, AnAmbientTermStillShows) {
    const std::string sphere = "Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 1; }\n";
    const Ray ray{{0, 0, -5}, {0, 0, 1}};
    const Scene lit = loadSceneText(
        "Image { MaxDepth = 0; }\n"
        "Material { Id = 1; Diffuse = 0; Ambient = 0.25, 0.5, 0.75; Transmission = 1; IOR = 1.5; }\n" + sphere,
        "ambient.scene");
    EXPECT_EQ(traceOne(lit, ray), (Colour{0.25, 0.5, 0.75}));
    const Scene black = loadSceneText(
        "Image { MaxDepth = 0; }\n"
        "Material { Id = 1; Diffuse = 0; Transmission = 1; IOR = 1.5; Absorption = 0.5, 0, 2; }\n" + sphere,
        "black.scene");
    const Colour c = traceOne(black, ray);
    EXPECT_EQ(c, (Colour{0, 0, 0}));
    EXPECT_FALSE(std::signbit(c.x) || std::signbit(c.y) || std::signbit(c.z));
}

TEST(LastDepth, ACsgPartKeepsItsOwnMaterial) {
    // The union's own material would shade to black, its sphere's own (red ambient) does not.
    const Scene scene = loadSceneText(
        "Image { MaxDepth = 0; }\n"
        "Material { Id = 1; Diffuse = 0; Transmission = 1; IOR = 1.5; }\n"
        "Material { Id = 2; Diffuse = 0; Ambient = 1, 0, 0; Transmission = 1; IOR = 1.5; }\n"
        "Union { Material.Id = 1;\n"
        "  Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 2; }\n"
        "  Sphere { Center = 3, 0, 0; Radius = 1; }\n"
        "}\n",
        "csg.scene");
    EXPECT_EQ(traceOne(scene, {{0, 0, -5}, {0, 0, 1}}), (Colour{1, 0, 0}));
    EXPECT_EQ(traceOne(scene, {{3, 0, -5}, {0, 0, 1}}), (Colour{0, 0, 0}));
}

}  // namespace
}  // namespace raycast
