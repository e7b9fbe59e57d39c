// Constructive solid geometry: the identities (A minus what misses A is A, A with A is A, a union
// of disjoint solids is the solids), rays from inside, operands of every solid kind (a blob and an
// implicit through the root finders), nesting checked against a point-sampled classification,
// shadow rays seeing the combined solid only, materials, transforms and the operand errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/core.h>

#include "accel/box_lanes.h"
#include "accel/scene_accel.h"
#include "error_text.h"
#include "geometry_expect.h"
#include "render/camera.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

using test::expectNear;
using test::inf;

Scene load(const std::string& text) { return loadSceneText(text, "t.scene"); }
std::string loadError(const std::string& text) { return errorText([&] { load(text); }); }

struct Seen {
    bool   hit = false;
    double t = 0;
    Vec3   normal;
};

Seen cast(const SceneAccel& accel, const Ray& ray) {
    Hit hit;
    Seen seen;
    seen.hit = accel.intersect(ray, 0, inf, hit);
    if (!seen.hit) return seen;
    seen.t = hit.surface.t;
    seen.normal = accel.surfaceAt(hit, ray.at(hit.surface.t)).normal;
    return seen;
}

// Both scenes' objects seen through the same camera's pixels: the same hits, points and normals.
void expectSamePicture(const std::string& a, const std::string& b, int minHits = 500) {
    const Scene sa = load(a), sb = load(b);
    const SceneAccel accelA(sa), accelB(sb);
    CameraSettings settings;
    settings.position = {2, 3, -6};
    settings.lookAt = {0, 0, 0};
    settings.fovY = 45;
    const Camera camera(settings, 96, 72);
    int hits = 0;
    for (int y = 0; y < 72; ++y) {
        for (int x = 0; x < 96; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            const Seen ga = cast(accelA, ray), gb = cast(accelB, ray);
            ASSERT_EQ(ga.hit, gb.hit) << x << "," << y;
            if (!ga.hit) continue;
            ++hits;
            EXPECT_NEAR(ga.t, gb.t, 1e-9 * gb.t) << x << "," << y;
            expectNear(ga.normal, gb.normal, 1e-9);
        }
    }
    EXPECT_GE(hits, minHits);
}

const std::string sphereA = "Sphere { Center = 0, 0, 0; Radius = 1.5; }";

TEST(CsgIdentity, MinusWhatMissesItIsItself) {
    expectSamePicture(sphereA, "Difference { " + sphereA + " Box { Min = 5, 5, 5; Max = 6, 6, 6; } }");
    // The subtracted box's bounds overlap A's, but not the solid.
    expectSamePicture(sphereA, "Difference { " + sphereA + " Torus { Center = 0, 0, 0; MajorRadius = 4; MinorRadius = 1; } }");
}

TEST(CsgIdentity, WithItselfIsItself) {
    expectSamePicture(sphereA, "Intersection { " + sphereA + " " + sphereA + " }");
    expectSamePicture(sphereA, "Union { " + sphereA + " " + sphereA + " }");
    const std::string torus = "Torus { Center = 0, 0, 0; MajorRadius = 1.5; MinorRadius = 0.5; Rotate = 30, 0, 0; }";
    expectSamePicture(torus, "Intersection { " + torus + " " + torus + " }", 200);
    // A minus itself is empty.
    const Scene empty = load("Difference { " + sphereA + " " + sphereA + " }");
    const SceneAccel accel(empty);
    EXPECT_FALSE(cast(accel, Ray{{0, 0, -5}, {0, 0, 1}}).hit);
}

TEST(CsgIdentity, UnionOfDisjointSolidsIsTheSolids) {
    const std::string two = "Sphere { Center = -1.2, 0, 0; Radius = 1; } Box { Min = 0.5, -1, -1; Max = 2, 1, 1; }";
    expectSamePicture(two, "Union { " + two + " }");
}

TEST(CsgRays, FromInsideADifference) {
    // A shell: the sphere of radius 2 minus the sphere of radius 1.
    const Scene scene =
        load("Difference { Sphere { Center = 0, 0, 0; Radius = 2; } Sphere { Center = 0, 0, 0; Radius = 1; } }");
    const SceneAccel accel(scene);
    // From the hollow centre: the inner wall, its normal (the subtracted sphere's, flipped) pointing
    // out of the shell's solid, towards the centre.
    const Seen inner = cast(accel, Ray{{0, 0, 0}, {1, 0, 0}});
    ASSERT_TRUE(inner.hit);
    EXPECT_NEAR(inner.t, 1, 1e-15);
    expectNear(inner.normal, {-1, 0, 0}, 1e-15);
    // From within the shell's solid: the outer wall.
    const Seen outer = cast(accel, Ray{{1.5, 0, 0}, {1, 0, 0}});
    ASSERT_TRUE(outer.hit);
    EXPECT_NEAR(outer.t, 0.5, 1e-15);
    expectNear(outer.normal, {1, 0, 0}, 1e-15);
    // Going in from within the solid: the inner wall, at radius 1, facing the hollow.
    const Seen back = cast(accel, Ray{{1.5, 0, 0}, {-1, 0, 0}});
    EXPECT_NEAR(back.t, 0.5, 1e-15);
    expectNear(back.normal, {-1, 0, 0}, 1e-15);
}

