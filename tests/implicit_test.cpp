// Implicit surfaces by interval root isolation: agreement with the analytic sphere, thin parts
// and close roots that a fixed-step march would skip, the first root rather than a later one,
// tangent rays, the box clip, and exact normals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/implicit.h"
#include "geometry/sphere.h"
#include "geometry_expect.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

Implicit implicit(const char* f, double half = 1.5) {
    return Implicit{compileExpression(f, SourceLocation{"t.scene", 1, 1}), Aabb{{-half, -half, -half}, {half, half, half}}};
}

Vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return normalize(Vec3{n(rng), n(rng), n(rng)});
}

TEST(ImplicitIntersect, UnitSphereMatchesSphere) {
    const Implicit f = implicit("x^2 + y^2 + z^2 - 1");
    const Sphere sphere{{0, 0, 0}, 1};
    std::mt19937 rng(3);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 origin = 4.0 * randomUnit(rng);
        const Vec3 dir = normalize(randomUnit(rng) * 0.3 - origin / 4.0);
        const Ray ray{origin, dir};
        SurfaceHit a, b;
        const bool hitA = intersect(f, ray, 0, inf, a);
        const bool hitB = intersect(sphere, ray, 0, inf, b);
        // A ray within 1e-7 of tangency may go either way.
        const double miss = length(cross(origin, dir)) - 1;
        if (std::fabs(miss) < 1e-7) continue;
        ASSERT_EQ(hitA, hitB) << i;
        if (!hitA) continue;
        ++hits;
        EXPECT_NEAR(a.t, b.t, 1e-9 * b.t);
        expectNear(normalAt(f, ray.at(a.t), a), normalAt(sphere, ray.at(b.t), b), 1e-9);
    }
    EXPECT_GT(hits, 500);
}

