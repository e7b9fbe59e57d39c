// The render command's GPU entry in a build without the GPU renderer (libepoxy was not found).
#include "app/gpu_render.h"

#include "core/error.h"

namespace raycast {

std::optional<GpuRender> renderOnDevice(const std::string& device, const SceneAccel&, bool, bool, Encoding,
                                        const RenderOptions&) {
    if (device == "gpu")
        throw Error("this raycast was built without the GPU renderer (it needs libepoxy with EGL at build time); "
                    "use --device cpu");
    return std::nullopt;
}

}  // namespace raycast
