// Molecule surfaces seen from outside (issue: holes in molecule surfaces; the cut-off moving
// silhouettes): on a real protein and on a dense atom cluster no first hit faces away from the
// eye and no pixel is a dark hole; along sampled rays through a dense cluster the caster's root
// is the first root of the uncut Gaussian sum, found by a brute-force march, at 1e-4 to 1e5
// times the size; and the silhouette of a few atoms is pixel for pixel that of the uncut sum.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "atom_cluster.h"
#include "geometry_expect.h"
#include "geometry/implicit.h"
#include "placed_blob.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/shading.h"
#include "scene/load_scene.h"
#include "surface_defects.h"
#include "uncut_sum.h"

namespace raycast {
namespace {

SurfaceDefects defectsOf(const Scene& scene) {
    const SceneAccel accel(scene);
    RenderOptions normal, depth;
    normal.aov = Aov::Normal;
    depth.aov = Aov::Depth;
    return findSurfaceDefects(scene, accel, render(accel), render(accel, normal), render(accel, depth));
}

// PDB entry 1TII (5,684 atoms; scenes/molecules/1tii.pdb) as a new user would first try it:
// threshold 0.3, coloured by element, two lights.
TEST(MoleculeSurface, ARealProteinShowsNoHole) {
    const Scene scene = loadSceneText(
        "Image  { Width = 640; Height = 480; Background = 0.05, 0.07, 0.15; }\n"
        "Camera { Position = 51.7, 11.5, -100; LookAt = 51.7, 11.5, 10.2; FieldOfView = 50; }\n"
        "Light  { Direction = -1, -1, 1; Intensity = 0.8, 0.8, 0.8; }\n"
        "Light  { Position = 200, 100, -100; Intensity = 0.6, 0.6, 0.6; }\n"
        "Blob   { File = \"molecules/1tii.pdb\"; Threshold = 0.3; Colour = ByElement; }\n",
        "protein.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
    const SurfaceDefects d = defectsOf(scene);
    EXPECT_GT(d.hits, 50000);
    EXPECT_EQ(d.backFacing, 0);
    EXPECT_EQ(d.unexplainedDark, 0);
    RecordProperty("isolatedDark", std::to_string(d.isolatedDark));  // rims turned from the lights, real shadows
}

TEST(MoleculeSurface, ADenseClusterShowsNoHole) {
    const SurfaceDefects d = defectsOf(cluster::denseScene(1000, 1, 400, 300));
    EXPECT_GT(d.hits, 40000);
    EXPECT_EQ(d.backFacing, 0);
    EXPECT_EQ(d.isolatedDark, 0);
    EXPECT_EQ(d.unexplainedDark, 0);
}

class MoleculeSurfaceScales : public testing::TestWithParam<double> {};

// 200 atoms, 300 pixel rays of the cluster's camera. The march steps by 1/20,000 of the box.
TEST_P(MoleculeSurfaceScales, FirstRootIsTheUncutSumsFirstRoot) {
    const double scale = GetParam(), T = 0.6;
    const int n = 200;
    const std::vector<BlobTerm> terms = cluster::denseTerms(n, 0.6, 1.0, scale);
    const PlacedBlob blob(makeBlob(terms, T, false));
    const Camera camera(cluster::camera(n, scale), 480, 360);
    const double h = blob.shape().scale / 20000, tolerance = 1e-7 * blob.shape().scale;
    std::mt19937 rng(12);
    std::uniform_int_distribution<int> column(120, 360), row(60, 300);
    int hits = 0, missed = 0, later = 0, offSurface = 0, facingAway = 0;
    for (int i = 0; i < 300; ++i) {
        const Ray ray = camera.pixelCentreRay(row(rng), column(rng));
        const UncutSum g(terms, T, ray);
        double t0 = 0, t1 = test::inf, reference = 0;
        const bool inBox = clipToBox(bounds(blob), ray, t0, t1);
        const bool expected = inBox && marchFirstRoot(g, t0, t1, h, reference);
        SurfaceHit hit;
        const bool cast = intersect(blob, ray, 0, test::inf, hit);
        hits += cast;
        missed += expected && !cast;
        if (!cast) continue;
        later += expected && hit.t > reference + tolerance;
        // On the uncut surface: the cut moves it by less than the refinement's tolerance.
        offSurface += std::fabs(g(hit.t)) > 1e-6 * T;
        facingAway += dot(normalAt(blob, ray.at(hit.t), hit), ray.dir) > 0;
    }
    EXPECT_GT(hits, 200);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(later, 0);
    EXPECT_EQ(offSurface, 0);
    EXPECT_EQ(facingAway, 0);
}

// The shadow query (occluded: any root, with the shortcut for a window that ends inside a core
// and begins surely outside, and the terms' peaks taken four at a time after the gather) answers
// as the first-hit query does, on segments from hit points towards a point light, through the
// cluster from outside and from random points inside its box, most of them ending at random
// points, so that windows end both inside and outside cores.
TEST(MoleculeSurface, ShadowQueriesAnswerAsTheFirstHitDoes) {
    const int n = 200;
    const PlacedBlob blob(makeBlob(cluster::denseTerms(n, 0.6, 1.0, 1.0), 0.6, false));
    const Camera camera(cluster::camera(n), 480, 360);
    const Aabb box = bounds(blob);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    const auto inBox = [&] { return box.lo + Vec3{unit(rng), unit(rng), unit(rng)} * box.extent(); };
    std::uniform_int_distribution<int> column(120, 360), row(60, 300);
    int blocked = 0, clear = 0, disagree = 0;
    const auto check = [&](const Ray& ray, double tMin, double tMax) {
        SurfaceHit hit;
        const bool first = intersect(blob, ray, tMin, tMax, hit), any = blob.occluded(ray, tMin, tMax);
        disagree += first != any;
        (any ? blocked : clear) += 1;
    };
    for (int i = 0; i < 400; ++i) {
        const Ray eye = camera.pixelCentreRay(row(rng), column(rng));
        SurfaceHit hit;
        if (intersect(blob, eye, 0, test::inf, hit)) {
            const Vec3 p = eye.at(hit.t), light = inBox() + Vec3{0, 2 * box.extent().y, 0};
            const Ray shadow{p, light - p};
            check(shadow, spawnOffset(blob.shape()) / length(shadow.dir), 1);
        }
        check(eye, 0, 2 * unit(rng) * length(box.centre() - eye.origin) / length(eye.dir));
        const Vec3 from = inBox(), to = inBox();
        check(Ray{from, to - from}, 0, unit(rng) < 0.5 ? 1.0 : test::inf);
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(blocked, 300);
    EXPECT_GT(clear, 100);
}

INSTANTIATE_TEST_SUITE_P(Scales, MoleculeSurfaceScales, testing::Values(1e-4, 0.01, 1.0, 100.0, 1e5),
                         [](const testing::TestParamInfo<double>& p) { return fmt::format("scale_{}", p.index); });

class MoleculeSilhouette : public testing::TestWithParam<double> {};

// Three atoms alone, no floor: every pixel that the uncut sum (the same Gaussians as an
// Implicit function, no cut-off) covers, the blob covers, and no other, at the same depth.
TEST_P(MoleculeSilhouette, AFewAtomsHaveTheUncutSumsSilhouette) {
    const double s = GetParam(), T = 0.1;
    const BlobTerm terms[] = {{s * Vec3{-0.9, 0.1, 0}, s * Vec3{0.8, 0.8, 0.8}, 1},
                              {s * Vec3{0.8, -0.2, 0.3}, s * Vec3{0.7, 0.7, 0.7}, 1},
                              {s * Vec3{0.1, 0.9, -0.4}, s * Vec3{0.6, 0.6, 0.6}, 1}};
    std::string sum = fmt::format("{}", T);
    for (const BlobTerm& t : terms)
        sum += fmt::format(" - exp(-((x - {:.17g})^2 + (y - {:.17g})^2 + (z - {:.17g})^2) / {:.17g})", t.centre.x,
                           t.centre.y, t.centre.z, 2 * t.sigma.x * t.sigma.x);
    const PlacedBlob blob(makeBlob(terms, T, false));
    const Implicit uncut{compileExpression(sum, {"sum", 1, 1}), Aabb{s * Vec3{-5, -5, -5}, s * Vec3{5, 5, 5}}};
    CameraSettings settings;
    settings.position = s * Vec3{1, 1.5, -9};
    settings.lookAt = s * Vec3{0, 0.2, 0};
    settings.fovY = 30;
    const int width = 320, height = 240;
    const Camera camera(settings, width, height);
    int covered = 0, different = 0, deeper = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            SurfaceHit b, u;
            const bool hitB = intersect(blob, ray, 0, test::inf, b), hitU = intersect(uncut, ray, 0, test::inf, u);
            covered += hitU;
            different += hitB != hitU;
            deeper += hitB && hitU && std::fabs(b.t - u.t) > 1e-6 * blob.shape().scale;
        }
    }
    EXPECT_GT(covered, 8000);
    EXPECT_EQ(different, 0);
    EXPECT_EQ(deeper, 0);
}

INSTANTIATE_TEST_SUITE_P(Scales, MoleculeSilhouette, testing::Values(1e-4, 1.0, 1e5),
                         [](const testing::TestParamInfo<double>& p) { return fmt::format("scale_{}", p.index); });

}  // namespace
}  // namespace raycast
