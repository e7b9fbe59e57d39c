// The GPU renderer as a loadable module (raycast-gpu.so): see app/gpu_module.h.
#include "app/gpu_module.h"

#include <chrono>

#include <fmt/format.h>

#include "gpu/gpu_renderer.h"

namespace raycast {
namespace {

// The GPU renderer with the headless context it renders on (declared first: destroyed last).
struct GpuBackend final : RenderBackend {
    std::unique_ptr<gpu::GlContext> context;
    std::unique_ptr<gpu::GpuRenderer> renderer;

    void renderPass(const View& view, int firstSample, int endSample, Film& film, const RenderOptions& options,
                    RenderStats* stats) const override {
        renderer->renderPass(view, firstSample, endSample, film, options, stats);
    }
    Image8 renderEncoded(const View& view, Encoding encoding, const RenderOptions& options,
                         RenderStats* stats) const override {
        return renderer->renderEncoded(view, encoding, options, stats);
    }
};

}  // namespace

}  // namespace raycast

extern "C" bool raycast_gpu_backend(const std::string* device, const raycast::SceneAccel* accel,
                                    raycast::ChosenBackend* chosen) {
    using namespace raycast;
    const auto start = std::chrono::steady_clock::now();
    auto gpu = std::make_unique<GpuBackend>();
    try {
        gpu->context = gpu::GlContext::createHeadless();
    } catch (const gpu::GpuError&) {
        if (*device == "auto") return false;
        throw;
    }
    // `auto` wants a GPU that outruns the CPU: a software rasteriser (llvmpipe) is the CPU again.
    if (*device == "auto" && gpu->context->info().software) return false;
    gpu->renderer = std::make_unique<gpu::GpuRenderer>(*accel, *gpu->context);
    const double setupMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const gpu::DeviceInfo& info = gpu->context->info();
    const std::string name = fmt::format("{}, {}; {}", info.renderer, info.version, info.platform);
    const gpu::GpuRenderer& renderer = *gpu->renderer;
    *chosen = {std::move(gpu), [name, setupMs, &renderer] {
                   const gpu::GpuPassStats t = renderer.totals();
                   return std::vector<std::string>{
                       fmt::format("device  GPU: {}", name),
                       fmt::format("setup   {:9.2f} ms  GL context, scene buffers, shader compilation", setupMs),
                       fmt::format("gpu     {:9.2f} ms  GPU time (timer queries), {} dispatches", t.gpuSeconds * 1e3, t.dispatches)};
               }};
    return true;
}
