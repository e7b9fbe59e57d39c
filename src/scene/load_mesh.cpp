#include "scene/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/load_obj.h"
#include "scene/load_off.h"
#include "scene/load_ply.h"

namespace raycast {

MeshGeometry loadMeshFile(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return loadObj(path);
    if (ext == ".ply") return loadPly(path);
    if (ext == ".off") return loadOff(path);
    throw Error(SourceLocation{path, 0, 0}, fmt::format("unknown mesh file type '{}' (known: .obj, .ply, .off)", ext));
}

}  // namespace raycast
