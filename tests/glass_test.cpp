// Glass: Snell's law, total internal reflection, Fresnel weights, Beer's law and shadows
// through transmissive surfaces, each against a hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/core.h>

#include "image/psnr.h"
#include "render/camera.h"
#include "render/optics.h"
#include "render/renderer.h"
#include "render/shading.h"
#include "scene/load_scene.h"
#include "render_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

void expectColour(const Colour& got, const Colour& want, double tol = 1e-12) {
    EXPECT_NEAR(got.x, want.x, tol);
    EXPECT_NEAR(got.y, want.y, tol);
    EXPECT_NEAR(got.z, want.z, tol);
}

Colour traceOne(const Scene& scene, const Ray& ray) {
    const SceneAccel accel(scene);
    const Shader shader(accel);
    std::uint64_t rays = 0;
    return shader.trace(ray, 0, rays);
}

// An opaque marker that only its ambient colour lights: what a ray hits is read off the colour.
std::string marker(const Vec3& centre, double radius, int id) {
    return fmt::format("Sphere {{ Center = {}, {}, {}; Radius = {}; Material.Id = {}; }}\n", centre.x, centre.y,
                       centre.z, radius, id);
}
constexpr const char* markers =
    "Material { Id = 1; Diffuse = 0; Ambient = 1, 0, 0; }\n"   // red
    "Material { Id = 2; Diffuse = 0; Ambient = 0, 1, 0; }\n";  // green

TEST(Glass, FresnelAtNormalIncidenceIsTheSquaredRatio) {
    for (double n : {1.33, 1.5, 2.42}) {
        const double expected = std::pow((n - 1) / (n + 1), 2);
        EXPECT_NEAR(fresnelReflectance(1, 1, 1 / n), expected, 1e-15) << n;
        EXPECT_NEAR(fresnelReflectance(1, 1, n), expected, 1e-15) << n;  // the same from inside
    }
}

TEST(Glass, FresnelAgreesWithTheAngleFormOfTheEquations) {
    // r_s = -sin(i - t) / sin(i + t), r_p = tan(i - t) / tan(i + t) (Born and Wolf 1.5.2).
    const double n = 1.5;
    for (double degrees : {10.0, 30.0, 45.0, 60.0, 80.0}) {
        const double i = degrees * M_PI / 180, t = std::asin(std::sin(i) / n);
        const double rs = std::sin(i - t) / std::sin(i + t), rp = std::tan(i - t) / std::tan(i + t);
        EXPECT_NEAR(fresnelReflectance(std::cos(i), std::cos(t), 1 / n), 0.5 * (rs * rs + rp * rp), 1e-14) << degrees;
    }
}

TEST(Glass, FresnelSplitsANormalRayBetweenReflectionAndTransmission) {
    // Glass filling z > 0 (one plane, its normal pointing out of the glass, towards -z). The
    // reflected ray meets the red marker behind the eye, the transmitted one the green one.
    const Scene scene = loadSceneText(std::string(markers) +
                                          "Material { Id = 3; Diffuse = 0; Transmission = 1; IOR = 1.5; Fresnel = true; }\n"
                                          "Plane { Normal = 0, 0, -1; Distance = 0; Material.Id = 3; }\n" +
                                          marker({0, 0, -10}, 1, 1) + marker({0, 0, 10}, 1, 2),
                                      "fresnel.scene");
    const double f = 0.04;  // ((1.5 - 1) / (1.5 + 1))^2
    expectColour(traceOne(scene, {{0, 0, -5}, {0, 0, 1}}), {f, 1 - f, 0});
}

