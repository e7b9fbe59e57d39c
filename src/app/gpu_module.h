// What the GPU module (raycast-gpu.so, app/gpu_module_entry.cpp) gives the command's
// chooseBackend (app/gpu_render.cpp): the GPU renderer as a backend. The command loads it only
// for `--device gpu` or `auto`, so that a CPU render does not load and relocate libepoxy (about
// 2.7 ms of CPU of every process: docs/speed.md, "Loading shared libraries"). The module holds its
// own copy of the code it uses; its errors (GpuError, Error) reach the command's handlers, which
// match them by their types' names (the Itanium C++ ABI that GCC and Clang follow on Linux
// compares type_info names, not addresses).
#pragma once

#include <string>

#include "accel/scene_accel.h"
#include "render/chosen_backend.h"

namespace raycast {

inline constexpr const char* gpuEntryName = "raycast_gpu_backend";
// `device` "gpu" or "auto": sets `chosen` to the GPU renderer and returns true, or, for "auto"
// without a hardware GPU, returns false (the command renders on the CPU). Throws GpuError for
// "gpu" without a usable device.
using GpuEntry = bool (*)(const std::string* device, const SceneAccel* accel, ChosenBackend* chosen);

}  // namespace raycast

extern "C" bool raycast_gpu_backend(const std::string* device, const raycast::SceneAccel* accel,
                                    raycast::ChosenBackend* chosen);