TEST(CsgRays, ShadowRaysSeeOnlyTheCombinedSolid) {
    // A lens: two spheres' overlap. A ray through the part of one sphere outside the other is
    // not blocked; one through the lens is.
    const Scene scene = load("Intersection { Sphere { Center = -0.5, 0, 0; Radius = 1; } "
                             "Sphere { Center = 0.5, 0, 0; Radius = 1; } }");
    const SceneAccel accel(scene);
    EXPECT_FALSE(accel.occluded(Ray{{-1.2, -5, 0}, {0, 1, 0}}, 0, inf));  // in the left sphere only
    EXPECT_TRUE(accel.occluded(Ray{{0, -5, 0}, {0, 1, 0}}, 0, inf));
    EXPECT_FALSE(accel.occluded(Ray{{0, -5, 0}, {0, 1, 0}}, 0, 4.0));      // stops short of the lens
    const Seen lens = cast(accel, Ray{{0, -5, 0}, {0, 1, 0}});
    EXPECT_NEAR(lens.t, 5 - std::sqrt(0.75), 1e-14);
}

TEST(CsgOperands, BlobAndImplicitThroughTheRootFinders) {
    // A unit sphere as an Implicit and as a one-atom Blob (exp(-r^2 / 2) = exp(-1/2) at r = 1),
    // minus a sphere of radius 0.5 about (1, 0, 0).
    for (const std::string a : {"Implicit { Function = \"x^2 + y^2 + z^2 - 1\"; BoundsMin = -1.2, -1.2, -1.2; "
                                "BoundsMax = 1.2, 1.2, 1.2; }",
                                "Blob { Threshold = 0.60653065971263342; Atom { Center = 0, 0, 0; Sigma = 1; } }"}) {
        const Scene scene = load("Difference { " + a + " Sphere { Center = 1, 0, 0; Radius = 0.5; } }");
        const SceneAccel accel(scene);
        const Seen left = cast(accel, Ray{{-5, 0, 0}, {1, 0, 0}});
        ASSERT_TRUE(left.hit) << a;
        EXPECT_NEAR(left.t, 4, 1e-6) << a;
        expectNear(left.normal, {-1, 0, 0}, 1e-6);
        // From the right: A's surface at x = 1 is cut away, the sphere's far wall at x = 0.5 is
        // the surface, its normal flipped to point out of the result (+x).
        const Seen right = cast(accel, Ray{{5, 0, 0}, {-1, 0, 0}});
        ASSERT_TRUE(right.hit) << a;
        EXPECT_NEAR(right.t, 4.5, 1e-9) << a;
        expectNear(right.normal, {1, 0, 0}, 1e-9);
        // Off the axis, through the unit sphere above the cut: A's own surface.
        const Seen above = cast(accel, Ray{{5, 0.8, 0}, {-1, 0, 0}});
        ASSERT_TRUE(above.hit) << a;
        EXPECT_NEAR(above.t, 5 - 0.6, 1e-6) << a;
    }
}

// Inside tests written out for the nested scene below, to check its first hits against a march.
bool insideNested(const Vec3& p) {
    const bool box = std::fabs(p.x) < 1 && std::fabs(p.y) < 1 && std::fabs(p.z) < 1;
    const bool ball = length(p) < 1.35;
    const bool holeX = p.y * p.y + p.z * p.z < 0.25, holeY = p.x * p.x + p.z * p.z < 0.25;
    const bool notch = length(p - Vec3{1, 1, 1}) < 0.6;
    return box && ball && !((holeX || holeY) || notch);
}

