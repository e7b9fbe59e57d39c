// The render backend choice in a build without the GPU renderer (libepoxy was not found).
#include "app/gpu_render.h"

#include "core/error.h"

namespace raycast {

ChosenBackend chooseBackend(const std::string& device, const SceneAccel& accel, TileScheduler& scheduler) {
    if (device == "gpu")
        throw Error("this raycast was built without the GPU renderer (it needs libepoxy with EGL at build time); "
                    "use --device cpu");
    return cpuBackend(accel, scheduler);
}

}  // namespace raycast
