// Numerical robustness (docs/reliability.md): no NaN or infinite pixel in any scene of the
// project; grazing rays, slivers, zero-thickness quadric clips, coincident surfaces and scenes
// from 1e-4 to 1e5 render without acne (a lit pixel shaded as if in shadow) or holes (a ray that
// must hit finding nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/core.h>

#include "render/camera.h"
#include "render/renderer.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

namespace fs = std::filesystem;

Image renderAov(const Scene& scene, Aov aov) {
    const SceneAccel accel(scene);
    RenderOptions options;
    options.aov = aov;
    return render(accel, options);
}

void expectFinite(const Image& image, const std::string& what) {
    int bad = 0;
    for (float v : image.rgb) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0) << what << ": " << bad << " NaN or infinite values";
}

TEST(Robustness, NoSceneOfTheProjectRendersANonFinitePixel) {
    int scenes = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(std::string(RAYCAST_SOURCE_DIR) + "/scenes")) {
        if (e.path().extension() != ".scene") continue;
        Scene scene = loadSceneFile(e.path().string());
        scene.image.width = 40;
        scene.image.height = 30;
        scene.image.samples = std::min(scene.image.samples, 2);
        for (Aov aov : {Aov::Colour, Aov::Normal, Aov::Depth})
            expectFinite(renderAov(scene, aov), e.path().filename().string());
        ++scenes;
    }
    EXPECT_GE(scenes, 2);
}

// One white Lambertian object lit by one point light, nothing to cast a shadow: every pixel that
// hits must have exactly max(0, N . L) (no acne), and every pixel whose centre ray is known to
// hit must hit (no holes).
struct Lit {
    int hits = 0, lit = 0, holes = 0, acne = 0, nonFinite = 0;
};

template <class MustHit>
Lit checkLit(const std::string& text, MustHit mustHit) {
    const Scene scene = loadSceneText(text, "robust.scene");
    const Image colour = renderAov(scene, Aov::Colour), normals = renderAov(scene, Aov::Normal),
                depth = renderAov(scene, Aov::Depth);
    const int w = scene.image.width, h = scene.image.height;
    const Camera camera(scene.camera, w, h);
    Lit r;
    for (float v : colour.rgb) r.nonFinite += !std::isfinite(v);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            const float t = depth.pixel(x, y)[0];
            if (t == 0) {
                r.holes += mustHit(ray);
                continue;
            }
            ++r.hits;
            const Vec3 p = ray.at(t);
            Vec3 n = 2.0 * normals.at(x, y) - Vec3{1, 1, 1};
            if (dot(n, ray.dir) > 0) n = -n;
            const double expected = std::max(0.0, dot(normalize(n), normalize(scene.lights[0].position - p)));
            r.acne += std::fabs(colour.pixel(x, y)[0] - expected) > 5e-3;
            r.lit += expected > 0.05;
        }
    }
    return r;
}

std::string header(double s, const std::string& eye = "0, {1}, {2}") {
    return fmt::format(fmt::runtime("Image {{ Width = 64; Height = 48; }}\n"
                                    "Camera {{ Position = " + eye + "; LookAt = 0, 0, 0; FieldOfView = 50; }}\n"
                                    "Light {{ Position = {0}, {3}, {2}; }}\n"
                                    "Material {{ Id = 1; Diffuse = 1, 1, 1; }}\n"),
                       2 * s, 1.5 * s, -4 * s, 5 * s);
}

const auto anything = [](const Ray&) { return false; };

class Scales : public testing::TestWithParam<double> {};

TEST_P(Scales, EveryShapeIsLitWithoutAcneOrHoles) {
    const double s = GetParam();
    const std::string shapes[] = {
        fmt::format("Sphere {{ Center = 0, 0, 0; Radius = {}; Material.Id = 1; }}", s),
        fmt::format("Plane {{ Normal = 0, 1, 0.2; Distance = {}; Material.Id = 1; }}", 0.5 * s),
        fmt::format("Cylinder {{ Start = 0, {0}, 0; End = 0, {1}, 0; Radius = {2}; Material.Id = 1; }}", -s, s, 0.7 * s),
        fmt::format("Triangle {{ V0 = {0}, {1}, 0; V1 = {2}, {1}, 0; V2 = 0, {2}, {3}; Material.Id = 1; }}", -2 * s, -s,
                    2 * s, -s),
        // A sphere as a quadric: x^2 + y^2 + z^2 - s^2 = 0.
        fmt::format("Quadric {{ Coefficients = 1, 0, 0, 0, 1, 0, 0, 1, 0, {}; Material.Id = 1; }}", -s * s),
    };
    for (const std::string& shape : shapes) {
        const Lit r = checkLit(header(s) + shape + "\n", anything);
        EXPECT_EQ(r.nonFinite, 0) << shape;
        EXPECT_EQ(r.acne, 0) << shape;
        EXPECT_GT(r.lit, 200) << shape;
    }
}

INSTANTIATE_TEST_SUITE_P(Robustness, Scales, testing::Values(1e-4, 1e-2, 1.0, 1e3, 1e5),
                         [](const testing::TestParamInfo<double>& info) {
                             const int e = static_cast<int>(std::round(std::log10(info.param)));
                             return fmt::format("scale_1e{}{}", e < 0 ? "minus" : "", std::abs(e));
                         });

