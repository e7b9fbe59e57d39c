// Gaussian blobs: one term is a sphere (or an ellipsoid) of radius sigma sqrt(2 ln(a / T)); close
// atoms merge without cracks; negative strengths carve; and a brute-force march with tiny fixed
// steps finds no pixel that the interval caster misses.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "accel/scene_accel.h"
#include "geometry/blob.h"
#include "geometry/fast_exp.h"
#include "geometry/sphere.h"
#include "geometry_expect.h"
#include "placed_blob.h"
#include "render/renderer.h"
#include "scene/load_scene.h"
#include "shipped_scene.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

Vec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n;
    return normalize(Vec3{n(rng), n(rng), n(rng)});
}

// The blob's interval bounds rely on fastExpError bounding the fast exp's relative error: measured
// against long double (11 more bits), one double at a time and four at once, it stays below half
// of it (fast_exp.h derives 6e-16).
TEST(BlobFastExp, RelativeErrorIsWithinItsStatedBound) {
    double worst = 0;
    for (double x = -707.9; x <= 0; x += 0.0137) {
        const Double4 four = expNonPositive(Double4{x, x / 2, x / 3, x / 7});
        const double args[] = {x, x / 2, x / 3, x / 7};
        for (int k = 0; k < 4; ++k) {
            const long double exact = std::exp(static_cast<long double>(args[k]));
            worst = std::max(worst, static_cast<double>(std::fabs(four[k] / exact - 1)));
            if (k == 0) worst = std::max(worst, static_cast<double>(std::fabs(expNonPositive(x) / exact - 1)));
        }
    }
    RecordProperty("worstRelativeError", std::to_string(worst));
    EXPECT_LT(worst, fastExpError / 2);
    EXPECT_EQ(expNonPositive(0.0), 1);
    EXPECT_GT(expNonPositive(-1e6), 0);
}

TEST(BlobIntersect, OneTermIsASphereOfRadiusSigmaSqrt2LnAOverT) {
    const double a = 2, T = 0.5, sigma = 0.7;
    const Vec3 centre{0.3, -1, 2};
    const BlobTerm term{centre, {sigma, sigma, sigma}, a};
    const PlacedBlob blob(makeBlob({&term, 1}, T, false));
    const Sphere sphere{centre, sigma * std::sqrt(2 * std::log(a / T))};
    std::mt19937 rng(7);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 origin = centre + 5.0 * randomUnit(rng);
        const Ray ray{origin, normalize(centre + 1.2 * randomUnit(rng) - origin)};
        SurfaceHit hb, hs;
        const bool hitB = intersect(blob, ray, 0, inf, hb);
        const bool hitS = intersect(sphere, ray, 0, inf, hs);
        if (std::fabs(length(cross(origin - centre, ray.dir)) - sphere.radius) < 1e-6) continue;  // tangent
        ASSERT_EQ(hitB, hitS) << i;
        if (!hitS) continue;
        ++hits;
        EXPECT_NEAR(hb.t, hs.t, 1e-6 * hs.t);
        expectNear(normalAt(blob, ray.at(hb.t), hb), normalAt(sphere, ray.at(hs.t), hs), 1e-6);
    }
    EXPECT_GT(hits, 500);
}

TEST(BlobIntersect, AnisotropicTermIsAnEllipsoid) {
    const double a = 1, T = 0.2;
    const Vec3 sigma{0.5, 1.0, 2.0};
    const BlobTerm term{{0, 0, 0}, sigma, a};
    const PlacedBlob blob(makeBlob({&term, 1}, T, false));
    const Vec3 semi = std::sqrt(2 * std::log(a / T)) * sigma;
    std::mt19937 rng(8);
    for (int i = 0; i < 500; ++i) {
        const Vec3 origin = 10.0 * randomUnit(rng);
        const Ray ray{origin, normalize(0.5 * randomUnit(rng) - origin)};
        SurfaceHit hit;
        if (!intersect(blob, ray, 0, inf, hit)) continue;
        const Vec3 p = ray.at(hit.t);
        const Vec3 u{p.x / semi.x, p.y / semi.y, p.z / semi.z};
        EXPECT_NEAR(lengthSquared(u), 1, 1e-9);
        expectNear(normalAt(blob, p, hit), normalize(Vec3{u.x / semi.x, u.y / semi.y, u.z / semi.z}), 1e-9);
    }
}

