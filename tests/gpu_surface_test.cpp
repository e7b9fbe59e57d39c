// The no-holes tests of the molecule surfaces (tests/molecule_surface_test.cpp) on the GPU path,
// at small sizes: on a dense cluster no GPU first hit faces away from the eye, no pixel-centre
// ray that hits on the CPU misses on the GPU or ends deeper (a ray through the nearest surface),
// and no pixel is shaded far darker or brighter than on the CPU (a shadow
// ray through an occluder, or stopped by none); along pixel rays through a dense cluster the
// GPU's first hit is the first root of the uncut Gaussian sum, found by a brute-force march, at
// 1e-4, 1 and 1e5 times the size. The CPU's own tests check its pictures against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

#include <fmt/core.h>

#include "atom_cluster.h"
#include "gpu_compare.h"
#include "render/camera.h"
#include "scene/load_scene.h"
#include "surface_defects.h"
#include "uncut_sum.h"

namespace raycast {
namespace {

struct Pictures {
    Image colour, normal, depth;
};

Pictures renderAll(const std::function<Image(const RenderOptions&)>& render) {
    RenderOptions normal, depth;
    normal.aov = Aov::Normal;
    depth.aov = Aov::Depth;
    return {render({}), render(normal), render(depth)};
}

struct GpuAgainstCpu {
    SurfaceDefects gpu;       // back-facing first hits and isolated dark pixels of the GPU's pictures
    long lost = 0;            // pixels hit on the CPU, missed on the GPU
    long deeper = 0;          // pixels whose GPU hit lies beyond the CPU's by more than `depthTolerance`
    long shadedOtherwise = 0; // hits both lit, whose GPU luminance is below half or above twice the CPU's
};

double luminance(const Colour& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// `depthTolerance` is relative to the blob's size: the GPU's float refinement stops within a few
// millionths of it, a ray through the nearest surface goes on by a good part of an atom.
GpuAgainstCpu compareSurfaces(const Scene& scene, double depthTolerance) {
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext());
    const Pictures c = renderAll([&](const RenderOptions& o) { return render(accel, o); });
    const Pictures g = renderAll([&](const RenderOptions& o) { return gpu::renderOnGpu(gpu, scene, o); });
    GpuAgainstCpu r;
    r.gpu = findSurfaceDefects(scene, accel, g.colour, g.normal, g.depth);
    const double tolerance = depthTolerance * scene.blobs.front().scale;
    for (int y = 0; y < c.depth.height; ++y)
        for (int x = 0; x < c.depth.width; ++x) {
            const double dc = c.depth.at(x, y).x, dg = g.depth.at(x, y).x;
            if (!(dc > 0)) continue;
            r.lost += !(dg > 0);
            r.deeper += dg > dc + tolerance;
            const double lc = luminance(c.colour.at(x, y)), lg = luminance(g.colour.at(x, y));
            r.shadedOtherwise += dg > 0 && (lg < 0.5 * lc || lg > 2 * lc);
        }
    return r;
}

void expectNoHole(const GpuAgainstCpu& r, long minimumHits) {
    EXPECT_GT(r.gpu.hits, minimumHits);
    EXPECT_EQ(r.gpu.backFacing, 0);
    EXPECT_EQ(r.lost, 0);
    EXPECT_EQ(r.deeper, 0);
    EXPECT_EQ(r.shadedOtherwise, 0);
    testing::Test::RecordProperty("isolatedDark", std::to_string(r.gpu.isolatedDark));
}

TEST(GpuMoleculeSurface, ADenseClusterShowsNoHole) {
    expectNoHole(compareSurfaces(cluster::denseScene(1000, 1, 160, 120), 1e-4), 6000);
}

// PDB entry 1TII (scenes/molecules/1tii.pdb) lit as in the CPU's test, seen through a narrow
// lens (3.4 degrees, 64 x 64 pixels) around where the GPU lost entries of the surface: its whole
// view at 160 x 120 takes about a minute on llvmpipe, and here, before the root isolation's
// clipping allowed for float rounding, 39 of the 4,096 first hits were the surface's exits.
TEST(GpuMoleculeSurface, ARealProteinShowsNoHole) {
    const Scene scene = loadSceneText(
        "Image  { Width = 64; Height = 64; Background = 0.05, 0.07, 0.15; }\n"
        "Camera { Position = 51.7, 11.5, -100; LookAt = 46.998, -20.131, 10; FieldOfView = 3.4; }\n"
        "Light  { Direction = -1, -1, 1; Intensity = 0.8, 0.8, 0.8; }\n"
        "Light  { Position = 200, 100, -100; Intensity = 0.6, 0.6, 0.6; }\n"
        "Blob   { File = \"molecules/1tii.pdb\"; Threshold = 0.3; Colour = ByElement; }\n",
        "protein.scene", std::string(RAYCAST_SOURCE_DIR) + "/scenes");
    expectNoHole(compareSurfaces(scene, 1e-4), 1500);
}

class GpuMoleculeSurfaceScales : public testing::TestWithParam<double> {};

// The CPU test's 200 atoms and 300 pixel rays, on a picture of 160 x 120: the GPU's depth at a
// pixel is its centre ray's first hit. Float arithmetic: the hit lies within 1e-5 of the blob's
// size of the march's root (the CPU's double, 1e-7).
TEST_P(GpuMoleculeSurfaceScales, FirstRootIsTheUncutSumsFirstRoot) {
    const double scale = GetParam(), T = 0.6;
    const int n = 200, width = 160, height = 120;
    const Scene scene = cluster::denseScene(n, scale, width, height);
    const std::vector<BlobTerm> terms = cluster::denseTerms(n, 0.6, 1.0, scale);
    const Blob& blob = scene.blobs.front();
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext());
    RenderOptions options;
    options.aov = Aov::Depth;
    const Image depth = gpu::renderOnGpu(gpu, scene, options);
    const Camera camera(scene.camera, width, height);
    const double h = blob.scale / 20000, tolerance = 1e-5 * blob.scale;
    std::mt19937 rng(12);
    std::uniform_int_distribution<int> column(40, 120), row(20, 100);
    int hits = 0, missed = 0, spurious = 0, early = 0, late = 0;
    for (int i = 0; i < 300; ++i) {
        const int x = column(rng), y = row(rng);
        const Ray ray = camera.pixelCentreRay(y, x);
        const UncutSum g(terms, T, ray);
        double t0 = 0, t1 = INFINITY, reference = 0;
        const bool inBox = clipToBox(bounds(blob), ray, t0, t1);
        const bool expected = inBox && marchFirstRoot(g, t0, t1, h, reference);
        const double distance = depth.at(x, y).x;  // from the eye, along a unit direction
        const bool cast = distance > 0;
        hits += cast;
        missed += expected && !cast;
        if (!cast) continue;
        const double t = distance / length(ray.dir);
        spurious += !expected;
        late += expected && t > reference + tolerance;
        early += expected && t < reference - tolerance;
    }
    EXPECT_GT(hits, 200);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(spurious, 0);
    EXPECT_EQ(late, 0);
    EXPECT_EQ(early, 0);
}

INSTANTIATE_TEST_SUITE_P(Scales, GpuMoleculeSurfaceScales, testing::Values(1e-4, 1.0, 1e5),
                         [](const testing::TestParamInfo<double>& p) { return fmt::format("scale_{}", p.index); });

}  // namespace
}  // namespace raycast
