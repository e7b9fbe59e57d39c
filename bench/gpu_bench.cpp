// The GPU renderer on whatever GL 4.5 device the machine has (docs/gpu.md, "Benchmarks"): per
// scene, frames of one sample per pixel (what the viewer renders each frame) timed on the GPU by
// timer queries, and the same frames on the CPU for the speed ratio. Prints the device and one
// table: milliseconds per frame (median), frames per second, Mrays/s (primary, shadow and
// reflection rays), the CPU's milliseconds and the GPU's speed over the CPU's.
//
// Run: build/bench/raycast_gpu_bench [--size WxH] [--gpu-frames N] [--cpu-frames N] [--only NAME]
//                                    [--mesh-folder DIR]
//      build/bench/raycast_gpu_bench --devices    every EGL device, what it gives, and the one chosen
// The 4.5M-triangle mesh is generated into the folder on the first run (bench/bench_meshes.h).
// Not a Google Benchmark: the GPU's time is its timer queries', not the loop's wall clock.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "accel/scene_accel.h"
#include "bench_meshes.h"
#include "gpu/gpu_renderer.h"
#include "render/renderer.h"
#include "scene/load_mesh.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    int width = 1920, height = 1080;
    int gpuFrames = 30, cpuFrames = 3;
    std::string only;  // one scene's name, or all
    std::filesystem::path meshFolder = std::filesystem::temp_directory_path() / "raycast-mesh-bench";
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

struct Row {
    std::string name;
    double setupMs = 0, gpuMs = 0, cpuMs = 0;
    double raysPerFrame = 0;
};

Row measure(const std::string& name, const Scene& scene, const gpu::GlContext& context, const Options& o) {
    Row row{name};
    const SceneAccel accel(scene);
    View view = sceneView(scene);
    view.width = o.width;
    view.height = o.height;
    view.samplesPerPixel = 1;
    const auto start = Clock::now();
    gpu::GpuRenderer gpu(accel, context);
    gpu::GpuPassStats stats;
    gpu.accumulate(view, 0, 1, {}, &stats);  // the first frame: buffers touched, caches warm
    row.setupMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    std::vector<double> gpuMs;
    const auto gpuStart = Clock::now();
    for (int i = 0; i < o.gpuFrames && (i < 3 || Clock::now() - gpuStart < std::chrono::seconds(5)); ++i) {
        gpu.accumulate(view, 0, 1, {}, &stats);
        gpuMs.push_back(stats.gpuSeconds * 1e3);
        row.raysPerFrame = static_cast<double>(stats.rays);
    }
    row.gpuMs = median(gpuMs);
    std::vector<double> cpuMs;
    Film film(view.width, view.height);
    const auto cpuStart = Clock::now();
    for (int i = 0; i < o.cpuFrames && (i < 1 || Clock::now() - cpuStart < std::chrono::seconds(10)); ++i) {
        RenderStats cpu;
        renderPass(accel, view, 0, 1, film, {}, &cpu);
        cpuMs.push_back(cpu.seconds * 1e3);
    }
    row.cpuMs = median(cpuMs);
    return row;
}

// The 4.5M-triangle mesh with the mesh benchmark's camera and light.
Scene meshScene(const Options& o) {
    std::filesystem::create_directories(o.meshFolder);
    const std::string small = (o.meshFolder / "knot-70k.ply").string(), large = (o.meshFolder / "knot-64x.ply").string();
    if (!std::filesystem::exists(small) || !std::filesystem::exists(large)) writeBenchMeshes(small, large);
    const MeshFraming f = frame(loadMeshFile(large));
    const Vec3 p = f.camera.position, l = f.camera.lookAt;
    return loadSceneText(fmt::format("Camera {{ Position = {}, {}, {}; LookAt = {}, {}, {}; FieldOfView = {}; }}\n"
                                     "Light {{ Position = {}, {}, {}; }}\n"
                                     "Mesh {{ File = \"{}\"; }}\n",
                                     p.x, p.y, p.z, l.x, l.y, l.z, f.camera.fovY, f.light.x, f.light.y, f.light.z, large),
                         "mesh-4.5M.scene");
}