TEST(Glass, SlabShiftsARayAsSnellsLawSays) {
    // A slab 0 < z < 2 of IOR 1.5; a ray at 40 degrees leaves parallel to itself, shifted
    // sideways by d sin(i - t) / cos t. A marker of radius 1e-6 on the predicted ray is hit; one
    // 5e-6 beside it is not.
    const double n = 1.5, d = 2, i = 40 * M_PI / 180, t = std::asin(std::sin(i) / n);
    const Vec3 dir{std::sin(i), 0, std::cos(i)};
    const Vec3 start{0, 0, -1};
    const Vec3 entry = start + (1 / dir.z) * dir;  // where the ray meets z = 0
    const Vec3 exit = entry + Vec3{d * std::tan(t), 0, d};
    const Vec3 onRay = exit + 10.0 * dir;
    const double shift = d * std::sin(i - t) / std::cos(t);
    const Vec3 unbent = entry + (d / dir.z) * dir + 10.0 * dir;  // where the ray would be without the slab
    EXPECT_NEAR(length(cross(onRay - unbent, dir)), shift, 1e-12);
    const std::string slab =
        std::string(markers) +
        "Material { Id = 3; Diffuse = 0; Transmission = 1; IOR = 1.5; }\n"
        "Plane { Normal = 0, 0, -1; Distance = 0; Material.Id = 3; }\n"  // front face, outward -z
        "Plane { Normal = 0, 0, 1; Distance = -2; Material.Id = 3; }\n";  // back face z = 2, outward +z
    expectColour(traceOne(loadSceneText(slab + marker(onRay, 1e-6, 2), "slab.scene"), {start, dir}), {0, 1, 0});
    expectColour(traceOne(loadSceneText(slab + marker(onRay + Vec3{5e-6, 0, 0}, 1e-6, 2), "slab.scene"), {start, dir}),
                 {0, 0, 0});
}

TEST(Glass, TotalInternalReflectionBeyondTheCriticalAngle) {
    // From inside glass (IOR 1.5, below the plane z = 0, normal +z out of the glass) towards the
    // plane: the critical angle is asin(1 / 1.5) = 41.8 degrees. Beyond it everything is
    // reflected onto the red marker; below it the ray leaves towards the green one.
    const double critical = std::asin(1 / 1.5);
    for (double angle : {critical + 0.01, 60 * M_PI / 180, critical - 0.01, 20 * M_PI / 180}) {
        const Vec3 start{0, 0, -1};
        const Vec3 dir{std::sin(angle), 0, std::cos(angle)};
        const Vec3 hitPoint = start + (1 / dir.z) * dir;
        const Vec3 mirrored{dir.x, 0, -dir.z};
        const std::optional<Refraction> out = refract(dir, {0, 0, -1}, 1.5);
        EXPECT_EQ(out.has_value(), angle < critical);
        const Vec3 transmitted = out ? normalize(out->direction) : Vec3{0, 0, 1};
        const Scene scene = loadSceneText(std::string(markers) +
                                              "Material { Id = 3; Diffuse = 0; Transmission = 1; IOR = 1.5; }\n"
                                              "Plane { Normal = 0, 0, 1; Distance = 0; Material.Id = 3; }\n" +
                                              marker(hitPoint + 5.0 * mirrored, 0.5, 1) +
                                              marker(hitPoint + 5.0 * transmitted, 0.5, 2),
                                          "tir.scene");
        expectColour(traceOne(scene, {start, dir}), angle > critical ? Colour{1, 0, 0} : Colour{0, 1, 0});
    }
}

TEST(Glass, BeersLawOverAKnownPath) {
    // A slab 0 < z < 2 of IOR 1 before a white background: a normal ray crosses 2 units of it,
    // less the spawn offset at the entry (2^-28 of the hit's magnitude: a relative 1e-8).
    const Colour a{0.1, 0.5, 1.0};
    const Scene scene = loadSceneText(
        "Image { Background = 1, 1, 1; }\n"
        "Material { Id = 3; Diffuse = 0; Transmission = 1; Absorption = 0.1, 0.5, 1; }\n"
        "Plane { Normal = 0, 0, -1; Distance = 0; Material.Id = 3; }\n"
        "Plane { Normal = 0, 0, 1; Distance = -2; Material.Id = 3; }\n",
        "beer.scene");
    expectColour(traceOne(scene, {{0, 0, -5}, {0, 0, 1}}), beerTransmittance(a, 2), 1e-7);
    expectColour(beerTransmittance(a, 2), {std::exp(-0.2), std::exp(-1.0), std::exp(-2.0)}, 1e-15);
    // Obliquely, at 60 degrees, the way inside is 2 / cos 60 = 4.
    expectColour(traceOne(scene, {{0, 0, -5}, {std::sin(M_PI / 3), 0, 0.5}}), beerTransmittance(a, 4), 1e-7);
}