TEST(BlobIntersect, RayFromInsideFindsTheExit) {
    const BlobTerm term{{1, 2, 3}, {1, 1, 1}, 1};
    const PlacedBlob blob(makeBlob({&term, 1}, 0.5, false));
    SurfaceHit hit;
    ASSERT_TRUE(intersect(blob, Ray{{1, 2, 3}, {0, 0, -1}}, 0, inf, hit));
    EXPECT_NEAR(hit.t, std::sqrt(2 * std::log(2.0)), 1e-9);
}

TEST(BlobIntersect, CloseAtomsMergeWithoutACrack) {
    // Alone each atom has radius sqrt(2 ln 2) ~ 1.18 < 1.25: the two spheres would not touch,
    // but the sum at the midpoint is 2 exp(-1.25^2 / 2) ~ 0.92 > T: a neck joins them.
    const BlobTerm terms[] = {{{-1.25, 0, 0}, {1, 1, 1}, 1}, {{1.25, 0, 0}, {1, 1, 1}, 1}};
    const PlacedBlob blob(makeBlob(terms, 0.5, false));
    SurfaceHit hit;
    const Ray ray{{0, 0, -5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(blob, ray, 0, inf, hit));
    // On the axis x = 0 the neck's surface is at 2 exp(-(1.25^2 + z^2) / 2) = 0.5.
    const double z = std::sqrt(2 * std::log(4.0) - 1.25 * 1.25);
    EXPECT_NEAR(hit.t, 5 - z, 1e-9);
    expectNear(normalAt(blob, ray.at(hit.t), hit), {0, 0, -1}, 1e-9);
}

TEST(BlobIntersect, NegativeStrengthCarves) {
    // A negative term at the near side of an atom bites a dimple into it.
    const BlobTerm terms[] = {{{0, 0, 0}, {1, 1, 1}, 1}, {{0, 0, -1.2}, {0.4, 0.4, 0.4}, -1}};
    const PlacedBlob blob(makeBlob(terms, 0.5, false));
    EXPECT_TRUE(blob.shape().anyNegative);
    SurfaceHit hit;
    ASSERT_TRUE(intersect(blob, Ray{{0, 0, -5}, {0, 0, 1}}, 0, inf, hit));
    EXPECT_GT(hit.t, 5 - std::sqrt(2 * std::log(2.0)) + 0.05);
    EXPECT_NEAR(field(blob, Ray{{0, 0, -5}, {0, 0, 1}}.at(hit.t)), 0, 1e-9);
}

TEST(BlobBuild, WeakTermsAreDroppedAndSupportsBounded) {
    const BlobTerm terms[] = {{{0, 0, 0}, {1, 1, 1}, 1}, {{5, 0, 0}, {1, 1, 1}, 0.5 * blobCutoff}};
    const PlacedBlob blob(makeBlob(terms, 1.0 / 1.5, false));
    EXPECT_EQ(blob.shape().terms.size(), 1u);
    // The support: exp(-r^2 / 2) = blobCutoff T.
    const double r = std::sqrt(2 * std::log(1.5 / blobCutoff));
    EXPECT_NEAR(bounds(blob).hi.x, r, 1e-12);
    // Inside, the cut term e - kappa^2 / e (kappa = blobCutoff T); 0 at the boundary, where the
    // field joins -T without a jump; nothing beyond.
    const double e = std::exp(-0.5 * r * r * 0.998001), kappa = blobCutoff / 1.5;
    EXPECT_NEAR(field(blob, {r * 0.999, 0, 0}), e - kappa * kappa / e - 1 / 1.5, 1e-15);
    EXPECT_NEAR(field(blob, {r * (1 - 1e-9), 0, 0}), -1 / 1.5, 1e-15);
    EXPECT_DOUBLE_EQ(field(blob, {r * 1.001, 0, 0}), -1 / 1.5);
}

TEST(BlobNormal, AgreesWithFiniteDifferencesOfTheField) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-2, 2);
    std::vector<BlobTerm> terms;
    for (int i = 0; i < 20; ++i) terms.push_back({{u(rng), u(rng), u(rng)}, {0.8, 0.6, 1.0}, i % 5 == 0 ? -0.5 : 1.0});
    const PlacedBlob blob(makeBlob(terms, 0.3, false));
    for (int i = 0; i < 100; ++i) {
        const Vec3 p{u(rng), u(rng), u(rng)};
        const double h = 1e-6;
        Vec3 g;
        for (int k = 0; k < 3; ++k) {
            Vec3 a = p, b = p;
            a[k] -= h;
            b[k] += h;
            g[k] = (field(blob, b) - field(blob, a)) / (2 * h);
        }
        if (length(g) < 1e-3) continue;
        expectNear(normalAt(blob, p, SurfaceHit{}), -normalize(g), 1e-5);
    }
}