int run(const Options& o) {
    const std::unique_ptr<gpu::GlContext> context = gpu::GlContext::createHeadless();
    const gpu::DeviceInfo& d = context->info();
    fmt::print("device: {} ({}), OpenGL {}; {}{}\n", d.renderer, d.vendor, d.version, d.platform,
               d.software ? " [a CPU rasteriser: these are not GPU figures]" : "");
    fmt::print("frames: {}x{}, 1 sample per pixel; GPU time from timer queries, median of up to {} frames; CPU: {} "
               "threads, median of up to {} frames\n",
               o.width, o.height, o.gpuFrames, tbb::this_task_arena::max_concurrency(), o.cpuFrames);
    const std::string scenes = RAYCAST_SOURCE_DIR "/scenes/";
    const struct { const char* name; const char* file; } shipped[] = {
        {"notes-example", "notes-example.scene"}, {"gallery", "gallery.scene"}, {"torus", "torus.scene"},
        {"cluster-10000", "cluster-10000.scene"}};
    std::vector<Row> rows;
    for (const auto& s : shipped)
        if (o.only.empty() || o.only == s.name) rows.push_back(measure(s.name, loadSceneFile(scenes + s.file), *context, o));
    if (o.only.empty() || o.only == "mesh-4.5M") rows.push_back(measure("mesh-4.5M", meshScene(o), *context, o));

    // Issue 13's bar, judged on frames of 1920 x 1080 only: frames per second (or Mrays/s for the
    // mesh) and at least 20 times the CPU on the same machine.
    const auto bar = [](const std::string& name) -> std::pair<double, bool> {  // the figure, and whether it is Mrays/s
        if (name == "mesh-4.5M") return {2000, true};
        if (name == "cluster-10000") return {100, false};
        if (name == "torus") return {300, false};
        return {1000, false};
    };
    const bool judged = o.width == 1920 && o.height == 1080;
    fmt::print("\n{:<14} {:>10} {:>10} {:>10} {:>11} {:>10} {:>9}  {:<26} {}\n", "scene", "setup ms", "GPU ms", "fps",
               "GPU Mrays/s", "CPU ms", "GPU/CPU", "bar (1920x1080)", "met");
    for (const Row& r : rows) {
        const double fps = r.gpuMs > 0 ? 1e3 / r.gpuMs : 0.0, mrays = r.gpuMs > 0 ? r.raysPerFrame / (r.gpuMs * 1e3) : 0.0;
        const double ratio = r.gpuMs > 0 ? r.cpuMs / r.gpuMs : 0.0;
        const auto [figure, isMrays] = bar(r.name);
        const bool met = (isMrays ? mrays : fps) >= figure && ratio >= 20;
        fmt::print("{:<14} {:>10.1f} {:>10.3f} {:>10.1f} {:>11.1f} {:>10.1f} {:>8.2f}x  {:<26} {}\n", r.name, r.setupMs,
                   r.gpuMs, fps, mrays, r.cpuMs, ratio, fmt::format(">= {} {}, >= 20x CPU", figure, isMrays ? "Mrays/s" : "fps"),
                   judged ? (met ? "yes" : "NO") : "-");
    }
    return 0;
}

}  // namespace
}  // namespace raycast

int main(int argc, char** argv) {
    raycast::Options o;
    if (argc == 2 && std::string(argv[1]) == "--devices") {
        try {
            for (const std::string& line : raycast::gpu::GlContext::surveyDevices()) fmt::print("{}\n", line);
            const auto chosen = raycast::gpu::GlContext::createHeadless();
            fmt::print("chosen: {}\n", chosen->info().platform);
            return 0;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return 1;
        }
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i], value = argv[i + 1];
        if (flag == "--size") std::sscanf(value.c_str(), "%dx%d", &o.width, &o.height);
        else if (flag == "--gpu-frames") o.gpuFrames = std::max(1, std::atoi(value.c_str()));
        else if (flag == "--cpu-frames") o.cpuFrames = std::max(1, std::atoi(value.c_str()));
        else if (flag == "--only") o.only = value;
        else if (flag == "--mesh-folder") o.meshFolder = value;
        else {
            std::fprintf(stderr, "raycast_gpu_bench: unknown option %s\n", flag.c_str());
            return 2;
        }
    }
    try {
        return raycast::run(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
