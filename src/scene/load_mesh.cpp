#include "scene/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/load_obj.h"
#include "scene/load_off.h"
#include "scene/limits.h"
#include "scene/load_ply.h"

namespace raycast {

namespace {

MeshGeometry loadByExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") return loadObj(path);
    if (ext == ".ply") return loadPly(path);
    if (ext == ".off") return loadOff(path);
    throw Error(SourceLocation{path, 0, 0}, fmt::format("unknown mesh file type '{}' (known: .obj, .ply, .off)", ext));
}

}  // namespace

// The limits of scene/limits.h (docs/limits.md): the size before reading, the triangles after.
MeshGeometry loadMeshFile(const std::string& path) {
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > maxMeshFileBytes)
        throw Error(SourceLocation{path, 0, 0},
                    fmt::format("mesh file is larger than the limit of {} MiB", maxMeshFileBytes >> 20));
    MeshGeometry mesh = loadByExtension(path);
    if (mesh.triangleCount() > maxMeshTriangles)
        throw Error(SourceLocation{path, 0, 0}, fmt::format("mesh file has {} triangles, more than the limit of {}",
                                                            mesh.triangleCount(), maxMeshTriangles));
    return mesh;
}

}  // namespace raycast