TEST(BlobShading, AtAHitEqualsTheShadingLookedUpAfresh) {
    // shadingAt a point the last intersection hit reuses that intersection's terms; after
    // another hit it looks them up in the BVH. Both must give the same normal and colour.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3, 3);
    std::vector<BlobTerm> terms;
    for (int i = 0; i < 60; ++i) terms.push_back({{u(rng), u(rng), u(rng)}, {0.7, 0.7, 0.7}, 1, {u(rng), 0.5, 0.25}});
    const PlacedBlob blob(makeBlob(terms, 0.3, true));
    const Colour material{0.2, 0.4, 0.6};
    int hits = 0;
    for (int i = 0; i < 200; ++i) {
        const Ray ray{12 * randomUnit(rng), {}};
        const Ray aimed{ray.origin, normalize(Vec3{u(rng), u(rng), u(rng)} / 3 - ray.origin)};
        SurfaceHit hit;
        if (!intersect(blob, aimed, 0, inf, hit)) continue;
        ++hits;
        const Vec3 p = aimed.at(hit.t);
        const BlobShading reused = shadingAt(blob, p, material);
        SurfaceHit other;
        ASSERT_TRUE(intersect(blob, Ray{{0, 0, -20}, {0, 0, 1}}, 0, inf, other));  // the cluster's centre is hit
        const BlobShading fresh = shadingAt(blob, p, material);
        expectNear(reused.normal, fresh.normal, 1e-12);
        expectNear(reused.diffuse, fresh.diffuse, 1e-12);
    }
    EXPECT_GT(hits, 100);
}

TEST(BlobShading, ANewBlobInTheSameVariableDoesNotReuseTheOldOnesTerms) {
    // A blob built where the last hit's blob lived (same address), asked with the scratch of
    // the last hit, must not take its terms.
    const BlobTerm one[] = {{{0, 0, 0}, {1, 1, 1}, 1}};
    TraversalScratch scratch;
    std::optional<PlacedBlob> blob;
    blob.emplace(makeBlob(one, 0.5, false), &scratch);
    SurfaceHit hit;
    const Ray ray{{0, 0, -5}, {0, 0, 1}};
    ASSERT_TRUE(intersect(*blob, ray, 0, inf, hit));
    const Vec3 p = ray.at(hit.t);
    const BlobTerm shifted[] = {{{0.3, 0, 0}, {1, 1, 1}, 1}, {{-0.2, 0.4, 0}, {1, 1, 1}, 1}};
    blob.reset();
    blob.emplace(makeBlob(shifted, 0.5, false), &scratch);
    Vec3 g;  // -grad f by central differences
    for (int k = 0; k < 3; ++k) {
        Vec3 a = p, b = p;
        a[k] -= 1e-6;
        b[k] += 1e-6;
        g[k] = (field(*blob, a) - field(*blob, b)) / 2e-6;
    }
    expectNear(shadingAt(*blob, p, {}).normal, normalize(g), 1e-6);
}

