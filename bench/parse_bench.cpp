// Speed of reading scene text: the one-object-per-line export a particle or ball-and-stick
// program writes (`Sphere { Center = x, y, z; Radius = r; }`, about 70 bytes a line), from 10^3
// to 10^6 spheres. SceneText is the parser alone (lexer and AST blocks), SceneLoad the whole of
// loadSceneText (parser and scene builder, block readers and memory estimate included). Both
// report MB/s of text; SceneLoadThreads the load on 1 and 2 threads; run: build/bench/raycast_parse_bench
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include <fmt/core.h>

#include "scene/load_scene.h"
#include "scene/parser.h"

namespace raycast {
namespace {

// n spheres in a 20-unit cube, as bench/make_spheres.py writes them.
std::string sphereText(int n) {
    std::string text = "Camera { Position = 0, 0, -40; LookAt = 0, 0, 0; FieldOfView = 40; }\n"
                       "Light { Position = 30, 40, -50; }\n";
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(-10, 10);
    for (int i = 0; i < n; ++i)
        text += fmt::format("Sphere {{ Center = {:.6f}, {:.6f}, {:.6f}; Radius = {:.6f}; }}\n", pos(rng), pos(rng),
                            pos(rng), 0.012);
    return text;
}

void SceneText(benchmark::State& state) {
    const std::string text = sphereText(static_cast<int>(state.range(0)));
    const std::string file = "spheres.scene";
    for (auto _ : state) {
        Parser parser(text, file);
        std::size_t blocks = 0;
        while (const ast::Block* block = parser.next()) blocks += block->entries.size();
        benchmark::DoNotOptimize(blocks);
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(SceneText)->Arg(1000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

void SceneLoad(benchmark::State& state) {
    const std::string text = sphereText(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        Scene scene = loadSceneText(text, "spheres.scene");
        benchmark::DoNotOptimize(scene.spheres.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(SceneLoad)->Arg(1000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// The same on 1 and 2 threads (scene/scene_chunks.h). Google Benchmark's CPU column is the
// calling thread's, here the builder's: with a free core for the helper, the builder's CPU
// is the load's critical path, whatever the machine's load; ProcessCpu adds the helper's.
void SceneLoadThreads(benchmark::State& state) {
    const std::string text = sphereText(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        MemoryBudget memory = MemoryBudget::ofMachine();
        Scene scene = loadSceneText(text, "spheres.scene", ".", memory, static_cast<int>(state.range(1)));
        benchmark::DoNotOptimize(scene.spheres.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(SceneLoadThreads)->ArgNames({"spheres", "threads"})->Args({1000000, 1})->Args({1000000, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(SceneLoadThreads)->Name("SceneLoadThreads/ProcessCpu")->ArgNames({"spheres", "threads"})->Args({1000000, 1})->Args({1000000, 2})
    ->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace raycast

BENCHMARK_MAIN();
