// A render backend as a command chose it (the CPU renderer, or the GPU one: `--device`), with
// what `--stats` says about its device.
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

}  // namespace raycast