TEST(BlobColour, ByElementBlendsByContribution) {
    const BlobTerm terms[] = {{{-1, 0, 0}, {1, 1, 1}, 1, {1, 0, 0}}, {{1, 0, 0}, {1, 1, 1}, 1, {0, 0, 1}},
                              {{0, 10, 0}, {1, 1, 1}, 1}};
    const PlacedBlob blob(makeBlob(terms, 0.3, true));
    expectNear(diffuseAt(blob, {0, 0, 0}, {0, 1, 0}), {0.5, 0, 0.5}, 1e-12);
    expectNear(diffuseAt(blob, {0, 10, 0}, {0, 1, 0}), {0, 1, 0}, 1e-12);  // no colour: the material's
    const PlacedBlob plain(makeBlob(terms, 0.3, false));
    expectNear(diffuseAt(plain, {0, 0, 0}, {0, 1, 0}), {0, 1, 0}, 0);
}

// The brute-force reference: f(o + t v) sampled every `step` along the ray inside the blob's
// box; the first sign change, or none.
bool marchFirstRoot(const PlacedBlob& blob, const Ray& ray, double step, double& t) {
    const Aabb box = bounds(blob);
    double t0 = 0, t1 = inf;
    for (int a = 0; a < 3; ++a) {
        double ta = (box.lo[a] - ray.origin[a]) / ray.dir[a], tb = (box.hi[a] - ray.origin[a]) / ray.dir[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    if (t0 >= t1) return false;
    bool inside = field(blob, ray.at(t0)) >= 0;
    for (double s = t0 + step; s < t1 + step; s += step) {
        if ((field(blob, ray.at(s)) >= 0) != inside) {
            t = s;
            return true;
        }
    }
    return false;
}

TEST(BlobNoHoles, BruteForceFindsNoPixelTheCasterMisses) {
    // A small molecule-like cluster: touching, merging and carved atoms, seen by a 96 x 72
    // camera; the brute-force march uses steps of 1/2000 of the box.
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> u(-1.5, 1.5), s(0.3, 0.6);
    std::vector<BlobTerm> terms;
    for (int i = 0; i < 14; ++i) {
        const double sx = s(rng);
        terms.push_back({{u(rng), u(rng), u(rng)}, i % 3 == 0 ? Vec3{sx, s(rng), s(rng)} : Vec3{sx, sx, sx},
                         i % 7 == 6 ? -0.6 : 1.0});
    }
    const PlacedBlob blob(makeBlob(terms, 0.4, false));
    const double step = blob.shape().scale / 2000;
    const Vec3 eye{0.3, 0.4, -7};
    int missed = 0, extra = 0, covered = 0;
    const int W = 96, H = 72;
    for (int i = 0; i < H; ++i) {
        for (int j = 0; j < W; ++j) {
            const Vec3 target{((j + 0.5) / W - 0.5) * 5.0, (0.5 - (i + 0.5) / H) * 3.75, 0};
            const Ray ray{eye, normalize(target - eye)};
            SurfaceHit hit;
            double tRef = 0;
            const bool cast = intersect(blob, ray, 0, inf, hit);
            const bool reference = marchFirstRoot(blob, ray, step, tRef);
            covered += cast;
            if (reference && !cast) ++missed;
            if (cast && !reference) ++extra;  // a part thinner than the step: the march misses it
            if (cast && reference) {
                EXPECT_LE(hit.t, tRef + 1e-9) << i << " " << j;  // not a later root
            }
        }
    }
    EXPECT_EQ(missed, 0);
    EXPECT_GT(covered, W * H / 10);
    RecordProperty("extra", extra);
}

std::string sceneError(const std::string& text) {
    try {
        loadSceneText(text, "b.scene");
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(BlobScene, AtomBlocks) {
    const Scene scene = loadSceneText(
        "Blob { Threshold = 0.5;\n"
        "  Atom { Center = 0, 0, 0; Sigma = 1; }\n"
        "  Atom { Center = 1, 0, 0; Strength = -0.5; Sigma = 0.5, 1, 2; }\n"
        "}\n",
        "b.scene");
    ASSERT_EQ(scene.blobs.size(), 1u);
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].shape.kind, ShapeKind::Blob);
    const Blob& blob = scene.blobs[0];
    ASSERT_EQ(blob.terms.size(), 2u);
    EXPECT_TRUE(blob.anyNegative);
    EXPECT_FALSE(blob.byElement);
    // The terms are in the BVH's order: find the negative one among the slots.
    const SceneAccel accel(scene);
    int negative = 0;
    for (const BlobTermGroup& g : accel.inner().blobs.structure(0).groups)
        for (int lane = 0; lane < 4; ++lane)
            if (g.strength[lane] < 0) {
                ++negative;
                EXPECT_EQ(g.strength[lane], -0.5);
                EXPECT_EQ(g.kz[lane], 0.5 / 4);
            }
    EXPECT_EQ(negative, 1);
}

TEST(BlobScene, Errors) {
    EXPECT_EQ(sceneError("Blob { Atom { Center = 0, 0, 0; Sigma = 1; } }"),
              "b.scene:1:1: error: missing required key 'Threshold' in Blob");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; }"), "b.scene:1:1: error: a Blob needs 'Atom' blocks or a 'File'");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; Atm { Center = 0, 0, 0; Sigma = 1; } }"),
              "b.scene:1:25: error: block 'Blob' cannot contain 'Atm' blocks; did you mean 'Atom'?");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; Atom { Center = 0, 0, 0; Sigma = -1; } }"),
              "b.scene:1:58: error: 'Sigma' must be positive, found -1, -1, -1");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; Atom { Center = 0, 0, 0; Sigma = 1, 2; } }"),
              "b.scene:1:58: error: 'Sigma' expects 1 number or 3, found 2");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; Atom { Centre = 0, 0, 0; Sigma = 1; } }"),
              "b.scene:1:32: error: unknown key 'Centre' in Atom; did you mean 'Center'?");
    EXPECT_EQ(sceneError("Blob { Threshold = 0.5; Colour = ByElemnt; Atom { Center = 0, 0, 0; Sigma = 1; } }"),
              "b.scene:1:34: error: 'Colour' expects ByElement or ByChain or ByResidue or Material, found 'ByElemnt'; did you mean 'ByElement'?");
    EXPECT_EQ(sceneError("Blob { Threshold = -1; Atom { Center = 0, 0, 0; Sigma = 1; } }"),
              "b.scene:1:20: error: 'Threshold' must be positive, found -1");
    EXPECT_EQ(sceneError("Sphere { Center = 0, 0, 0; Radius = 1; Atom { Center = 0, 0, 0; } }"),
              "b.scene:1:40: error: block 'Sphere' cannot contain blocks");
}

}  // namespace
}  // namespace raycast

