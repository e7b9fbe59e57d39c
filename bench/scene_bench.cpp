// Speed of the foundation: the notes' example at 1920x1080, and the object BVH from 100 to
// 100,000 spheres (build time and Mrays/s). Run: build/bench/raycast_scene_bench
// Counters: Mrays/s counts every primary, shadow and reflection ray.
#include <benchmark/benchmark.h>

#include "render_loop.h"

#include <random>

#include "accel/scene_accel.h"
#include "render/renderer.h"

namespace raycast {
namespace {

void NotesExample1080p(benchmark::State& state) {
    renderLoop(state, shippedScene("notes-example.scene", 1920, 1080));
}
BENCHMARK(NotesExample1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

// n random spheres in a 20-unit cube, radius shrinking as n^(-1/2) so that their total
// projected area, and so the picture's coverage, stays about the same.
Scene sphereCloud(int n) {
    Scene scene;
    scene.image.width = 640;
    scene.image.height = 480;
    scene.camera.position = {0, 0, -40};
    scene.camera.lookAt = {0, 0, 0};
    scene.lights.push_back({Light::Kind::Point, {30, 40, -50}, {}, {1, 1, 1}});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-10, 10);
    const double radius = 3.0 / std::sqrt(n);
    for (int i = 0; i < n; ++i) {
        scene.spheres.push_back({{pos(rng), pos(rng), pos(rng)}, radius});
        scene.objects.push_back({{ShapeKind::Sphere, static_cast<std::uint32_t>(i)}, 0});
    }
    return scene;
}

void SphereCloudRender(benchmark::State& state) { renderLoop(state, sphereCloud(static_cast<int>(state.range(0)))); }
BENCHMARK(SphereCloudRender)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

void SphereCloudBuild(benchmark::State& state) {
    const Scene scene = sphereCloud(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        SceneAccel accel(scene);
        benchmark::DoNotOptimize(&accel);
    }
}
BENCHMARK(SphereCloudBuild)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace raycast

BENCHMARK_MAIN();
