// Speed of the foundation: the notes' example at 1920x1080, and the scene BVH from 1,000 to
// 1,000,000 spheres at 1920x1080 (build time and Mrays/s of primary and shadow rays), with the
// 8-wide scene BVH's closest-hit queries beside the binary BVH's it replaced, on the same rays.
// Run: build/bench/raycast_scene_bench
// Counters: Mrays/s counts every primary, shadow and reflection ray.
#include <benchmark/benchmark.h>

#include "render_loop.h"

#include <random>

#include "accel/scene_accel.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace raycast {
namespace {

void NotesExample1080p(benchmark::State& state) {
    renderLoop(state, shippedScene("notes-example.scene", 1920, 1080));
}
BENCHMARK(NotesExample1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

// n random spheres in a 20-unit cube (a sheet of 20 x 20 units facing the camera, when `sheet`),
// radius shrinking as n^(-1/2) so that their total projected area, and so the picture's
// coverage, stays about the same. A ray through the cube passes by about n^(1/3) of the leaves'
// boxes whatever the tree (it crosses that many cells of any partition of the cube into n), one
// through the sheet by a few: there the cost per ray can grow as log n.
Scene sphereCloud(int n, bool sheet = false) {
    Scene scene;
    scene.image.width = 1920;
    scene.image.height = 1080;
    scene.camera.position = {0, 0, -40};
    scene.camera.lookAt = {0, 0, 0};
    scene.lights.push_back({Light::Kind::Point, {30, 40, -50}, {}, {1, 1, 1}});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-10, 10);
    const double radius = 3.0 / std::sqrt(n);
    for (int i = 0; i < n; ++i) {
        const double x = pos(rng), y = pos(rng), z = pos(rng);
        scene.spheres.push_back({{x, y, sheet ? 0.0 : z}, radius});
        scene.objects.push_back({{ShapeKind::Sphere, static_cast<std::uint32_t>(i)}, 0});
    }
    return scene;
}

void SphereCloudRender(benchmark::State& state) { renderLoop(state, sphereCloud(static_cast<int>(state.range(0)))); }
BENCHMARK(SphereCloudRender)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Closest hits of the camera's rays through every 4th pixel of each 4th row (130,000 rays, no
// tile entries) against the cloud (sheet 0) or the sheet (1): wide 1 through the 8-wide scene
// BVH, 0 through a binary BVH over the same boxes (SceneAccel::bvh(), the previous code path),
// with the same sphere test. Mrays/s per CPU second of the one thread.
void SphereCloudTraverse(benchmark::State& state) {
    const Scene scene = sphereCloud(static_cast<int>(state.range(0)), state.range(2) != 0);
    const SceneAccel accel(scene);
    const bool wide = state.range(1) != 0;
    const Camera camera(scene.camera, scene.image.width, scene.image.height);
    std::vector<Ray> rays;
    for (int y = 0; y < scene.image.height; y += 4)
        for (int x = 0; x < scene.image.width; x += 4) rays.push_back(camera.rayThrough(x + 0.5, y + 0.5));
    const Bvh& binary = accel.bvh();
    std::uint64_t hits = 0, traced = 0;
    for (auto _ : state) {
        for (const Ray& ray : rays) {
            double tMax = INFINITY;
            const auto test = [&](std::uint32_t object, double& tFar) {
                SurfaceHit h;
                if (!intersect(scene.spheres[scene.objects[object].shape.index], ray, 0, tFar, h)) return false;
                tFar = h.t;
                return true;
            };
            // The wide tree's leaves hold object indices, the binary tree's indices into boundedObjects().
            hits += wide ? accel.wideBvh().intersect(ray, 0, tMax, test)
                         : binary.intersect(ray, 0, tMax, [&](std::uint32_t prim, double& tFar) {
                               return test(accel.boundedObjects()[prim], tFar);
                           });
        }
        traced += rays.size();
    }
    benchmark::DoNotOptimize(hits);
    state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(traced) * 1e-6, benchmark::Counter::kIsRate);
}
BENCHMARK(SphereCloudTraverse)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {0, 1}, {0, 1}})
    ->ArgNames({"spheres", "wide", "sheet"})
    ->Unit(benchmark::kMillisecond);  // CPU time, one thread: steadier on a loaded machine

void SphereCloudBuild(benchmark::State& state) {
    const Scene scene = sphereCloud(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        SceneAccel accel(scene);
        benchmark::DoNotOptimize(&accel);
    }
}
BENCHMARK(SphereCloudBuild)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The scene BVH alone over the cloud's boxes: wide 1 the 8-wide SceneBvh, 0 the binary Bvh that
// it replaced.
void SphereCloudBvhBuild(benchmark::State& state) {
    const Scene scene = sphereCloud(static_cast<int>(state.range(0)));
    std::vector<Aabb> boxes;
    for (const Sphere& sphere : scene.spheres) boxes.push_back(bounds(sphere));
    for (auto _ : state) {
        if (state.range(1)) {
            const SceneBvh bvh(boxes, {});
            benchmark::DoNotOptimize(&bvh);
        } else {
            const Bvh bvh(boxes);
            benchmark::DoNotOptimize(&bvh);
        }
    }
}
BENCHMARK(SphereCloudBvhBuild)
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {0, 1}})
    ->ArgNames({"spheres", "wide"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace raycast

BENCHMARK_MAIN();
