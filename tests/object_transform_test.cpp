// Scale, Rotate and Translate on every kind of object: a scaled object seen from as many times as
// far is the same picture, mirrored objects keep outward normals, and a blob under a non-uniform
// scale is the exactly stretched surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/core.h>

#include "accel/scene_accel.h"
#include "geometry_expect.h"
#include "render/renderer.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

// One object of each kind about the origin, of size about 1.
const char* const objects[] = {
    "Box { Min = -0.8, -0.6, -0.7; Max = 0.8, 0.6, 0.7; Rotate = 10, 30, 0; }",
    "Torus { Center = 0, 0, 0; MajorRadius = 0.9; MinorRadius = 0.3; Rotate = 40, 0, 0; }",
    "Cone { Start = 0, -0.8, 0; End = 0, 0.8, 0; StartRadius = 0.8; EndRadius = 0; }",
    "Disc { Center = 0, 0, 0; Normal = 0.2, 1, -0.5; Radius = 1; InnerRadius = 0.4; }",
    "Cylinder { Start = -0.7, 0, 0; End = 0.7, 0.2, 0; Radius = 0.5; }",
    "Blob { Threshold = 0.5; Atom { Center = -0.4, 0, 0; Sigma = 0.4; } Atom { Center = 0.4, 0, 0; Sigma = 0.4, 0.6, 0.4; } }",
    "Implicit { Function = \"x^4 + y^4 + z^4 - 0.5\"; BoundsMin = -1, -1, -1; BoundsMax = 1, 1, 1; }",
    "Difference { Box { Min = -0.8, -0.8, -0.8; Max = 0.8, 0.8, 0.8; } Sphere { Center = 0, 0, -0.8; Radius = 0.6; } }",
};

std::string sceneAt(const std::string& object, double s) {
    return fmt::format("Image {{ Width = 64; Height = 48; }}\n"
                       "Camera {{ Position = {0}, {1}, {2}; LookAt = 0, 0, 0; FieldOfView = 40; }}\n"
                       "Light {{ Position = {3}, {4}, {5}; }}\n"
                       "Material {{ Id = 1; Diffuse = 0.9, 0.7, 0.5; Specular = 0.3; }}\n"
                       "Plane {{ Normal = 0, 1, 0; Distance = {6}; }}\n"
                       "{7}\n",
                       1.5 * s, 2 * s, -4 * s, 3 * s, 6 * s, -4 * s, 1.2 * s,
                       object.substr(0, object.rfind('}')) + fmt::format(" Scale = {}; Material.Id = 1; }}", s));
}

class ScaledObject : public testing::TestWithParam<const char*> {};

TEST_P(ScaledObject, FromAsManyTimesAsFarIsTheSamePicture) {
    const Scene near = loadSceneText(sceneAt(GetParam(), 1), "near.scene");
    const Scene far = loadSceneText(sceneAt(GetParam(), 3), "far.scene");
    const SceneAccel a(near), b(far);
    const Image ia = render(a), ib = render(b);
    int different = 0;
    for (std::size_t i = 0; i < ia.rgb.size(); ++i) different += std::fabs(ia.rgb[i] - ib.rgb[i]) > 1e-6;
    EXPECT_EQ(different, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(EveryKind, ScaledObject, testing::ValuesIn(objects));

TEST(MirroredObject, KeepsOutwardNormals) {
    for (const char* object : objects) {
        if (std::string(object).starts_with("Disc")) continue;  // a disc has no outside
        for (const char* scale : {"-1, 1, 1", "1, -2, 0.5", "-1, -1, -1"}) {
            std::string text(object);
            text = text.substr(0, text.rfind('}')) + fmt::format(" Scale = {}; }}", scale);
            const Scene scene = loadSceneText(text, "t.scene");
            const SceneAccel accel(scene);
            int hits = 0;
            for (int i = 0; i < 64; ++i) {
                const double a = i * 0.7, b = i * 0.31;
                const Vec3 eye = 5.0 * Vec3{std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)};
                const Ray ray{eye, normalize(Vec3{0.1 * std::sin(3.0 * i), 0.1 * std::cos(5.0 * i), 0} - eye)};
                Hit hit;
                if (!accel.intersect(ray, 0, inf, hit)) continue;
                ++hits;
                const SurfaceDetail d = accel.surfaceAt(hit, ray.at(hit.surface.t));
                EXPECT_LT(dot(d.normal, ray.dir), 0) << object << " scale " << scale << " ray " << i;
                EXPECT_NEAR(length(d.normal), 1, 1e-12);
            }
            EXPECT_GE(hits, 16) << object << " scale " << scale;  // most rays go through a torus's hole
        }
    }
}

TEST(ScaledBlob, IsTheExactlyStretchedSurface) {
    // exp(-r^2 / 2) = exp(-1/2) at r = 1: the unit sphere, stretched to the ellipsoid
    // x^2/4 + y^2 + 4 z^2 = 1 and moved by (1, 0, 0).
    const Scene scene = loadSceneText("Blob { Threshold = 0.60653065971263342; Atom { Center = 0, 0, 0; Sigma = 1; }\n"
                                      "       Scale = 2, 1, 0.5; Translate = 1, 0, 0; }",
                                      "t.scene");
    const SceneAccel accel(scene);
    const auto hitAt = [&](const Ray& ray) {
        Hit hit;
        EXPECT_TRUE(accel.intersect(ray, 0, inf, hit));
        return std::pair{hit.surface.t, accel.surfaceAt(hit, ray.at(hit.surface.t)).normal};
    };
    EXPECT_NEAR(hitAt(Ray{{-9, 0, 0}, {1, 0, 0}}).first, 8, 1e-8);
    EXPECT_NEAR(hitAt(Ray{{1, 9, 0}, {0, -1, 0}}).first, 8, 1e-8);
    EXPECT_NEAR(hitAt(Ray{{1, 0, -9}, {0, 0, 1}}).first, 8.5, 1e-8);
    // At (1 + 2 cos 30, sin 30, 0) the normal is along (x / 4, y, 4 z) = (cos 30 / 2, sin 30, 0).
    const double c = std::cos(std::numbers::pi / 6), s = 0.5;
    const auto [t, n] = hitAt(Ray{{1 + 2 * c, s + 5, 0}, {0, -1, 0}});
    EXPECT_NEAR(t, 5, 1e-8);
    expectNear(n, normalize(Vec3{c / 2, s, 0}), 1e-8);
}

}  // namespace
}  // namespace raycast