TEST(CsgNesting, FirstHitsAgreeWithAPointMarch) {
    const Scene scene = load(
        "Difference {\n"
        "  Intersection { Box { Min = -1, -1, -1; Max = 1, 1, 1; } Sphere { Center = 0, 0, 0; Radius = 1.35; } }\n"
        "  Union { Cylinder { Start = -2, 0, 0; End = 2, 0, 0; Radius = 0.5; }\n"
        "          Cylinder { Start = 0, -2, 0; End = 0, 2, 0; Radius = 0.5; } }\n"
        "  Sphere { Center = 1, 1, 1; Radius = 0.6; }\n"
        "}\n");
    const SceneAccel accel(scene);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    constexpr double step = 1e-3;
    for (int i = 0; i < 300; ++i) {
        const Vec3 origin = normalize(Vec3{u(rng), u(rng), u(rng)}) * 4.0;
        const Vec3 dir = normalize(Vec3{u(rng), u(rng), u(rng)} * 0.8 - origin);
        const Ray ray{origin, dir};
        double marched = -1;
        for (double t = 0; t < 8; t += step)
            if (insideNested(ray.at(t))) {
                marched = t;
                break;
            }
        const Seen seen = cast(accel, ray);
        if (marched < 0) {
            EXPECT_FALSE(seen.hit && seen.t < 7.9) << i;  // a march can only miss what is thinner than its step
            continue;
        }
        ASSERT_TRUE(seen.hit) << i;
        EXPECT_NEAR(seen.t, marched, step) << i;
        ++hits;
        // The normal is outward of the result: against the ray that enters it.
        EXPECT_LT(dot(seen.normal, dir), 1e-9) << i;
    }
    EXPECT_GT(hits, 100);
}

TEST(CsgMaterials, OperandsKeepTheirOwnTheBlockGivesTheRest) {
    const Scene scene = load(
        "Material { Id = 1; } Material { Id = 2; } Material { Id = 3; }\n"
        "Union { Material.Id = 1;\n"
        "  Sphere { Center = -3, 0, 0; Radius = 1; Material.Id = 2; }\n"
        "  Sphere { Center = 0, 0, 0; Radius = 1; }\n"
        "  Intersection { Material.Id = 3; Sphere { Center = 3, 0, 0; Radius = 1; } Box { Min = 2, -1, -1; Max = 4, 1, 1; } }\n"
        "}\n"
        "Difference { Sphere { Center = 0, 5, 0; Radius = 1; } Sphere { Center = 0, 6, 0; Radius = 0.5; } }\n");
    const SceneAccel accel(scene);
    const auto materialId = [&](double x, double y) {
        Hit hit;
        const Ray ray{{x, y, -5}, {0, 0, 1}};
        EXPECT_TRUE(accel.intersect(ray, 0, inf, hit));
        return scene.materials[accel.surfaceAt(hit, ray.at(hit.surface.t)).material].id;
    };
    EXPECT_EQ(materialId(-3, 0), 2);
    EXPECT_EQ(materialId(0, 0), 1);
    EXPECT_EQ(materialId(3, 0), 3);
    EXPECT_EQ(materialId(0, 5), -1);  // no Material.Id anywhere: the default material
}

TEST(CsgTransforms, OperandsAndBlocksArePlaced) {
    // A unit cube turned 45 degrees about y inside a block moved up by 2 and scaled by 2: the
    // cube's edge points at the eye, at distance sqrt(2) * 2 from the centre (0, 2, 0).
    const Scene scene = load("Union { Scale = 2; Translate = 0, 2, 0;\n"
                             "  Box { Min = -1, -1, -1; Max = 1, 1, 1; Rotate = 0, 45, 0; }\n"
                             "  Sphere { Center = 5, 0, 0; Radius = 0.5; } }\n");
    const SceneAccel accel(scene);
    const Seen edge = cast(accel, Ray{{0, 2.5, -10}, {0, 0, 1}});
    ASSERT_TRUE(edge.hit);
    EXPECT_NEAR(edge.t, 10 - 2 * std::sqrt(2.0), 1e-12);
    const Seen ball = cast(accel, Ray{{10, 2, -10}, {0, 0, 1}});
    ASSERT_TRUE(ball.hit);
    EXPECT_NEAR(ball.t, 9, 1e-12);
}

// The point classification skips an operand whose widened box (accel/csg_accel.cpp, reachOf)
// leaves the point outside: a point within the tolerance of an operand's surface but outside
// its box (here by 1e-9, tolerances being 1e-7 of an operand's size) is still on that operand,
// so a face it touches is subtracted with it. The ray along z meets the box's face at z = -1,
// which the subtracted sphere (scaled), box and cylinder touch from outside to within 1e-9:
// that face is gone, and the ray's hit is the box's far face at z = 1.
TEST(CsgReach, PointsWithinTheToleranceOutsideAnOperandsBoxAreOnIt) {
    const std::string cube = "Box { Min = -1, -1, -1; Max = 1, 1, 1; }";
    const std::string touching[] = {
        "Sphere { Center = 0, 0, -1; Radius = 0.4999999995; Scale = 2; }",  // z up to -1 - 1e-9
        "Box { Min = -0.5, -0.5, -3; Max = 0.5, 0.5, -1.000000001; }",
        "Cylinder { Start = 0, 0, -3; End = 0, 0, -1.000000001; Radius = 0.5; }",
    };
    for (const std::string& operand : touching) {
        const Scene scene = load("Difference { " + cube + " " + operand + " }");
        const SceneAccel accel(scene);
        const Seen seen = cast(accel, Ray{{0, 0, -5}, {0, 0, 1}});
        ASSERT_TRUE(seen.hit) << operand;
        EXPECT_EQ(seen.t, 6) << operand;
        // Without the operand the face is there.
        const Scene alone = load("Difference { " + cube + " Sphere { Center = 9, 9, 9; Radius = 0.1; } }");
        EXPECT_EQ(cast(SceneAccel(alone), Ray{{0, 0, -5}, {0, 0, 1}}).t, 4);
    }
}

