// The CPU-against-GPU comparison every GPU test uses: a scene rendered by both renderers at the
// same small size, compared for colour (PSNR of the linear pictures) and for what each ray hit
// (from --aov depth: a pixel is a hit where the depth is positive).
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "accel/scene_accel.h"
#include "gpu/gl_context.h"
#include "gpu/gpu_renderer.h"
#include "image/psnr.h"
#include "render/renderer.h"

namespace raycast {

// One headless context for the whole test program (creating one costs tens of milliseconds on
// llvmpipe). A machine that builds the GPU renderer is expected to run it: no device fails.
inline const gpu::GlContext& testGpuContext() {
    static const std::unique_ptr<gpu::GlContext> context = gpu::GlContext::createHeadless();
    context->makeCurrent();
    return *context;
}

struct CpuGpuComparison {
    double psnr = 0;          // dB between the colour pictures (linear floats, peak 1)
    long   pixels = 0;
    long   onlyCpuHits = 0;   // pixels whose centre ray hits on the CPU and misses on the GPU
    long   onlyGpuHits = 0;
    double hitMissShare() const { return pixels ? double(onlyCpuHits + onlyGpuHits) / pixels : 0; }
};

inline CpuGpuComparison compareCpuGpu(const Scene& scene, const gpu::GpuOptions& options = {}) {
    const SceneAccel accel(scene);
    gpu::GpuRenderer gpu(accel, testGpuContext(), options);
    CpuGpuComparison c;
    c.psnr = psnr(render(accel), gpu::renderOnGpu(gpu, scene, {}));
    RenderOptions depth;
    depth.aov = Aov::Depth;
    const Image cpuDepth = render(accel, depth), gpuDepth = gpu::renderOnGpu(gpu, scene, depth);
    for (std::size_t i = 0; i < cpuDepth.rgb.size(); i += 3) {
        const bool cpuHit = cpuDepth.rgb[i] > 0, gpuHit = gpuDepth.rgb[i] > 0;
        c.onlyCpuHits += cpuHit && !gpuHit;
        c.onlyGpuHits += gpuHit && !cpuHit;
        ++c.pixels;
    }
    return c;
}

// The bar of docs/gpu.md: at least 40 dB, and at most 0.1% of the pixels hit by one renderer only.
inline void expectGpuMatchesCpu(const Scene& scene, const std::string& what, const gpu::GpuOptions& options = {}) {
    const CpuGpuComparison c = compareCpuGpu(scene, options);
    EXPECT_GE(c.psnr, 40.0) << what;
    EXPECT_LE(c.hitMissShare(), 0.001) << what << ": " << c.onlyCpuHits << " pixels hit on the CPU only, " << c.onlyGpuHits
                                       << " on the GPU only, of " << c.pixels;
}

}  // namespace raycast
