// Speed of implicit surfaces at 1920x1080: blobs of 100 to 100,000 carbon atoms (a compact
// cluster, atoms about 1.5 A apart, coloured by element) and a torus given as an Implicit
// function; Mrays/s (primary and shadow rays) and the build time of the blob's term BVH.
// Run: build/bench/raycast_implicit_bench [--benchmark_filter=...]
// The cluster is the one bench/povray/make_cluster.py writes for POV-Ray: a cubic lattice of
// spacing 1.5 with a hashed jitter, the n points nearest the centre.
#include <benchmark/benchmark.h>

#include "render_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

#include "accel/scene_accel.h"
#include "render/renderer.h"
#include "scene/load_molecule.h"

namespace raycast {
namespace {

constexpr double spacing = 1.5, jitter = 0.25, threshold = 0.1;

// An integer hash (Thomas Mueller's 32-bit mix), mirrored in make_cluster.py.
std::uint32_t mix(std::uint32_t h) {
    h ^= h >> 16;
    h *= 0x45d9f3bu;
    h ^= h >> 16;
    h *= 0x45d9f3bu;
    h ^= h >> 16;
    return h;
}
double jitterOf(int i, int j, int k, int axis) {
    const std::uint32_t h = mix((std::uint32_t(i) * 73856093u) ^ (std::uint32_t(j) * 19349663u) ^
                                (std::uint32_t(k) * 83492791u) ^ (std::uint32_t(axis) * 2654435761u));
    return jitter * (h / 4294967296.0 * 2 - 1);
}

std::vector<Vec3> cluster(int n) {
    const int m = static_cast<int>(std::ceil(std::cbrt(3.0 * n / (4 * M_PI)))) + 2;
    std::vector<std::tuple<double, int, int, int, Vec3>> points;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
            for (int k = -m; k <= m; ++k) {
                const Vec3 p{spacing * i + jitterOf(i, j, k, 0), spacing * j + jitterOf(i, j, k, 1),
                             spacing * k + jitterOf(i, j, k, 2)};
                points.emplace_back(p.x * p.x + p.y * p.y + p.z * p.z, i, j, k, p);
            }
    std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
        return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a), std::get<3>(a)) <
               std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b), std::get<3>(b));
    });
    std::vector<Vec3> atoms;
    for (int a = 0; a < n; ++a) atoms.push_back(std::get<4>(points[a]));
    return atoms;
}

std::vector<BlobTerm> carbonTerms(int n) {
    std::vector<BlobTerm> terms;
    for (const Vec3& p : cluster(n)) terms.push_back(atomTerm({findElement("C"), p}, threshold));
    return terms;
}

// The camera of make_cluster.py: the cluster fills about 90% of the picture's height.
Scene clusterScene(int n) {
    Scene scene;
    scene.image.width = 1920;
    scene.image.height = 1080;
    const double radius = spacing * std::cbrt(3.0 * n / (4 * M_PI)) + 1.7;
    const double distance = radius / std::tan(20 * M_PI / 180) / 0.9;
    scene.camera.position = {0.3 * distance, 0.4 * distance, -distance * std::sqrt(1 - 0.25)};
    scene.camera.lookAt = {0, 0, 0};
    scene.camera.fovY = 40;
    scene.lights.push_back({Light::Kind::Directional, {}, normalize(Vec3{-1, -1, 1}), {1, 1, 1}});
    const std::vector<BlobTerm> terms = carbonTerms(n);
    scene.blobs.push_back(makeBlob(terms, threshold, true));
    scene.objects.push_back({{ShapeKind::Blob, 0}, 0});
    return scene;
}

void BlobClusterRender(benchmark::State& state) { renderLoop(state, clusterScene(static_cast<int>(state.range(0)))); }
BENCHMARK(BlobClusterRender)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The blob's terms (makeBlob) and their BVH (built with the scene's acceleration structure).
void BlobClusterBuild(benchmark::State& state) {
    const std::vector<BlobTerm> terms = carbonTerms(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        Scene scene;
        scene.blobs.push_back(makeBlob(terms, threshold, true));
        scene.objects.push_back({{ShapeKind::Blob, 0}, 0});
        const SceneAccel accel(scene);
        benchmark::DoNotOptimize(&accel);
    }
}
BENCHMARK(BlobClusterBuild)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// scenes/torus.scene, the twin of bench/povray/torus.pov.
void TorusRender(benchmark::State& state) {
    renderLoop(state, shippedScene("torus.scene", 1920, 1080));
}
BENCHMARK(TorusRender)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace raycast

BENCHMARK_MAIN();
