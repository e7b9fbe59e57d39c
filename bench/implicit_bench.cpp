// Speed of implicit surfaces at 1920x1080: blobs of 100 to 100,000 carbon atoms (a compact
// cluster, atoms about 1.5 A apart, coloured by element) and a torus given as an Implicit
// function; Mrays/s (primary and shadow rays) and the build time of the blob's term BVH.
// Run: build/bench/raycast_implicit_bench [--benchmark_filter=...]
// The cluster is the one bench/povray/make_cluster.py writes for POV-Ray (tests/atom_cluster.h).
#include <benchmark/benchmark.h>

#include "render_loop.h"

#include "accel/scene_accel.h"
#include "atom_cluster.h"
#include "render/renderer.h"
#include "scene/load_molecule.h"

namespace raycast {
namespace {

constexpr double threshold = 0.1;

std::vector<BlobTerm> carbonTerms(int n) {
    std::vector<BlobTerm> terms;
    for (const Vec3& p : cluster::atoms(n)) terms.push_back(atomTerm({findElement("C"), p}, threshold));
    return terms;
}

Scene clusterScene(int n) {
    Scene scene;
    scene.image.width = 1920;
    scene.image.height = 1080;
    scene.camera = cluster::camera(n);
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
