#include "scene/load_scene.h"

#include <filesystem>
#include <system_error>

#include <fmt/core.h>

#include "core/error.h"
#include "scene/build.h"
#include "scene/limits.h"
#include "scene/parser.h"
#include "scene/read_file.h"

namespace raycast {
namespace {

std::string readSceneFile(const std::string& path) {
    FileBytes file = readFile(path, maxSceneFileBytes);
    const SourceLocation at{path, 0, 0};
    switch (file.problem) {
        case FileBytes::Problem::None: break;
        case FileBytes::Problem::TooLarge:
            throw Error(at, fmt::format("scene file is larger than the limit of {} MiB", maxSceneFileBytes >> 20));
        case FileBytes::Problem::CannotOpen:
        case FileBytes::Problem::CannotRead:
            throw Error(at, fmt::format("cannot open scene file '{}': {}", path, std::generic_category().message(file.error)));
    }
    return std::move(file.bytes);
}

}  // namespace

Scene loadSceneFile(const std::string& path) {
    std::string baseDir = std::filesystem::path(path).parent_path().string();
    return loadSceneText(readSceneFile(path), path, baseDir.empty() ? "." : baseDir);
}

// `baseDir` resolves the `File` keys of Mesh and Blob blocks.
Scene loadSceneText(const std::string& text, const std::string& fileName, const std::string& baseDir) {
    return buildScene(parseText(text, fileName), baseDir);
}

}  // namespace raycast
