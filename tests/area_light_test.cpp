// Disc lights: the point light at radius 0, penumbrae converging to the integral over the disc
// as Samples grows, the same picture at any thread count, and the block's errors.
#include <gtest/gtest.h>

#include <cmath>

#include "render/renderer.h"
#include "render/sampler.h"
#include "render/shading.h"
#include "scene/load_scene.h"
#include "render_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

TEST(AreaLight, RadiusZeroIsThePointLightExactly) {
    Scene point = shippedScene("gallery.scene", 64, 36);
    Scene disc = point;
    disc.lights[0].radius = 0;
    disc.lights[0].samples = 7;
    EXPECT_TRUE(renderScene(point).rgb == renderScene(disc).rgb);
}

// A white floor y = 0 under a disc light of radius 1 at (0, 6, 0) and an opaque half-plane
// x < 0 at y = 2 (a huge triangle): floor points with |x| < 0.5 lie in the penumbra.
const char* penumbraScene =
    "Light { Position = 0, 6, 0; Radius = 1; Samples = 4; }\n"
    "Material { Id = 1; Diffuse = 1, 1, 1; }\n"
    "Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 1; }\n"
    "Triangle { V0 = 0, 2, -1000; V1 = 0, 2, 1000; V2 = -1000, 2, 0; Material.Id = 1; }\n";

// The diffuse term at floor point (x, 0, 0) averaged over the disc facing it: the integral of
// visibility * N.L over the disc divided by its area, by the midpoint rule in polar coordinates.
double penumbraIntegral(double x) {
    const Vec3 p{x, 0, 0}, c{0, 6, 0};
    const Vec3 w = normalize(c - p);
    const Vec3 u = normalize(cross(w, Vec3{0, 0, 1})), v = cross(w, u);
    constexpr int rings = 1000, sectors = 1000;
    double sum = 0, area = 0;
    for (int i = 0; i < rings; ++i) {
        const double r = (i + 0.5) / rings;
        for (int j = 0; j < sectors; ++j) {
            const double phi = 2 * M_PI * (j + 0.5) / sectors;
            const Vec3 q = c + r * std::cos(phi) * u + r * std::sin(phi) * v;
            const Vec3 crossing = p + (2 / q.y) * (q - p);  // where p -> q meets y = 2
            area += r;
            if (crossing.x < 0) continue;  // behind the half-plane
            sum += r * normalize(q - p).y;  // N = (0, 1, 0)
        }
    }
    return sum / area;
}

TEST(AreaLight, PenumbraConvergesToTheIntegralOverTheDisc) {
    Scene scene = loadSceneText(penumbraScene, "penumbra.scene");
    const double xs[] = {-0.45, -0.3, -0.15, -0.05, 0, 0.05, 0.15, 0.3, 0.45};
    double reference[9];
    for (int i = 0; i < 9; ++i) reference[i] = penumbraIntegral(xs[i]);
    EXPECT_NEAR(reference[4], 0.5 * penumbraIntegral(1.0), 0.05);  // about half lit at the edge's foot
    double previous = INFINITY;
    for (int samples : {4, 16, 64, 256}) {
        scene.lights[0].samples = samples;
        const SceneAccel accel(scene);
        const Shader shader(accel);
        double squares = 0;
        int count = 0;
        for (int i = 0; i < 9; ++i) {
            for (std::uint64_t pixel = 0; pixel < 16; ++pixel) {
                std::uint64_t rays = 0;
                TraversalScratch scratch;
                const Ray ray{{xs[i], 1, -1}, normalize(Vec3{0, -1, 1})};  // under the half-plane
                const Colour c = shader.trace(ray, 0, rays, rootEntry, scratch, {pixelPatternKey(pixel), 0});
                squares += (c.x - reference[i]) * (c.x - reference[i]);
                ++count;
            }
        }
        const double rms = std::sqrt(squares / count);
        EXPECT_LT(rms, 0.75 * previous) << samples << " samples";
        previous = rms;
    }
    EXPECT_LT(previous, 0.02);  // at 256 samples
}

TEST(AreaLight, SamplesDependOnPixelAndSampleOnly) {
    // Two identical shading queries give the same bits; another pixel or sample gives others.
    const Scene scene = loadSceneText(penumbraScene, "penumbra.scene");
    const SceneAccel accel(scene);
    const Shader shader(accel);
    const Ray ray{{0, 1, -1}, normalize(Vec3{0, -1, 1})};
    auto shade = [&](std::uint64_t pixel, int sample) {
        std::uint64_t rays = 0;
        TraversalScratch scratch;
        return shader.trace(ray, 0, rays, rootEntry, scratch, {pixelPatternKey(pixel), sample});
    };
    EXPECT_EQ(shade(3, 1), shade(3, 1));
    EXPECT_NE(shade(3, 1), shade(4, 1));
    EXPECT_NE(shade(3, 1), shade(3, 2));
}

TEST(AreaLight, ThreadCountDoesNotChangeASingleByte) {
    const Scene scene = shippedScene("soft-shadows.scene", 96, 54);
    EXPECT_TRUE(renderScene(scene, 1).rgb == renderScene(scene, 2).rgb);
}

TEST(AreaLight, BlockErrorsNameTheKey) {
    EXPECT_THROW(loadSceneText("Light { Direction = 0, -1, 0; Radius = 1; }", "a.scene"), Error);
    EXPECT_THROW(loadSceneText("Light { Position = 0, 1, 0; Radius = -1; }", "a.scene"), Error);
    EXPECT_THROW(loadSceneText("Light { Position = 0, 1, 0; Radius = 1; Samples = 0; }", "a.scene"), Error);
    EXPECT_THROW(loadSceneText("Light { Position = 0, 1, 0; Radius = 1; Samples = 2.5; }", "a.scene"), Error);
    try {
        loadSceneText("Light { Direction = 0, -1, 0;\n  Samples = 4; }", "a.scene");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("a.scene:2:13"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace raycast
