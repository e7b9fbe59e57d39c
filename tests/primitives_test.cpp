// Box, Torus, Cone and Disc: analytic hits, and each against an equivalent surface of another
// kind (an Implicit, a clipped Quadric, the Cylinder) ray for ray over a camera's pixels: the
// same silhouette (hit or miss) and, where both hit, the same point and normals within 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <fmt/core.h>

#include "geometry/box.h"
#include "geometry/cone.h"
#include "geometry/cylinder.h"
#include "geometry/disc.h"
#include "geometry/implicit.h"
#include "geometry/quadric.h"
#include "geometry/torus.h"
#include "geometry_expect.h"
#include "render/camera.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

struct Agreement {
    int pixels = 0, hits = 0, silhouetteDifferences = 0;
};

// Primary rays of a W x H camera at `eye` looking at `target`, against both surfaces.
template <class A, class B>
Agreement compare(const A& a, const B& b, const Vec3& eye, const Vec3& target, int w = 160, int h = 120) {
    CameraSettings settings;
    settings.position = eye;
    settings.lookAt = target;
    settings.up = std::fabs(normalize(target - eye).y) > 0.99 ? Vec3{0, 0, 1} : Vec3{0, 1, 0};
    settings.fovY = 40;
    const Camera camera(settings, w, h);
    Agreement result;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            SurfaceHit ha, hb;
            const bool hitA = intersect(a, ray, 0, inf, ha), hitB = intersect(b, ray, 0, inf, hb);
            ++result.pixels;
            if (hitA != hitB) {
                ++result.silhouetteDifferences;
                continue;
            }
            if (!hitA) continue;
            ++result.hits;
            EXPECT_NEAR(ha.t, hb.t, 1e-8 * hb.t) << x << "," << y;
            const Vec3 na = normalAt(a, ray.at(ha.t), ha), nb = normalAt(b, ray.at(hb.t), hb);
            // Both outward, or an open surface's inside: the same up to orientation for a quadric.
            const Vec3 nbSigned = dot(na, nb) < 0 ? -nb : nb;
            EXPECT_NEAR(length(na - nbSigned), 0, 1e-6) << x << "," << y;
        }
    }
    return result;
}

Implicit implicit(const std::string& f, const Aabb& box) {
    return Implicit{compileExpression(f, SourceLocation{"t.scene", 1, 1}), box};
}

// --- Box ---