// The CSG query's box tests, four boxes at a time (accel/box_lanes.h), answer as clipToBox does
// box by box: random boxes (some unbounded, some flat) and rays with zero, negative-zero and
// non-finite coordinates, over ranges that start and end inside boxes.
TEST(CsgBoxLanes, AnswerAsClipToBoxDoes) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> at(-3, 3), size(0, 2);
    std::uniform_int_distribution<int> kind(0, 5);
    const double special[] = {0.0, -0.0, INFINITY, -INFINITY, NAN, 1e-300};
    const auto coordinate = [&] { return kind(rng) == 0 ? special[kind(rng)] : at(rng); };
    int met = 0, missed = 0;
    for (int set = 0; set < 400; ++set) {
        FourBoxes lanes;
        std::vector<Aabb> boxes;
        for (int i = 0; i <= set % 4; ++i) {
            const Vec3 lo{at(rng), at(rng), at(rng)};
            Aabb box{lo, lo + Vec3{size(rng), kind(rng) == 0 ? 0.0 : size(rng), size(rng)}};
            if (kind(rng) == 0) box.hi.x = INFINITY;
            boxes.push_back(box);
            lanes.push(box);
        }
        for (int k = 0; k < 200; ++k) {
            Ray ray{{coordinate(), coordinate(), coordinate()}, {coordinate(), coordinate(), coordinate()}};
            if (kind(rng) == 0) ray.dir.y = 0;
            const double tMin = kind(rng) == 0 ? 0.5 : 0.0, tMax = kind(rng) == 0 ? 2.0 : INFINITY;
            const unsigned bits = clipToBoxes(lanes, ray, tMin, tMax);
            ASSERT_EQ(bits >> boxes.size(), 0u);
            for (std::size_t i = 0; i < boxes.size(); ++i) {
                double a = tMin, b = tMax;
                const bool expected = clipToBox(boxes[i], ray, a, b);
                ASSERT_EQ(bool(bits >> i & 1), expected) << set << " " << k << " " << i;
                (expected ? met : missed) += 1;
            }
        }
    }
    EXPECT_GT(met, 5000);  // both answers are common
    EXPECT_GT(missed, 5000);
}

TEST(CsgErrors, OperandsMustBeSolids) {
    EXPECT_EQ(loadError("Union {\n  Sphere { Center = 0, 0, 0; Radius = 1; }\n"
                        "  Triangle { V0 = 0, 0, 0; V1 = 1, 0, 0; V2 = 0, 1, 0; }\n}"),
              "t.scene:3:3: error: a Triangle encloses nothing: the operands of a CSG block must be solids");
    EXPECT_EQ(loadError("Difference { Sphere { Center = 0, 0, 0; Radius = 1; }\n"
                        "  Intersection { Box { Min = 0, 0, 0; Max = 1, 1, 1; }\n"
                        "    Disc { Center = 0, 0, 0; Normal = 0, 1, 0; Radius = 1; } } }"),
              "t.scene:3:5: error: a Disc encloses nothing: the operands of a CSG block must be solids");
    EXPECT_EQ(loadError("Union { Sphere { Center = 0, 0, 0; Radius = 1; }\n"
                        " Cylinder { Start = 0, 0, 0; End = 0, 1, 0; Radius = 1; Capped = false; } }"),
              "t.scene:2:2: error: an uncapped Cylinder encloses nothing: the operands of a CSG block must be solids");
    EXPECT_EQ(loadError("Intersection { Sphere { Center = 0, 0, 0; Radius = 1; } }"),
              "t.scene:1:1: error: 'Intersection' needs two or more operands, found 1");
    EXPECT_EQ(loadError("Union { Sphere { Center = 0, 0, 0; Radius = 1; }\n Sphere { Center = 0, 0, 0; Radius = -1; } }"),
              "t.scene:2:38: error: 'Radius' must be positive, found -1");
    EXPECT_EQ(loadError("Union { Sphere { Center = 0, 0, 0; Radius = 1; } Sphere { Center = 1, 0, 0; Radius = 1; "
                        "Material.Id = 9; } }"),
              "t.scene:1:103: error: unknown material id 9 (the scene has no Material blocks)");
}

}  // namespace
}  // namespace raycast