TEST(Robustness, GrazingRaysOnAPlaneLeaveNoHoles) {
    // The eye just above the floor, looking at the horizon: rays meet the plane at angles down
    // to a hundredth of a degree. Every ray going down must hit it.
    for (double s : {1e-4, 1.0, 1e5}) {
        const std::string text = fmt::format(
            "Image {{ Width = 64; Height = 48; }}\n"
            "Camera {{ Position = 0, {0}, 0; LookAt = 0, {0}, {1}; FieldOfView = 30; }}\n"
            "Light {{ Position = 0, {2}, {1}; }}\n"
            "Material {{ Id = 1; Diffuse = 1, 1, 1; }}\n"
            "Plane {{ Normal = 0, 1, 0; Distance = 0; Material.Id = 1; }}\n",
            1e-3 * s, 10 * s, 3 * s);
        const Lit r = checkLit(text, [](const Ray& ray) { return ray.dir.y < -1e-9; });
        EXPECT_EQ(r.nonFinite, 0) << s;
        EXPECT_EQ(r.holes, 0) << s;
        EXPECT_EQ(r.acne, 0) << s;
    }
}

TEST(Robustness, GrazingRaysAtSilhouettesStayFinite) {
    // A sphere exactly filling the view edge-on, and a triangle seen along its own plane.
    const std::string text =
        "Image { Width = 64; Height = 48; Samples = 4; MaxDepth = 5; }\n"
        "Camera { Position = 0, 0, -3; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
        "Light { Position = 0, 5, -3; }\n"
        "Light { Direction = 0, 0, 1; }\n"
        "Material { Id = 1; Diffuse = 1, 1, 1; Specular = 1; Shininess = 1000; Reflection = 0.5; }\n"
        "Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 1; }\n"
        "Triangle { V0 = -2, 1, 0; V1 = 2, 1, 0; V2 = 0, 1, 5; Material.Id = 1; }\n"
        "Triangle { V0 = -2, -1, -3; V1 = 2, -1, -3; V2 = 0, -1.000000001, 5; Material.Id = 1; }\n";  // a sliver
    const Scene scene = loadSceneText(text, "grazing.scene");
    for (Aov aov : {Aov::Colour, Aov::Normal, Aov::Depth}) expectFinite(renderAov(scene, aov), "grazing");
}

TEST(Robustness, ZeroThicknessQuadricClipIsAHolelessSquare) {
    // The plane y = 0 (2 G y = 0 with G = 0.5) clipped to a box with BoundsMin.y == BoundsMax.y:
    // a unit square, seen from above at an angle. Rays through its inside must hit it.
    for (double s : {1e-4, 1.0, 1e5}) {
        const std::string text =
            header(s, "0, {1}, {2}") +
            fmt::format("Quadric {{ Coefficients = 0, 0, 0, 0, 0, 0, 0.5, 0, 0, 0; BoundsMin = {0}, 0, {0}; "
                        "BoundsMax = {1}, 0, {1}; Material.Id = 1; }}\n",
                        -s, s);
        const Lit r = checkLit(text, [s](const Ray& ray) {
            if (!(ray.dir.y < 0)) return false;
            const Vec3 p = ray.at(-ray.origin.y / ray.dir.y);
            return std::fabs(p.x) < 0.98 * s && std::fabs(p.z) < 0.98 * s;
        });
        EXPECT_EQ(r.nonFinite, 0) << s;
        EXPECT_EQ(r.holes, 0) << s;
        EXPECT_EQ(r.acne, 0) << s;
        EXPECT_GT(r.hits, 100) << s;
    }
}

TEST(Robustness, CoincidentSurfacesDoNotShadowEachOther) {
    // Two spheres in the same place, a plane and a quadric that are the same plane: whichever
    // surface a ray hits, its shadow ray must not stop on the other.
    for (double s : {1e-4, 1.0, 1e5}) {
        const std::string spheres = header(s) + fmt::format("Sphere {{ Center = 0, 0, 0; Radius = {0}; Material.Id = 1; }}\n"
                                                            "Sphere {{ Center = 0, 0, 0; Radius = {0}; Material.Id = 1; }}\n",
                                                            s);
        const Lit a = checkLit(spheres, anything);
        EXPECT_EQ(a.acne, 0) << "spheres at scale " << s;
        EXPECT_GT(a.lit, 200);
        const std::string planes = header(s) + fmt::format("Plane {{ Normal = 0, 1, 0; Distance = {0}; Material.Id = 1; }}\n"
                                                           "Quadric {{ Coefficients = 0, 0, 0, 0, 0, 0, 0.5, 0, 0, {0}; "
                                                           "Material.Id = 1; }}\n",
                                                           0.5 * s);
        const Lit b = checkLit(planes, [](const Ray& ray) { return ray.dir.y < -1e-3; });
        EXPECT_EQ(b.acne, 0) << "planes at scale " << s;
        EXPECT_EQ(b.holes, 0) << "planes at scale " << s;
        EXPECT_EQ(a.nonFinite + b.nonFinite, 0);
    }
}

}  // namespace
}  // namespace raycast
