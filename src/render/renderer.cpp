#include "render/renderer.h"

#include "render/cpu_renderer.h"

namespace raycast {

Image render(const SceneAccel& accel, const RenderOptions& options, RenderStats* stats) {
    TbbTileScheduler scheduler;
    return render(CpuRenderer(accel, scheduler), renderedView(accel.scene(), options.aov), options, stats);
}

Image8 renderEncoded(const SceneAccel& accel, Encoding encoding, const RenderOptions& options, RenderStats* stats) {
    TbbTileScheduler scheduler;
    return CpuRenderer(accel, scheduler).renderEncoded(renderedView(accel.scene(), options.aov), encoding, options, stats);
}

void renderPass(const SceneAccel& accel, const View& view, int firstSample, int endSample, Film& film,
                const RenderOptions& options, RenderStats* stats) {
    TbbTileScheduler scheduler;
    CpuRenderer(accel, scheduler).renderPass(view, firstSample, endSample, film, options, stats);
}

}  // namespace raycast