TEST(ImplicitIntersect, RayFromInsideFindsTheFarSide) {
    SurfaceHit hit;
    ASSERT_TRUE(intersect(implicit("x^2 + y^2 + z^2 - 1"), Ray{{0, 0, 0}, {0, 1, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 1, 1e-12);
}

TEST(ImplicitIntersect, ThinShellIsFound) {
    // A spherical shell 3e-3 thick in a box 3 across (1e-3 of the box), hit at every angle,
    // including rays that only graze it.
    const double h = 1.5e-3;
    const Implicit shell = implicit("abs(sqrt(x^2 + y^2 + z^2) - 1) - 0.0015");
    for (int i = 0; i <= 200; ++i) {
        const double offset = (1 + h) * i / 200.0 - 1e-9;  // distance of the ray from the centre
        const Ray ray{{offset, 0, -3}, {0, 0, 1}};
        SurfaceHit hit;
        ASSERT_TRUE(intersect(shell, ray, 0, inf, hit)) << offset;
        const double r = 1 + h;
        EXPECT_NEAR(hit.t, 3 - std::sqrt(r * r - offset * offset), 1e-9) << offset;
    }
    SurfaceHit hit;
    EXPECT_FALSE(intersect(shell, Ray{{1 + h + 1e-6, 0, -3}, {0, 0, 1}}, 0, inf, hit));
}

TEST(ImplicitIntersect, ThinSlabIsFoundObliquely) {
    const Implicit slab = implicit("abs(x + 0.3*y - 0.2) - 0.0005", 1.0);  // 1e-3 thick across x
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (int i = 0; i < 500; ++i) {
        const Ray ray{{-2, u(rng), u(rng)}, normalize(Vec3{1, u(rng), u(rng)})};  // stays in the box
        SurfaceHit hit;
        ASSERT_TRUE(intersect(slab, ray, 0, inf, hit)) << i;
        const Vec3 p = ray.at(hit.t);
        EXPECT_NEAR(std::fabs(p.x + 0.3 * p.y - 0.2), 0.0005, 1e-10);
        EXPECT_LT(p.x + 0.3 * p.y - 0.2, 0);  // the near face
    }
}

TEST(ImplicitIntersect, TwoRootsCloserThanANaiveStep) {
    // Roots at x = 0.5 - 1e-5 and 0.5 + 1e-5, with f < 0 only between them.
    SurfaceHit hit;
    const Implicit pair = implicit("(x - 0.5)^2 - 1e-10", 1.0);
    ASSERT_TRUE(intersect(pair, Ray{{-2, 0.1, 0.2}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 2.5 - 1e-5, 1e-12);
    ASSERT_TRUE(intersect(pair, Ray{{-2, 0.1, 0.2}, {1, 0, 0}}, hit.t + 1e-9, inf, hit));
    EXPECT_NEAR(hit.t, 2.5 + 1e-5, 1e-12);
}

TEST(ImplicitIntersect, FirstRootNotALaterOne) {
    // sin(10 x) has seven roots in [-1, 1]; from the left the first is x = -3 pi / 10.
    SurfaceHit hit;
    const Implicit waves = implicit("sin(10*x) + 0*y", 1.0);
    ASSERT_TRUE(intersect(waves, Ray{{-2, 0, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 2 - 0.3 * std::numbers::pi, 1e-12);
    ASSERT_TRUE(intersect(waves, Ray{{2, 0, 0}, {-1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 2 - 0.3 * std::numbers::pi, 1e-12);
}

TEST(ImplicitIntersect, TangentRays) {
    const Implicit f = implicit("x^2 + y^2 + z^2 - 1");
    SurfaceHit hit;
    ASSERT_TRUE(intersect(f, Ray{{1 - 1e-9, 0, -3}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 3, 1e-4);
    EXPECT_FALSE(intersect(f, Ray{{1 + 1e-6, 0, -3}, {0, 0, 1}}, 0, inf, hit));
}

TEST(ImplicitIntersect, ClippedToTheBox) {
    const Implicit plane = implicit("z - 0.25", 1.0);  // bounded to [-1, 1]^3
    SurfaceHit hit;
    ASSERT_TRUE(intersect(plane, Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 3.25, 1e-12);
    EXPECT_FALSE(intersect(plane, Ray{{1.5, 0.5, -3}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_FALSE(intersect(plane, Ray{{0.5, 0.5, -3}, {0, 0, 1}}, 0, 3.2, hit));  // beyond tMax
    EXPECT_EQ(bounds(plane).hi.x, 1);
}

TEST(ImplicitIntersect, UndefinedRegionsAreEmpty) {
    // sqrt is undefined for x < 0: the surface sqrt(x) - 0.5 = 0 is only the plane x = 0.25.
    SurfaceHit hit;
    ASSERT_TRUE(intersect(implicit("sqrt(x) - 0.5 + 0*y", 1.0), Ray{{-2, 0, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 2.25, 1e-11);
}

TEST(ImplicitNormal, TorusGradientIsExact) {
    // (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2), R = 1, r = 0.4: the normal at a point is the
    // direction from the nearest point of the core circle.
    const Implicit torus = implicit("(x^2 + y^2 + z^2 + 0.84)^2 - 4*(x^2 + y^2)");
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
    for (int i = 0; i < 100; ++i) {
        const double u = angle(rng), v = angle(rng);
        const Vec3 core{std::cos(u), std::sin(u), 0};
        const Vec3 n{std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
        const Vec3 p = core + 0.4 * n;
        expectNear(normalAt(torus, p, SurfaceHit{}), n, 1e-12);
        // and the ray towards the point from outside finds it
        const Ray ray{p + 0.5 * n, -n};
        SurfaceHit hit;
        ASSERT_TRUE(intersect(torus, ray, 0, inf, hit));
        EXPECT_NEAR(hit.t, 0.5, 1e-10);
    }
}

TEST(ImplicitNormal, GradientAgreesWithFiniteDifferences) {
    const Implicit f = implicit("sin(2*x)*cos(3*y) + z^3 - exp(-x*z)");
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 100; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        const Vec3 g = gradient(f.f, p);
        const double h = 1e-6;
        for (int k = 0; k < 3; ++k) {
            Vec3 a = p, b = p;
            a[k] -= h;
            b[k] += h;
            const double fd = (f.f.eval(b.x, b.y, b.z) - f.f.eval(a.x, a.y, a.z)) / (2 * h);
            EXPECT_NEAR(g[k], fd, 1e-7 * (1 + std::fabs(fd)));
        }
    }
}

std::string sceneError(const std::string& text) {
    try {
        loadSceneText(text, "i.scene");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(ImplicitScene, FunctionAndBox) {
    const Scene scene = loadSceneText(
        "Implicit { Function = \"x^2 + y^2 + z^2 - 1\"; BoundsMin = -2, -2, -2; BoundsMax = 2, 2, 2; }", "i.scene");
    ASSERT_EQ(scene.implicits.size(), 1u);
    EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::Implicit);
    EXPECT_EQ(scene.implicits[0].f.eval(1.0, 2.0, 2.0), 8);
    EXPECT_EQ(bounds(scene.implicits[0]).lo.y, -2);
}

TEST(ImplicitScene, ErrorsPointInsideTheString) {
    // The string opens at column 14 of line 3, so its 7th character is at column 21.
    EXPECT_EQ(sceneError("// torus\nImplicit {\n  Function = \"x^2 + foo(y)\"; BoundsMin = -1, -1, -1; BoundsMax = 1, 1, 1; }"),
              "i.scene:3:21: error: in Function: unknown name 'foo'; did you mean 'cos'?");
    EXPECT_EQ(sceneError("Implicit { Function = \"max(x, (y)\"; BoundsMin = -1, -1, -1; BoundsMax = 1, 1, 1; }"),
              "i.scene:1:27: error: in Function: unbalanced parentheses: this '(' has no matching ')'");
    EXPECT_EQ(sceneError("Implicit { Function = \"x\"; BoundsMin = -1, -1, -1; }"),
              "i.scene:1:1: error: missing required key 'BoundsMax' in Implicit");
    EXPECT_EQ(sceneError("Implicit { Function = 3; BoundsMin = -1, -1, -1; BoundsMax = 1, 1, 1; }"),
              "i.scene:1:23: error: 'Function' expects a quoted string, found 3");
    EXPECT_EQ(sceneError("Implicit { Function = \"x\"; BoundsMin = 1, -1, -1; BoundsMax = 0, 1, 1; }"),
              "i.scene:1:40: error: 'BoundsMin' must not exceed 'BoundsMax' (x: 1 > 0)");
}

}  // namespace
}  // namespace raycast
