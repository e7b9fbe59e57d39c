// Shading of one unit sphere lit by one light, each term against a hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include "render/shading.h"

namespace raycast {
namespace {

// A unit sphere at the origin seen from (0, 0, -5) along +z: the ray hits (0, 0, -1), N = (0, 0, -1).
Scene oneSphere(const Material& m) {
    Scene scene;
    scene.materials.push_back(m);
    scene.spheres.push_back({{0, 0, 0}, 1});
    scene.objects.push_back({{ShapeKind::Sphere, 0}, 1});
    return scene;
}

Colour shadeCentre(const Scene& scene) {
    const SceneAccel accel(scene);
    const Shader shader(accel);
    std::uint64_t rays = 0;
    return shader.trace({{0, 0, -5}, {0, 0, 1}}, 0, rays);
}

void expectColour(const Colour& got, const Colour& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

TEST(Shading, LambertDiffuseIsDiffuseTimesIntensityTimesCosine) {
    Material m;
    m.diffuse = {0.5, 0.25, 1.0};
    Scene scene = oneSphere(m);
    // Light at (0, 3, -4) seen from p = (0, 0, -1): L = (0, 3, -3)/|.|, N.L = 1/sqrt(2).
    Light light;
    light.position = {0, 3, -4};
    light.intensity = {1, 0.5, 2};
    scene.lights.push_back(light);
    const double cosine = 1 / std::sqrt(2.0);
    expectColour(shadeCentre(scene), Colour{0.5 * 1, 0.25 * 0.5, 1.0 * 2} * cosine);
}

TEST(Shading, AmbientIsAddedAsIs) {
    Material m;
    m.ambient = {0.1, 0.2, 0.3};
    m.diffuse = {0, 0, 0};
    Scene scene = oneSphere(m);
    expectColour(shadeCentre(scene), {0.1, 0.2, 0.3});
}

TEST(Shading, PhongSpecularUsesReflectedLightAgainstView) {
    Material m;
    m.diffuse = {0, 0, 0};
    m.specular = {1, 1, 1};
    m.shininess = 10;
    Scene scene = oneSphere(m);
    // Light along (0, sin a, -cos a) from p with a = 30 degrees: R = reflect(-L, N) makes angle a with V = N.
    const double a = M_PI / 6;
    Light light;
    light.position = Vec3{0, 0, -1} + 100.0 * Vec3{0, std::sin(a), -std::cos(a)};
    scene.lights.push_back(light);
    const double expected = std::pow(std::cos(a), 10);
    expectColour(shadeCentre(scene), {expected, expected, expected}, 1e-9);
}

TEST(Shading, OccludedLightContributesNothing) {
    Material m;
    m.diffuse = {1, 1, 1};
    m.ambient = {0.05, 0.05, 0.05};
    Scene scene = oneSphere(m);
    Light light;
    light.position = {0, 10, -11};  // from p = (0, 0, -1): N.L = 1/sqrt(2)
    scene.lights.push_back(light);
    const double lit = 0.05 + 1 / std::sqrt(2.0);
    expectColour(shadeCentre(scene), {lit, lit, lit});
    // A small sphere halfway along the shadow ray, away from the camera ray.
    scene.spheres.push_back({{0, 5, -6}, 0.5});
    scene.objects.push_back({{ShapeKind::Sphere, 1}, 1});
    expectColour(shadeCentre(scene), {0.05, 0.05, 0.05});
}

TEST(Shading, LightBehindTheSurfaceIsNotSeen) {
    Material m;
    Scene scene = oneSphere(m);
    Light light;
    light.position = {0, 0, 10};  // behind the sphere
    scene.lights.push_back(light);
    expectColour(shadeCentre(scene), {0, 0, 0});
}

TEST(Shading, DirectionalLightTravelsAlongItsDirection) {
    Material m;
    m.diffuse = {1, 1, 1};
    Scene scene = oneSphere(m);
    Light light;
    light.kind = Light::Kind::Directional;
    light.direction = normalize(Vec3{0, -1, 1});  // towards +z and down: L = (0, 1, -1)/sqrt 2
    scene.lights.push_back(light);
    const double c = 1 / std::sqrt(2.0);
    expectColour(shadeCentre(scene), {c, c, c});
}

TEST(Shading, MirrorReflectionAddsReflectedBackground) {
    Material m;
    m.diffuse = {0, 0, 0};
    m.reflection = 0.5;
    Scene scene = oneSphere(m);
    scene.image.background = {0.2, 0.4, 0.8};
    // The reflected ray goes back along -z and misses everything: 0.5 * background.
    expectColour(shadeCentre(scene), {0.1, 0.2, 0.4});
    scene.image.maxDepth = 0;  // no reflection rays at all
    expectColour(shadeCentre(scene), {0, 0, 0});
}

TEST(Shading, ReflectionsRecurseUntilMaxDepth) {
    // Two parallel mirror planes facing each other: a ray bouncing between them gains 0.5^k each
    // time it returns; each surface adds its own ambient 1. With MaxDepth = 3 the sum is 1 + 0.5 + 0.25 + 0.125.
    Scene scene;
    Material m;
    m.diffuse = {0, 0, 0};
    m.ambient = {1, 1, 1};
    m.reflection = 0.5;
    scene.materials.push_back(m);
    scene.planes.push_back({{0, 0, 1}, -1});   // z = 1
    scene.planes.push_back({{0, 0, 1}, 1});    // z = -1
    scene.objects.push_back({{ShapeKind::Plane, 0}, 1});
    scene.objects.push_back({{ShapeKind::Plane, 1}, 1});
    scene.image.maxDepth = 3;
    const SceneAccel accel(scene);
    const Shader shader(accel);
    std::uint64_t rays = 0;
    expectColour(shader.trace({{0, 0, 0}, {0, 0, 1}}, 0, rays), {1.875, 1.875, 1.875});
    EXPECT_EQ(rays, 4u);  // the primary ray and three reflections, no lights
}

TEST(Shading, MissReturnsBackground) {
    Scene scene = oneSphere(Material{});
    scene.image.background = {0.3, 0.2, 0.1};
    const SceneAccel accel(scene);
    const Shader shader(accel);
    std::uint64_t rays = 0;
    expectColour(shader.trace({{0, 0, -5}, {0, 1, 0}}, 0, rays), {0.3, 0.2, 0.1});
}

}  // namespace
}  // namespace raycast
