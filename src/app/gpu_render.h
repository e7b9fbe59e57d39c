// `--device cpu|gpu|auto`: the render backend (render/backend.h) a command renders through. Its
// implementation is gpu_render.cpp where the GPU renderer is built (cmake/sources_gpu.cmake) and
// gpu_render_none.cpp where it is not, so the commands themselves have no build-time branches.
#pragma once

#include <string>

#include "accel/scene_accel.h"
#include "render/chosen_backend.h"
#include "render/tile_scheduler.h"

namespace raycast {

// "cpu": the CPU renderer on `scheduler`. "gpu": the GPU renderer (a GpuError, one line, when no
// GL 4.5 device works, a shader fails to compile or the scene exceeds the device). "auto": the GPU
// when a hardware one is found (a software rasteriser is the CPU again), else the CPU. `accel`
// and `scheduler` must outlive the backend.
ChosenBackend chooseBackend(const std::string& device, const SceneAccel& accel, TileScheduler& scheduler);

}  // namespace raycast