namespace raycast {
namespace {

// Shadow rays leaving a blob must not find the root they leave: such self-shadowing shows as
// isolated dark pixels on a smooth surface. Count pixels far darker than all eight neighbours
// where the surface is continuous (depth within 1% of the neighbours').
TEST(BlobShading, NoDarkSpecklesOnTheCaffeineMolecule) {
    Scene scene = shippedScene("caffeine.scene", 400, 300);
    scene.image.samples = 1;
    const SceneAccel accel(scene);
    const Image colour = render(accel);
    RenderOptions depthOnly;
    depthOnly.aov = Aov::Depth;
    const Image depth = render(accel, depthOnly);
    auto luminance = [&](int x, int y) { const Colour c = colour.at(x, y); return c.x + c.y + c.z; };
    int speckles = 0;
    for (int y = 1; y + 1 < 300; ++y) {
        for (int x = 1; x + 1 < 400; ++x) {
            const double t = depth.pixel(x, y)[0];
            if (t == 0) continue;
            double darkestNeighbour = INFINITY;
            bool continuous = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (dx == 0 && dy == 0) continue;
                    continuous &= std::fabs(depth.pixel(x + dx, y + dy)[0] - t) < 0.01 * t;
                    darkestNeighbour = std::min(darkestNeighbour, luminance(x + dx, y + dy));
                }
            speckles += continuous && luminance(x, y) < 0.5 * darkestNeighbour;
        }
    }
    EXPECT_EQ(speckles, 0);
}

}  // namespace
}  // namespace raycast
