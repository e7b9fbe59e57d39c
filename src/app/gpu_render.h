// `--device cpu|gpu|auto`: the render backend (render/backend.h) a command renders through. Its
// implementation is gpu_render.cpp where the GPU renderer is built (cmake/sources_gpu.cmake) and
// gpu_render_none.cpp where it is not, so the commands themselves have no build-time branches.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "accel/scene_accel.h"
#include "render/backend.h"
#include "render/cpu_renderer.h"
#include "render/tile_scheduler.h"

namespace raycast {

struct ChosenBackend {
    std::unique_ptr<RenderBackend> backend;
    // What --stats prints about the device, once the render is done: lines "device ...", and for
    // the GPU its set-up time and the GPU time of every pass from timer queries.
    std::function<std::vector<std::string>()> report;
};

// The CPU renderer on `scheduler`, the reference.
inline ChosenBackend cpuBackend(const SceneAccel& accel, TileScheduler& scheduler) {
    return {std::make_unique<CpuRenderer>(accel, scheduler), [] { return std::vector<std::string>{"device  CPU"}; }};
}

// "cpu": the CPU renderer on `scheduler`. "gpu": the GPU renderer (a GpuError, one line, when no
// GL 4.5 device works, a shader fails to compile or the scene exceeds the device). "auto": the GPU
// when a hardware one is found (a software rasteriser is the CPU again), else the CPU. `accel`
// and `scheduler` must outlive the backend.
ChosenBackend chooseBackend(const std::string& device, const SceneAccel& accel, TileScheduler& scheduler);

}  // namespace raycast
