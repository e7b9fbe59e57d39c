#include "scene/load_scene.h"

#include <filesystem>
#include <system_error>

#include <fmt/core.h>

#include "core/error.h"
#include "scene/build.h"
#include "scene/read_file.h"

namespace raycast {

// The text is read whole (scene/read_file.h says why not mapped), charged to the memory bound
// while the scene is built, and parsed straight into the scene.
Scene loadSceneFile(const std::string& path, MemoryBudget& memory, int threads) {
    const FileBytes file = readFile(path, memory.bound() - memory.estimate());
    const SourceLocation at{path, 0, 0};
    switch (file.problem) {
        case FileBytes::Problem::None: break;
        case FileBytes::Problem::TooLarge:
            throw Error(at, memory.refusal("the scene file", 0));
        case FileBytes::Problem::CannotOpen:
        case FileBytes::Problem::CannotRead:
            throw Error(at, fmt::format("cannot open scene file '{}': {}", path, std::generic_category().message(file.error)));
        case FileBytes::Problem::Changed:
            throw Error(at, "the scene file changed while it was being read (is it being written?); nothing was read");
    }
    if (!memory.reserve(file.bytes.size())) throw Error(at, memory.refusal("the scene file", file.bytes.size()));
    std::string baseDir = std::filesystem::path(path).parent_path().string();
    Scene scene = loadSceneText(file.text(), path, baseDir.empty() ? "." : baseDir, memory, threads);
    memory.release(file.bytes.size());
    return scene;
}

Scene loadSceneFile(const std::string& path) {
    MemoryBudget memory = MemoryBudget::ofMachine();
    return loadSceneFile(path, memory);
}

// `baseDir` resolves the `File` keys of Mesh and Blob blocks.
Scene loadSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir, MemoryBudget& memory,
                    int threads) {
    return buildScene(text, fileName, baseDir, memory, threads);
}

Scene loadSceneText(std::string_view text, const std::string& fileName, const std::string& baseDir) {
    MemoryBudget memory = MemoryBudget::ofMachine();
    return buildScene(text, fileName, baseDir, memory);
}

}  // namespace raycast
