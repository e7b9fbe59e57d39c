// A scene rendered by the CPU renderer with its default options, at a given thread count (0: all
// cores), with or without ray packets: the picture the optics and packet tests compare.
#pragma once

#include "accel/scene_accel.h"
#include "render/renderer.h"

namespace raycast {

inline Image renderScene(const Scene& scene, int threads = 0, bool packets = true) {
    const SceneAccel accel(scene);
    RenderOptions options;
    options.threads = threads;
    options.packets = packets;
    return render(accel, options);
}

}  // namespace raycast
