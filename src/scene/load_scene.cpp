#include "scene/load_scene.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include <fmt/core.h>

#include "core/error.h"
#include "scene/build.h"
#include "scene/limits.h"
#include "scene/parser.h"

namespace raycast {
namespace {

[[noreturn]] void failToRead(const std::string& path, int error) {
    throw Error(SourceLocation{path, 0, 0},
                fmt::format("cannot open scene file '{}': {}", path, std::generic_category().message(error)));
}

// C stdio rather than iostreams: its errno says why a read failed (a directory opens, then reads fail).
std::string readFile(const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) failToRead(path, errno);
    std::string text;
    char buffer[1 << 16];
    std::size_t count;
    while ((count = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        // Checked while reading, so a pipe or device that never ends is stopped too.
        if (text.size() + count > maxSceneFileBytes)
            throw Error(SourceLocation{path, 0, 0},
                        fmt::format("scene file is larger than the limit of {} MiB", maxSceneFileBytes >> 20));
        text.append(buffer, count);
    }
    if (std::ferror(file.get())) failToRead(path, errno);
    return text;
}

}  // namespace

Scene loadSceneFile(const std::string& path) {
    std::string baseDir = std::filesystem::path(path).parent_path().string();
    return loadSceneText(readFile(path), path, baseDir.empty() ? "." : baseDir);
}

// `baseDir` resolves the `File` keys of Mesh and Blob blocks.
Scene loadSceneText(const std::string& text, const std::string& fileName, const std::string& baseDir) {
    return buildScene(parseText(text, fileName), baseDir);
}

}  // namespace raycast
