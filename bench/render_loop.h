// The loop every render benchmark runs: build the scene's acceleration structure once, render
// it each iteration, and report Mrays/s (every ray cast) and seconds per frame.
#pragma once

#include <benchmark/benchmark.h>

#include "accel/scene_accel.h"
#include "render/renderer.h"
#include "shipped_scene.h"  // tests/: scenes/NAME at a given size, for benchmarks too

namespace raycast {

inline void renderLoop(benchmark::State& state, const Scene& scene) {
    const SceneAccel accel(scene);
    std::uint64_t rays = 0;
    double seconds = 0;
    for (auto _ : state) {
        RenderStats stats;
        Image image = render(accel, {}, &stats);
        benchmark::DoNotOptimize(image.rgb.data());
        rays += stats.rays;
        seconds += stats.seconds;
    }
    state.counters["Mrays/s"] = benchmark::Counter(static_cast<double>(rays) * 1e-6 / seconds);
    state.counters["s/frame"] = benchmark::Counter(seconds / static_cast<double>(state.iterations()));
}

}  // namespace raycast
