#include "app/module_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace raycast {

void* moduleEntry(const char* file, const char* entry, const char* what) {
    std::error_code ec;
    const fs::path folder = fs::read_symlink("/proc/self/exe", ec).parent_path();
    const std::vector<fs::path> candidates = {folder / file, folder / RAYCAST_MODULE_DIR_FROM_BIN / file};
    std::string problems;
    for (const fs::path& path : candidates) {
        if (!fs::exists(path, ec)) continue;
        // Never closed: a module's libraries may keep threads running (SDL, Open MPI), and the
        // objects it made (an MPI session, its exceptions) live until exit.
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!module) {
            problems += fmt::format("\n  {}", dlerror());
            continue;
        }
        void* address = dlsym(module, entry);
        if (!address) throw Error(fmt::format("the {} module '{}' has no entry point: {}", what, path.string(), dlerror()));
        return address;
    }
    if (problems.empty())
        problems = fmt::format("\n  not found at {} or {}", candidates[0].string(), candidates[1].lexically_normal().string());
    throw Error(fmt::format("the {} module {} could not be loaded:{}", what, file, problems));
}

}  // namespace raycast