TEST(BoxIntersect, FacesAndNormals) {
    const Box box{{-1, -2, -3}, {1, 2, 3}};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(box, Ray{{-5, 0, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    EXPECT_EQ(normalAt(box, {-1, 0, 0}, hit), (Vec3{-1, 0, 0}));
    ASSERT_TRUE(intersect(box, Ray{{0, 0, 10}, {0, 0, -2}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 3.5);
    EXPECT_EQ(normalAt(box, {0, 0, 3}, hit), (Vec3{0, 0, 1}));
    // From inside: the face it leaves by, with the outward normal.
    ASSERT_TRUE(intersect(box, Ray{{0, 0, 0}, {0, 1, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 2);
    EXPECT_EQ(normalAt(box, {0, 2, 0}, hit), (Vec3{0, 1, 0}));
    // Misses: beside it, parallel outside a slab, behind the eye, beyond tMax.
    EXPECT_FALSE(intersect(box, Ray{{-5, 2.5, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(box, Ray{{-5, 0, 0}, {-1, 0, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(box, Ray{{-5, 0, 0}, {1, 0.6, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(box, Ray{{-5, 0, 0}, {1, 0, 0}}, 0, 3.9, hit));
    EXPECT_EQ(bounds(box).lo, (Vec3{-1, -2, -3}));
    EXPECT_LT(solidDistance(box, {0, 0, 0}), 0);
    EXPECT_DOUBLE_EQ(solidDistance(box, {3, 0, 0}), 2);
}

TEST(BoxIntersect, MatchesTheImplicitCube) {
    const Box box{{-1, -1, -1}, {1, 1, 1}};
    const Implicit cube = implicit("max(max(abs(x), abs(y)), abs(z)) - 1", {{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}});
    const Agreement r = compare(box, cube, {3, 4, -5}, {0, 0, 0});
    EXPECT_EQ(r.silhouetteDifferences, 0);
    EXPECT_GT(r.hits, 2000);
}

// --- Torus ---

const char* const torusFunction = "(x^2 + y^2 + z^2 + 4 - 0.25)^2 - 16 * (x^2 + z^2)";  // R = 2, r = 0.5

TEST(TorusIntersect, AnalyticRoots) {
    const Torus torus{{0, 0, 0}, {0, 1, 0}, 2, 0.5};
    SurfaceHit hit;
    // Along the x axis the ray crosses the tube at x = -2.5, -1.5, 1.5, 2.5.
    ASSERT_TRUE(intersect(torus, Ray{{-10, 0, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 7.5, 1e-12);
    expectNear(normalAt(torus, {-2.5, 0, 0}, hit), {-1, 0, 0}, 1e-15);
    ASSERT_TRUE(intersect(torus, Ray{{-10, 0, 0}, {1, 0, 0}}, 7.5, inf, hit));
    EXPECT_NEAR(hit.t, 8.5, 1e-12);
    ASSERT_TRUE(intersect(torus, Ray{{-10, 0, 0}, {1, 0, 0}}, 8.5, inf, hit));
    EXPECT_NEAR(hit.t, 11.5, 1e-12);
    // Down the hole and far off: no root.
    EXPECT_FALSE(intersect(torus, Ray{{0, 10, 0}, {0, -1, 0}}, 0, inf, hit));
    EXPECT_FALSE(intersect(torus, Ray{{0, 10, 2.6}, {0, -1, 0}}, 0, inf, hit));
    // Down through the tube's top and bottom at x = 2: y = 0.5 then -0.5.
    ASSERT_TRUE(intersect(torus, Ray{{2, 10, 0}, {0, -2, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 4.75, 1e-12);
    expectNear(normalAt(torus, {2, 0.5, 0}, hit), {0, 1, 0}, 1e-12);
    // A tilted axis and an origin 1e4 away keep the roots to the last digits.
    const Torus tilted{{1, 2, 3}, normalize(Vec3{1, 1, 0}), 2, 0.5};
    ASSERT_TRUE(intersect(tilted, Ray{{1, 2, 3 - 1e4}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 1e4 - 2.5, 1e-8);
}

TEST(TorusIntersect, GrazingRaysAreNotMissedNorInvented) {
    const Torus torus{{0, 0, 0}, {0, 1, 0}, 2, 0.5};
    SurfaceHit hit;
    // Rays along z at height y just below and above the top of the tube (y = 0.5 at x = 2).
    for (double gap : {1e-3, 1e-6, 1e-9}) {
        EXPECT_TRUE(intersect(torus, Ray{{2, 0.5 - gap, -10}, {0, 0, 1}}, 0, inf, hit)) << gap;
        EXPECT_FALSE(intersect(torus, Ray{{2, 0.5 + gap, -10}, {0, 0, 1}}, 0, inf, hit)) << gap;
        // Past the outer equator, x = 2.5: tangent to the outside of the ring.
        EXPECT_TRUE(intersect(torus, Ray{{2.5 - gap, 0, -10}, {0, 0, 1}}, 0, inf, hit)) << gap;
        EXPECT_FALSE(intersect(torus, Ray{{2.5 + gap, 0, -10}, {0, 0, 1}}, 0, inf, hit)) << gap;
    }
}

TEST(TorusIntersect, SameSilhouetteAsTheImplicitTorus) {
    const Torus torus{{0, 0, 0}, {0, 1, 0}, 2, 0.5};
    const Implicit reference = implicit(torusFunction, {{-2.6, -0.6, -2.6}, {2.6, 0.6, 2.6}});
    for (const Vec3 eye : {Vec3{0, 3, -8}, Vec3{0, 0.01, -9}, Vec3{0, 9, 0.01}, Vec3{6, 1, 5}}) {
        const Agreement r = compare(torus, reference, eye, {0, 0, 0});
        EXPECT_EQ(r.silhouetteDifferences, 0) << eye.x << "," << eye.y << "," << eye.z;
        EXPECT_GT(r.hits, 500);
    }
}

// --- Cone ---

// The cone of radius r(y) = 0.5 (y + ya) about the y axis as a quadric x^2 + z^2 - (y + ya)^2 / 4
// = 0, clipped to the slab 0 <= y <= 2.
Quadric coneQuadric(double ya, double rMax) {
    const double k2 = 0.25;
    Quadric q{1, 0, 0, 0, -k2, 0, -k2 * ya, 1, 0, -k2 * ya * ya};
    q.clipped = true;
    q.box = Aabb{{-rMax - 0.01, 0, -rMax - 0.01}, {rMax + 0.01, 2, rMax + 0.01}};
    return q;
}

TEST(ConeIntersect, UncappedMatchesTheQuadricCone) {
    const Cone truncated{{0, 0, 0}, {0, 2, 0}, 0.5, 1.5, false};  // r = 0.5 (y + 1)
    const Agreement r = compare(truncated, coneQuadric(1, 1.5), {2, 4, -6}, {0, 1, 0});
    EXPECT_EQ(r.silhouetteDifferences, 0);
    EXPECT_GT(r.hits, 1000);
}

TEST(ConeIntersect, PointedConeMatchesTheQuadricAndHasAnApexNormal) {
    const Cone pointed{{0, 0, 0}, {0, 2, 0}, 0, 1, false};  // r = 0.5 y, apex at the origin
    for (const Vec3 eye : {Vec3{2, -3, -6}, Vec3{0, -8, 0.01}, Vec3{3, 1, -4}}) {
        const Agreement r = compare(pointed, coneQuadric(0, 1), eye, {0, 1, 0});
        EXPECT_EQ(r.silhouetteDifferences, 0) << eye.y;
    }
    SurfaceHit hit;
    ASSERT_TRUE(intersect(pointed, Ray{{0, -5, 0}, {0, 1, 0}}, 0, inf, hit));  // straight at the apex
    EXPECT_DOUBLE_EQ(hit.t, 5);
    EXPECT_EQ(normalAt(pointed, {0, 0, 0}, hit), (Vec3{0, -1, 0}));
}

TEST(ConeIntersect, EqualRadiiAreTheCylinder) {
    const Cone cone{{0, 0, 0}, {1, 2, 0.5}, 0.7, 0.7, true};
    const Cylinder cylinder{{0, 0, 0}, {1, 2, 0.5}, 0.7, true};
    const Agreement r = compare(cone, cylinder, {4, 3, -5}, {0.5, 1, 0.25});
    EXPECT_EQ(r.silhouetteDifferences, 0);
    EXPECT_GT(r.hits, 1000);
}

TEST(ConeIntersect, CapsAndSide) {
    const Cone cone{{0, 0, 0}, {0, 2, 0}, 1, 0.5, true};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(cone, Ray{{0.2, -5, 0}, {0, 1, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 5);
    EXPECT_EQ(hit.part, Cone::startCap);
    EXPECT_EQ(normalAt(cone, {0.2, 0, 0}, hit), (Vec3{0, -1, 0}));
    ASSERT_TRUE(intersect(cone, Ray{{0.2, 5, 0}, {0, -1, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 3);
    EXPECT_EQ(hit.part, Cone::endCap);
    // The side at height 1 has radius 0.75; its outward normal leans up by the slope 1/4.
    ASSERT_TRUE(intersect(cone, Ray{{-5, 1, 0}, {1, 0, 0}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, 4.25, 1e-14);
    expectNear(normalAt(cone, {-0.75, 1, 0}, hit), normalize(Vec3{-1, 0.25, 0}), 1e-15);
    EXPECT_LT(solidDistance(cone, {0, 1, 0}), 0);
    EXPECT_GT(solidDistance(cone, {0, 2.1, 0}), 0);
}

// --- Disc ---

TEST(DiscIntersect, AnnulusHitsAndMisses) {
    const Disc ring{{0, 1, 0}, {0, 1, 0}, 2, 1};
    SurfaceHit hit;
    ASSERT_TRUE(intersect(ring, Ray{{1.5, 5, 0}, {0, -1, 0}}, 0, inf, hit));
    EXPECT_DOUBLE_EQ(hit.t, 4);
    EXPECT_EQ(normalAt(ring, {1.5, 1, 0}, hit), (Vec3{0, 1, 0}));
    ASSERT_TRUE(intersect(ring, Ray{{0, -1, -1.5}, {0, 1, 0}}, 0, inf, hit));  // from below
    EXPECT_DOUBLE_EQ(hit.t, 2);
    EXPECT_FALSE(intersect(ring, Ray{{0.5, 5, 0}, {0, -1, 0}}, 0, inf, hit));   // the hole
    EXPECT_FALSE(intersect(ring, Ray{{2.5, 5, 0}, {0, -1, 0}}, 0, inf, hit));   // outside
    EXPECT_FALSE(intersect(ring, Ray{{-5, 1, 0}, {1, 0, 0}}, 0, inf, hit));     // in its plane
    const Disc full{{0, 0, 0}, normalize(Vec3{0, 0, 1}), 1, 0};
    EXPECT_TRUE(intersect(full, Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf, hit));       // the centre
    const Aabb b = bounds(Disc{{0, 0, 0}, {0, 0, 1}, 2, 0});
    expectNear(b.lo, {-2, -2, 0}, 0);
    expectNear(b.hi, {2, 2, 0}, 0);
}

TEST(DiscIntersect, IsThePlaneWithinTheRadius) {
    // The disc of radius 1 in the plane z = 0 is hit exactly where the ray's crossing of the
    // plane lies within the unit circle.
    const Disc disc{{0, 0, 0}, {0, 0, 1}, 1, 0};
    CameraSettings settings;
    settings.position = {0.3, 0.2, -4};
    settings.lookAt = {0, 0, 0};
    const Camera camera(settings, 80, 60);
    int inside = 0;
    for (int y = 0; y < 60; ++y) {
        for (int x = 0; x < 80; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            SurfaceHit hit;
            const bool hitDisc = intersect(disc, ray, 0, inf, hit);
            const double t = -ray.origin.z / ray.dir.z;
            const Vec3 p = ray.at(t);
            const double r2 = p.x * p.x + p.y * p.y;
            if (std::fabs(r2 - 1) < 1e-9) continue;
            EXPECT_EQ(hitDisc, r2 < 1) << x << "," << y;
            inside += r2 < 1;
        }
    }
    EXPECT_GT(inside, 300);
}

}  // namespace
}  // namespace raycast
