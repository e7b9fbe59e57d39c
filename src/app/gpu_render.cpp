// The render backend choice where the GPU renderer is built: the GPU module's, loaded only when
// asked for (app/gpu_module.h).
#include "app/gpu_render.h"

#include "app/gpu_module.h"
#include "app/module_loader.h"

namespace raycast {

ChosenBackend chooseBackend(const std::string& device, const SceneAccel& accel, TileScheduler& scheduler) {
    if (device == "cpu") return cpuBackend(accel, scheduler);
    const auto entry = reinterpret_cast<GpuEntry>(moduleEntry("raycast-gpu.so", gpuEntryName, "GPU"));
    ChosenBackend gpu;
    if (!entry(&device, &accel, &gpu)) return cpuBackend(accel, scheduler);
    return gpu;
}

}  // namespace raycast
