// The viewer's GPU side in a build without the GPU renderer (libepoxy was not found).
#include "viewer/gpu_view.h"

#include "core/error.h"

namespace raycast {

std::unique_ptr<GpuView> GpuView::create() {
    throw Error("this raycast was built without the GPU renderer (it needs libepoxy with EGL at build time); "
                "use --device cpu");
}

bool GpuView::hardwareAvailable() { return false; }

}  // namespace raycast
