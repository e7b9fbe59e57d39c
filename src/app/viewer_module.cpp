#include "app/viewer_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"
#include "viewer/module_entry.h"

namespace fs = std::filesystem;

namespace raycast {

int runViewerModule(const ViewerOptions& options) {
    std::error_code ec;
    const fs::path folder = fs::read_symlink("/proc/self/exe", ec).parent_path();
    // The build tree puts the module beside the command; `cmake --install` puts it under the
    // library folder (RAYCAST_VIEWER_MODULE_FROM_BIN, relative to the installed command).
    const std::vector<fs::path> candidates = {folder / "raycast-viewer.so",
                                              folder / RAYCAST_VIEWER_MODULE_FROM_BIN};
    std::string problems;
    for (const fs::path& path : candidates) {
        if (!fs::exists(path, ec)) continue;
        // The module stays loaded until exit: SDL and its libraries may keep threads running.
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            problems += fmt::format("\n  {}", dlerror());
            continue;
        }
        const auto entry = reinterpret_cast<ViewerEntry>(dlsym(module, viewerEntryName));
        if (!entry) throw Error(fmt::format("the viewer module '{}' has no entry point: {}", path.string(), dlerror()));
        return entry(&options);
    }
    if (problems.empty())
        problems = fmt::format("\n  not found at {} or {}", candidates[0].string(), candidates[1].lexically_normal().string());
    throw Error("the viewer module raycast-viewer.so could not be loaded:" + problems);
}

}  // namespace raycast