TEST(Glass, ShadowRaysPassThroughTransmissiveSurfacesWeightedByTheirTransmission) {
    // A lit floor point under a slab 1 < y < 2 of coloured, absorbing glass: the light crosses
    // two surfaces (Transmission twice) and 1 unit inside (straight down, not refracted).
    const std::string base =
        "Light { Position = 0, 10, 0; }\n"
        "Material { Id = 1; Diffuse = 1, 1, 1; }\n"
        "Plane { Normal = 0, 1, 0; Distance = 0; Material.Id = 1; }\n";
    const std::string slab =
        "Plane { Normal = 0, 1, 0; Distance = -2; Material.Id = 3; }\n"
        "Plane { Normal = 0, -1, 0; Distance = 1; Material.Id = 3; }\n";
    const Ray down{{0, 5, -0.5}, normalize(Vec3{0, -5, 0.5})};  // sees the floor at (0, 0, 0), through the slab
    // The floor point seen directly (no slab): N.L = 1 at (0, 0, 0) straight under the light.
    const Colour lit = traceOne(loadSceneText(base, "floor.scene"), {{0, 1e-3, -0.5}, normalize(Vec3{0, -1e-3, 0.5})});
    expectColour(lit, {1, 1, 1}, 1e-9);
    const Scene clear = loadSceneText(base + "Material { Id = 3; Diffuse = 0; Transmission = 0.5, 0.25, 1; }\n" + slab,
                                      "clear.scene");
    const Scene tinted = loadSceneText(
        base + "Material { Id = 3; Diffuse = 0; Transmission = 0.5, 0.25, 1; Absorption = 0.3, 0, 2; }\n" + slab,
        "tinted.scene");
    const Scene opaque = loadSceneText(base + "Material { Id = 3; Diffuse = 0; Transmission = 0; }\n" + slab,
                                       "opaque.scene");
    // Shadow rays alone: from just above the floor point, straight up to the light.
    const SceneAccel clearAccel(clear), tintedAccel(tinted), opaqueAccel(opaque);
    std::uint64_t rays = 0;
    const Vec3 p{0, 1e-9, 0}, up{0, 1, 0};
    expectColour(Shader(clearAccel).visibility(p, up, 10, rays), {0.25, 0.0625, 1});
    expectColour(Shader(tintedAccel).visibility(p, up, 10, rays),
                 Colour{0.25, 0.0625, 1} * beerTransmittance({0.3, 0, 2}, 1), 1e-7);  // less the spawn offset
    expectColour(Shader(opaqueAccel).visibility(p, up, 10, rays), {0, 0, 0});
    // A light below the slab is not shadowed by it.
    expectColour(Shader(opaqueAccel).visibility(p, up, 0.5, rays), {1, 1, 1});
    // The whole picture: the camera ray through the slab sees the floor lit through it.
    const Colour seen = traceOne(tinted, down);
    EXPECT_GT(seen.z, 0);
    EXPECT_EQ(traceOne(opaque, down), (Colour{0, 0, 0}));
}

TEST(Glass, SphereOfIndexOneChangesNothingButTheTransmissionWeight) {
    // An IOR 1 sphere with Transmission 1 in front of the gallery changes no pixel beyond
    // rounding; with Transmission 0.5 and only ambient light, what lies behind it is seen at a
    // quarter (two surfaces). Crossing the sphere takes two levels of the ray tree, so the depth
    // limit is set beyond what the gallery's mirrors use.
    Scene without = shippedScene("gallery.scene", 96, 54);
    without.image.samples = 1;
    without.image.maxDepth = 24;
    Scene with = without;
    Material glass;
    glass.diffuse = {0, 0, 0};
    glass.transmission = {1, 1, 1};
    with.materials.push_back(glass);
    with.spheres.push_back({{0, 2.5, -6}, 2});
    with.objects.push_back({{ShapeKind::Sphere, static_cast<std::uint32_t>(with.spheres.size() - 1)},
                            static_cast<std::uint32_t>(with.materials.size() - 1)});
    EXPECT_GT(psnr(renderScene(with), renderScene(without)), 60.0);

    for (Scene* s : {&with, &without}) {
        s->lights.clear();
        for (Material& m : s->materials) m.reflection = 0;
    }
    with.materials.back().transmission = {0.5, 0.5, 0.5};
    const Image half = renderScene(with), plain = renderScene(without);
    const Camera camera(with.camera, 96, 54);
    int covered = 0;
    for (int y = 0; y < 54; ++y) {
        for (int x = 0; x < 96; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            const Vec3 toCentre = with.spheres.back().centre - ray.origin;
            const double miss = length(toCentre - dot(toCentre, ray.dir) * ray.dir);
            if (miss > 0.8 * with.spheres.back().radius) continue;  // well inside the sphere's disc
            ++covered;
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(half.pixel(x, y)[c], 0.25f * plain.pixel(x, y)[c], 1e-6f) << x << "," << y;
        }
    }
    EXPECT_GT(covered, 100);
}

