// `raycast render --device`: the GPU renderer as the render command uses it. Its implementation
// is gpu_render.cpp where the GPU renderer is built (cmake/sources_gpu.cmake) and
// gpu_render_none.cpp where it is not, so the command itself has no build-time branches.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "accel/scene_accel.h"
#include "image/aov_layers.h"
#include "image/image.h"
#include "render/renderer.h"

namespace raycast {

// What a GPU render reports for --stats.
struct GpuRenderReport {
    std::string device;        // GL_RENDERER and how the context was made
    double setupMs = 0;        // context, buffers, shader compilation
    double renderMs = 0;       // wall-clock, first dispatch to the picture read back
    double gpuMs = 0;          // GPU time from timer queries
    std::uint64_t rays = 0;
    int dispatches = 0;
};

struct GpuRender {
    Image image;       // floats (PFM and EXR outputs)
    Image8 codes;      // 8-bit outputs
    AovLayers layers;  // --aov all
    GpuRenderReport report;
};

// Renders on the GPU when `device` asks for it: "gpu" always (a GpuError, one line, when no GL 4.5
// device works, a shader fails to compile or the scene exceeds the device), "auto" when a
// hardware GPU is found; std::nullopt means render on the CPU. `floats` and `allLayers` pick the
// output.
std::optional<GpuRender> renderOnDevice(const std::string& device, const SceneAccel& accel, bool floats, bool allLayers,
                                        Encoding encoding, const RenderOptions& options);

}  // namespace raycast
