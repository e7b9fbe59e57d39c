#include "app/gpu_render.h"

#include <chrono>

#include <fmt/format.h>

#include "gpu/gpu_renderer.h"
#include "render/render_aov_layers.h"

namespace raycast {
namespace {
using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

std::optional<GpuRender> renderOnDevice(const std::string& device, const SceneAccel& accel, bool floats, bool allLayers,
                                        Encoding encoding, const RenderOptions& options) {
    if (device == "cpu") return std::nullopt;
    const auto start = Clock::now();
    std::unique_ptr<gpu::GlContext> context;
    try {
        context = gpu::GlContext::createHeadless();
    } catch (const gpu::GpuError&) {
        if (device == "auto") return std::nullopt;
        throw;
    }
    // `auto` wants a GPU that outruns the CPU: a software rasteriser (llvmpipe) is the CPU again.
    if (device == "auto" && context->info().software) return std::nullopt;
    gpu::GpuRenderer renderer(accel, *context);
    GpuRender out;
    out.report.device = fmt::format("{}, {}; {}", context->info().renderer, context->info().version, context->info().platform);
    out.report.setupMs = millisecondsSince(start);
    const auto renderStart = Clock::now();
    // Every pass's figures add up (--aov all renders four).
    const auto add = [&](const gpu::GpuPassStats& stats) {
        out.report.gpuMs += stats.gpuSeconds * 1e3;
        out.report.rays += stats.rays;
        out.report.dispatches += stats.dispatches;
    };
    gpu::GpuPassStats stats;
    if (allLayers) {
        out.layers = renderAovLayers(
            [&](const RenderOptions& o, RenderStats*) {
                gpu::GpuPassStats pass;
                Image image = gpu::renderOnGpu(renderer, accel.scene(), o, &pass);
                add(pass);
                return image;
            },
            options);
    } else if (floats) {
        out.image = gpu::renderOnGpu(renderer, accel.scene(), options, &stats);
        add(stats);
    } else {
        out.codes = gpu::renderEncodedOnGpu(renderer, accel.scene(), encoding, options, &stats);
        add(stats);
    }
    out.report.renderMs = millisecondsSince(renderStart);
    return out;
}

}  // namespace raycast