TEST(Glass, NoLeaksOrAcneAtAnyScale) {
    // A glass sphere on a floor, scaled by 1e-3 and 1e4: the same picture as at scale 1.
    auto scaled = [](double s) {
        return loadSceneText(fmt::format(
            "Image {{ Width = 80; Height = 60; MaxDepth = 6; Background = 0.3, 0.4, 0.5; }}\n"
            "Camera {{ Position = 0, {0}, {1}; LookAt = 0, {2}, 0; }}\n"
            "Light {{ Position = {3}, {4}, {3}; }}\n"
            "Material {{ Id = 1; Diffuse = 0.9, 0.5, 0.3; }}\n"
            "Material {{ Id = 2; Diffuse = 0; Transmission = 0.9; IOR = 1.5; Fresnel = true; Absorption = {5}; }}\n"
            "Plane {{ Normal = 0, 1, 0; Distance = 0; Material.Id = 1; }}\n"
            "Sphere {{ Center = 0, {2}, 0; Radius = {2}; Material.Id = 2; }}\n",
            3 * s, -8 * s, 1 * s, -4 * s, 9 * s, 0.4 / s), "scaled.scene");
    };
    const Image reference = renderScene(scaled(1));
    EXPECT_GT(psnr(renderScene(scaled(1e-3)), reference), 50.0);
    EXPECT_GT(psnr(renderScene(scaled(1e4)), reference), 50.0);
}

TEST(Glass, SolidsOfEveryKindRefractAlike) {
    // The same glass ball as a sphere, an implicit and a blob of one atom (a Gaussian of sigma 1
    // at threshold exp(-1/2) is the unit sphere): rays enter and leave by the geometric normal of
    // each, whose sign each kind defines, so the pictures agree.
    const std::string common =
        "Image { Width = 48; Height = 48; MaxDepth = 4; Background = 0.2, 0.3, 0.4; }\n"
        "Camera { Position = 0, 1, -6; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
        "Light { Position = -3, 6, -4; }\n"
        "Material { Id = 1; Diffuse = 0.9, 0.6, 0.2; }\n"
        "Material { Id = 2; Diffuse = 0; Transmission = 1; IOR = 1.4; Absorption = 0.2, 0.1, 0.05; }\n"
        "Plane { Normal = 0, 1, 0; Distance = 1.2; Material.Id = 1; }\n";
    const Image sphere = renderScene(loadSceneText(common + "Sphere { Center = 0, 0, 0; Radius = 1; Material.Id = 2; }\n",
                                                   "sphere.scene"));
    const Image implicit = renderScene(loadSceneText(
        common + "Implicit { Function = \"x^2 + y^2 + z^2 - 1\"; BoundsMin = -1.1, -1.1, -1.1; "
                 "BoundsMax = 1.1, 1.1, 1.1; Material.Id = 2; }\n",
        "implicit.scene"));
    const Image blob = renderScene(loadSceneText(
        common + "Blob { Threshold = 0.6065306597126334; Material.Id = 2; Atom { Center = 0, 0, 0; Sigma = 1; } }\n",
        "blob.scene"));
    EXPECT_GT(psnr(implicit, sphere), 35.0);
    EXPECT_GT(psnr(blob, sphere), 35.0);
}

TEST(Glass, ThreadCountDoesNotChangeASingleByte) {
    const Scene scene = shippedScene("glass.scene", 96, 54);
    const Image a = renderScene(scene, 1), b = renderScene(scene, 2);
    EXPECT_TRUE(a.rgb == b.rgb);
}

}  // namespace
}  // namespace raycast
